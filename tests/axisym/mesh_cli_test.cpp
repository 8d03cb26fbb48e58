// `wmbp mesh CASE.yaml -o OUTDIR` end to end: the illustrative cases (and the flat one from its user
// geometry) write their meshes, the picture and the cross-section as a user geometry and exit 0; the
// written .msh, named as a design's geometry, gives back its meshes as they are; a bad design file
// exits 2 naming the file, line and key (a user geometry's missing group naming the group); a lumped
// case exits 2.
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
  for (const char* file : {"background.msh", "membrane.msh", "cross-section.svg", "cross-section.geo", "cross-section.msh"})
    EXPECT_GT(fs::file_size(output / file), 1000u) << file;
  EXPECT_NE(slurp(output / "background.msh").find("$PhysicalNames"), std::string::npos);
  EXPECT_NE(slurp(output / "background.msh").find("\"lower_flange\""), std::string::npos);
  EXPECT_NE(slurp(output / "membrane.msh").find("\"holder\""), std::string::npos);
  for (const char* figure : {"background mesh:", "membrane mesh:", "chamber volume", "gaps membrane-flange"})
    EXPECT_NE(result.out.find(figure), std::string::npos) << result.out;
}

INSTANTIATE_TEST_SUITE_P(IllustrativeCases, MeshCommand, ::testing::Values("flat-default", "jshape-default", "flat-user-geometry"));

/// The line of `wmbp mesh`'s output that starts with `prefix`.
std::string line_starting(const std::string& out, const std::string& prefix) {
  const auto at = out.find(prefix);
  return at == std::string::npos ? std::string() : out.substr(at, out.find('\n', at) - at);
}

TEST(MeshCommandUserGeometry, WrittenMshGivesBackItsMeshesAsTheyAre) {
  const fs::path folder = scratch();
  const Result first = wmbp("mesh " + source("data/cases/pump/jshape-default.yaml") + " -o " + (folder / "a").string(), folder);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  std::ofstream(folder / "design.yaml") << "geometry: a/cross-section.msh\n";
  std::ofstream(folder / "case.yaml") << "name: msh\nmodel: axisym\ndesign: design.yaml\nmesh:\n  refinement: 2\n";
  const Result again = wmbp("mesh " + (folder / "case.yaml").string() + " -o " + (folder / "b").string(), folder);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("meshes read as they are"), std::string::npos) << again.out;
  // The same counts, whatever mesh.refinement says ("background mesh: N vertices, M triangles (...)").
  EXPECT_EQ(line_starting(again.out, "membrane mesh:"), line_starting(first.out, "membrane mesh:"));
  const std::string counts = line_starting(first.out, "background mesh:");
  EXPECT_EQ(line_starting(again.out, "background mesh:").substr(0, counts.find('(')), counts.substr(0, counts.find('(')));
}

TEST(MeshCommandUserGeometry, MissingGroupExitsTwoNamingGroupAndFile) {
  const fs::path folder = scratch();
  std::string geo = slurp(source("data/designs/flat-user.geo"));
  const auto ring = geo.find("Physical Surface(\"ring\"");
  ASSERT_NE(ring, std::string::npos);
  geo.erase(ring, geo.find('\n', ring) - ring);
  std::ofstream(folder / "no-ring.geo") << geo;
  std::ofstream(folder / "design.yaml") << "geometry: no-ring.geo\n";
  std::ofstream(folder / "case.yaml") << "name: no-ring\nmodel: axisym\ndesign: design.yaml\n";
  const Result result = wmbp("mesh " + (folder / "case.yaml").string() + " -o " + (folder / "out").string(), folder);
  EXPECT_EQ(result.exit_code, 2) << result.err;
  EXPECT_NE(result.err.find("no-ring.geo"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("missing physical group 'ring'"), std::string::npos) << result.err;
}

TEST(MeshCommandInput, BadDesignFileExitsTwoWithFileLineAndKey) {
  const fs::path folder = scratch();
  std::string design = slurp(source("data/designs/flat.yaml"));
  design.replace(design.find("thickness_inner: 1.21"), 21, "thickness_inner: -1");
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
