// Design files: the illustrative designs load with their numbers; every mistake is an InputError
// naming file, line, key and what is allowed, whether the value is bad alone or only together with
// the others (a membrane crossing a flange, a ring touching the stator).
#include "core/errors.hpp"
#include "pump/design.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace wmbp::pump {
namespace {

const std::filesystem::path designs = std::filesystem::path(WMBP_SOURCE_DIR) / "data/designs";

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The flat design with one line replaced (or removed when `replacement` is empty), as a file.
std::filesystem::path flat_with(const std::string& name, const std::string& line, const std::string& replacement) {
  std::string text = slurp(designs / "flat.yaml");
  const auto at = text.find(line);
  EXPECT_NE(at, std::string::npos) << line;
  text.replace(at, line.size() + (replacement.empty() ? 1 : 0), replacement);
  const auto path = std::filesystem::path(::testing::TempDir()) / name;
  std::ofstream(path) << text;
  return path;
}

/// The 1-based line of the first occurrence of `fragment` in a file.
int line_of(const std::filesystem::path& file, const std::string& fragment) {
  std::ifstream in(file);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number)
    if (line.find(fragment) != std::string::npos) return number;
  return 0;
}

std::string load_error(const std::filesystem::path& file) {
  try {
    load_design(file);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << file << " loaded without error";
  return "";
}

TEST(Design, FlatDesignHasTheIllustrativeNumbers) {
  // The calibrated membrane (flat.yaml, axisym/README.md "Calibration"): the proposal's 0.5-1.5 mm,
  // t0(r) = 0.5 + (r - 5)/17, times s; the flanges moved out by (s - 1) t0(r) / 2.
  constexpr double s = 2.42;
  const Design d = load_design(designs / "flat.yaml");
  EXPECT_EQ(d.outlet.radius, 4.0);
  // The proposal's 12.5, lowered with the calibrated membrane's lower face.
  EXPECT_NEAR(d.lower_flange.inner_z, 12.5 - (s - 1) / 2 * (0.5 - 1.0 / 17.0), 1e-9);
  EXPECT_EQ(d.housing.inner_radius, 26.0);
  EXPECT_EQ(d.stator.top_z, 38.0);
  EXPECT_EQ(d.magnet_ring.inner_radius - d.stator.radius, 0.5);
  const auto proposal_thickness = [](double r) { return 0.5 + (r - 5.0) / 17.0; };
  EXPECT_NEAR(d.membrane.thickness_inner, s * 0.5, 1e-12);
  EXPECT_NEAR(d.membrane.thickness_outer, s * 1.5, 1e-12);
  EXPECT_NEAR(d.membrane.thickness_at(13.5), s * proposal_thickness(13.5), 1e-12);
  EXPECT_EQ(d.holder.shape, HolderShape::annulus);
  // The upper flange of illustrative-designs.md, z = 15.5 + (r - 4)/9, raised with the membrane's
  // upper face by (s - 1) t0(r) / 2 (linear in r, so still a cone).
  for (const double r : {0.0, 5.0, 19.0})
    EXPECT_NEAR(d.upper_flange.z_at(r), 15.5 + (r - 4.0) / 9.0 + (s - 1) / 2 * proposal_thickness(r), 1e-9);
}

TEST(Design, JShapeDesignHasAnEighteenMillimetreWallAndTheWiderClearance) {
  const Design d = load_design(designs / "jshape.yaml");
  EXPECT_EQ(d.holder.shape, HolderShape::j_wall);
  EXPECT_EQ(d.holder.top_z - d.membrane.mid_z, 18.0);
  EXPECT_EQ(d.magnet_ring.inner_radius - d.stator.radius, 1.0);
  EXPECT_EQ(d.holder.top_z, d.magnet_ring.bottom_z);
  EXPECT_EQ(d.housing.top_z, 48.0);
}

TEST(Design, MissingKeyNamesFileLineKeyAndRange) {
  const auto file = flat_with("missing-thickness.yaml", "  thickness_outer: 3.63", "");
  const std::string message = load_error(file);
  EXPECT_NE(message.find(file.string() + ":" + std::to_string(line_of(file, "inner_radius: 5"))), std::string::npos) << message;
  EXPECT_NE(message.find("key 'membrane.thickness_outer'"), std::string::npos) << message;
  EXPECT_NE(message.find("missing required key"), std::string::npos) << message;
  EXPECT_NE(message.find("allowed: > 0"), std::string::npos) << message;
}

TEST(Design, NegativeThicknessIsOutOfRange) {
  const auto file = flat_with("negative-thickness.yaml", "thickness_inner: 1.21", "thickness_inner: -0.5");
  const std::string message = load_error(file);
  EXPECT_NE(message.find(file.string() + ":" + std::to_string(line_of(file, "thickness_inner"))), std::string::npos) << message;
  EXPECT_NE(message.find("key 'membrane.thickness_inner'"), std::string::npos) << message;
  EXPECT_NE(message.find("-0.5 is out of range"), std::string::npos) << message;
  EXPECT_NE(message.find("allowed: > 0"), std::string::npos) << message;
}

TEST(Design, MembraneCrossingTheLowerFlangeIsNamedWithItsBound) {
  // At the tip (r = 5) the membrane's lower face is mid_z - 0.605 and the lower flange 1.25 + 1/9
  // below the face at rest (mid_z = 14), at 12.03389: the membrane must sit above z = 12.6389.
  const auto file = flat_with("membrane-low.yaml", "mid_z: 14", "mid_z: 12.5");
  const std::string message = load_error(file);
  EXPECT_NE(message.find(file.string() + ":" + std::to_string(line_of(file, "mid_z"))), std::string::npos) << message;
  EXPECT_NE(message.find("key 'membrane.mid_z'"), std::string::npos) << message;
  EXPECT_NE(message.find("crosses the lower flange at r = 5 mm"), std::string::npos) << message;
  EXPECT_NE(message.find("allowed: > 12.6389 mm"), std::string::npos) << message;
}

TEST(Design, MembraneCrossingTheUpperFlangeIsReported) {
  const auto file = flat_with("membrane-high.yaml", "mid_z: 14", "mid_z: 15.5");
  const std::string message = load_error(file);
  EXPECT_NE(message.find("key 'membrane.mid_z'"), std::string::npos) << message;
  EXPECT_NE(message.find("crosses the upper flange at r = 5 mm"), std::string::npos) << message;
}

TEST(Design, RingWithoutClearanceToTheStatorIsReported) {
  const auto file = flat_with("ring-on-stator.yaml", "inner_radius: 19.5", "inner_radius: 19");
  const std::string message = load_error(file);
  EXPECT_NE(message.find(file.string() + ":" + std::to_string(line_of(file, "inner_radius: 19"))), std::string::npos) << message;
  EXPECT_NE(message.find("key 'magnet_ring.inner_radius'"), std::string::npos) << message;
  EXPECT_NE(message.find("no clearance to the stator; allowed: > 19 mm"), std::string::npos) << message;
}

TEST(Design, UnknownKeysAndShapesListWhatIsAllowed) {
  const auto typo = flat_with("typo.yaml", "  thickness_outer: 3.63", "  thickness_outr: 3.63");
  const std::string message = load_error(typo);
  EXPECT_NE(message.find("key 'membrane.thickness_outr'"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean 'thickness_outer'"), std::string::npos) << message;
  const auto shape = flat_with("shape.yaml", "shape: annulus", "shape: ring");
  const std::string shape_message = load_error(shape);
  EXPECT_NE(shape_message.find("key 'holder.shape'"), std::string::npos) << shape_message;
  EXPECT_NE(shape_message.find("allowed: annulus, j_wall"), std::string::npos) << shape_message;
}

TEST(Design, HolderMustBeBondedToTheRim) {
  const auto file = flat_with("holder-off.yaml", "  inner_radius: 22\n", "  inner_radius: 22.5\n");
  const std::string message = load_error(file);
  EXPECT_NE(message.find("key 'holder.inner_radius'"), std::string::npos) << message;
  EXPECT_NE(message.find("allowed: = 22 mm"), std::string::npos) << message;
}

TEST(Design, JBendOfTheProposedRadiusTwoWouldStartInsideTheMembrane) {
  // jshape.yaml records why its bend is 1.5 and not the proposal's 2: with the wall's outer face at
  // r = 23.5 an arc of radius 2 starts at r = 21.5, inside the membrane (rim at 22).
  std::string text = slurp(designs / "jshape.yaml");
  text.replace(text.find("bend_outer_radius: 1.5"), 22, "bend_outer_radius: 2");
  const auto file = std::filesystem::path(::testing::TempDir()) / "bend-two.yaml";
  std::ofstream(file) << text;
  const std::string message = load_error(file);
  EXPECT_NE(message.find(file.string() + ":" + std::to_string(line_of(file, "  bend_outer_radius: 2"))), std::string::npos) << message;
  EXPECT_NE(message.find("key 'holder.bend_outer_radius'"), std::string::npos) << message;
  EXPECT_NE(message.find("would start inside the membrane; allowed: <= 1.5 mm"), std::string::npos) << message;
}

TEST(Design, MissingFileIsAnInputError) {
  const std::string message = load_error(designs / "no-such-design.yaml");
  EXPECT_NE(message.find("no-such-design.yaml: file not found"), std::string::npos) << message;
}

}  // namespace
}  // namespace wmbp::pump
