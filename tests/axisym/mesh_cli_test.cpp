// `wmbp mesh CASE.yaml -o OUTDIR` end to end: the two illustrative cases write their meshes and the
// picture and exit 0; a bad design file exits 2 naming the file, line and key; a lumped case exits 2.
#include "../cli/cli_harness.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {

namespace fs = std::filesystem;
using namespace cli_testing;

class MeshCommand : public ::testing::TestWithParam<const char*> {};

TEST_P(MeshCommand, WritesMeshesAndPictureAndPrintsTheFigures) {
  const fs::path folder = scratch();
  const fs::path output = folder / "out";
  const Result result = wmbp("mesh " + source(std::string("data/cases/pump/") + GetParam() + ".yaml") + " -o " + output.string(), folder);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const char* file : {"background.msh", "membrane.msh", "cross-section.svg"})
    EXPECT_GT(fs::file_size(output / file), 1000u) << file;
  EXPECT_NE(slurp(output / "background.msh").find("$PhysicalNames"), std::string::npos);
  EXPECT_NE(slurp(output / "background.msh").find("\"lower_flange\""), std::string::npos);
  EXPECT_NE(slurp(output / "membrane.msh").find("\"holder\""), std::string::npos);
  for (const char* figure : {"background mesh:", "membrane mesh:", "chamber volume", "gaps membrane-flange"})
    EXPECT_NE(result.out.find(figure), std::string::npos) << result.out;
}

INSTANTIATE_TEST_SUITE_P(IllustrativeCases, MeshCommand, ::testing::Values("flat-default", "jshape-default"));

TEST(MeshCommandInput, BadDesignFileExitsTwoWithFileLineAndKey) {
  const fs::path folder = scratch();
  std::string design = slurp(source("data/designs/flat.yaml"));
  design.replace(design.find("thickness_inner: 1.25"), 21, "thickness_inner: -1");
  std::ofstream(folder / "bad-design.yaml") << design;
  std::ofstream(folder / "case.yaml") << "name: bad\nmodel: axisym\ndesign: bad-design.yaml\n";
  const Result result = wmbp("mesh " + (folder / "case.yaml").string() + " -o " + (folder / "out").string(), folder);
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find("bad-design.yaml:"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("key 'membrane.thickness_inner'"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(folder / "out"));
}

TEST(MeshCommandInput, CaseWithoutDesignOrOfAnotherModelExitsTwo) {
  const fs::path folder = scratch();
  std::ofstream(folder / "no-design.yaml") << "name: none\nmodel: axisym\n";
  const Result none = wmbp("mesh " + (folder / "no-design.yaml").string() + " -o " + (folder / "out").string(), folder);
  EXPECT_EQ(none.exit_code, 2);
  EXPECT_NE(none.err.find("key 'design': no pump design given"), std::string::npos) << none.err;
  const Result lumped = wmbp("mesh " + source("data/cases/healthy.yaml") + " -o " + (folder / "out").string(), folder);
  EXPECT_EQ(lumped.exit_code, 2);
  EXPECT_NE(lumped.err.find("allowed: axisym"), std::string::npos) << lumped.err;
}

}  // namespace
