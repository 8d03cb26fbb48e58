// A user's cross-section from a gmsh file (pump/user_section.hpp) against the parametric one it was
// written from: data/designs/flat-user.geo is `wmbp mesh`'s cross-section.geo of the flat design,
// so its polygons are the flat design's to the 17 digits written, and every figure derived from
// them must be the parametric one's. A ring drawn with circle arcs becomes the inscribed polygon of
// the sampled arcs; missing groups and STL files are input errors naming what is wrong.
#include "core/errors.hpp"
#include "pump/cross_section.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <regex>
#include <sstream>

namespace wmbp::pump {
namespace {

const std::filesystem::path designs = std::filesystem::path(WMBP_SOURCE_DIR) / "data/designs";
constexpr double mm = 1e-3;

std::string slurp(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A design file naming `geometry` (written beside it), in the test's temporary folder.
std::filesystem::path design_with_geometry(const std::string& name, const std::string& geometry_name,
                                           const std::string& geometry_text) {
  const auto folder = std::filesystem::path(::testing::TempDir());
  std::ofstream(folder / geometry_name) << geometry_text;
  const auto design = folder / (name + ".yaml");
  std::ofstream(design) << "description: " << name << "\ngeometry: " << geometry_name << "\n";
  return design;
}

std::string load_error(const std::filesystem::path& design) {
  try {
    cross_section(load_design(design));
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << design << " loaded without error";
  return "";
}

void expect_relative(double actual, double expected, double tolerance, const char* what) {
  EXPECT_NEAR(actual, expected, tolerance * std::abs(expected)) << what;
}

TEST(UserSection, FlatGeometryFileGivesTheParametricSection) {
  const CrossSection parametric = cross_section(load_design(designs / "flat.yaml"));
  const Design design = load_design(designs / "flat-user.yaml");
  ASSERT_EQ(design.geometry, designs / "flat-user.geo");
  const CrossSection user = cross_section(design);
  EXPECT_TRUE(user.mesh_file.empty());

  EXPECT_EQ(user.outline.vertices.size(), parametric.outline.vertices.size());
  EXPECT_EQ(user.membrane.vertices.size(), parametric.membrane.vertices.size());
  expect_relative(user.outline.area(), parametric.outline.area(), 1e-10, "outline area");
  expect_relative(user.membrane.area(), parametric.membrane.area(), 1e-10, "membrane area");
  expect_relative(user.chamber_volume, parametric.chamber_volume, 1e-10, "chamber volume");
  expect_relative(user.fluid_volume, parametric.fluid_volume, 1e-10, "fluid volume");
  expect_relative(user.membrane_volume, parametric.membrane_volume, 1e-10, "membrane volume");
  expect_relative(user.ring_volume, parametric.ring_volume, 1e-10, "ring volume");
  expect_relative(user.holder_volume, parametric.holder_volume, 1e-10, "holder volume");
  expect_relative(user.housing_volume, parametric.housing_volume, 1e-10, "housing volume");

  // The flat design's ring and holder are rectangles: boxes again, with the same corners.
  ASSERT_TRUE(user.ring_box && user.holder_box);
  EXPECT_EQ(user.ring_box->lower, parametric.ring_box->lower);
  EXPECT_EQ(user.ring_box->upper, parametric.ring_box->upper);
  EXPECT_EQ(user.holder_box->lower, parametric.holder_box->lower);
  EXPECT_EQ(user.holder_box->upper, parametric.holder_box->upper);

  const auto expect_point = [](const Point<2>& a, const Point<2>& b, const char* what) {
    EXPECT_NEAR((a - b).norm(), 0.0, 1e-15) << what;
  };
  expect_point(user.membrane_points.leading_edge, parametric.membrane_points.leading_edge, "leading edge");
  expect_point(user.membrane_points.midpoint, parametric.membrane_points.midpoint, "midpoint");
  expect_point(user.membrane_points.trailing_edge, parametric.membrane_points.trailing_edge, "trailing edge");

  // The lower flange everywhere along it; the upper flange's cone from the axis to its rounded corner
  // at the stator's side (r = 19 - 1 mm). There the user's line follows the corner's polyline, the
  // design's the cone it is cut from.
  for (double r = 4.0; r <= 26.0; r += 0.25)
    EXPECT_NEAR(user.lower_flange_z(r * mm), parametric.lower_flange_z(r * mm), 1e-15) << "lower flange at r = " << r;
  for (double r = 0.0; r <= 18.0; r += 0.25)
    EXPECT_NEAR(user.upper_flange_z(r * mm), parametric.upper_flange_z(r * mm), 1e-15) << "upper flange at r = " << r;
  for (double r = 5.0; r <= 22.0; r += 0.5)
    EXPECT_NEAR(user.membrane_thickness(r * mm), parametric.membrane_thickness(r * mm), 1e-15) << "thickness at r = " << r;
  EXPECT_NEAR(user.gaps.tip_upper, parametric.gaps.tip_upper, 1e-15);
  EXPECT_NEAR(user.gaps.tip_lower, parametric.gaps.tip_lower, 1e-15);
  EXPECT_NEAR(user.gaps.rim_lower, parametric.gaps.rim_lower, 1e-15);

  // The figures the meshes and the picture are placed by: all but the pump head's top, which for the
  // design is the cone at the stator's side and for a user the flange's end there (1 mm corner).
  const OutlineFigures& a = user.figures;
  const OutlineFigures& b = parametric.figures;
  for (const auto& [x, y, what] : {std::tuple{a.outlet_z, b.outlet_z, "outlet z"}, {a.outlet_radius, b.outlet_radius, "outlet r"},
                                   {a.inlet_z, b.inlet_z, "inlet z"}, {a.inlet_radius, b.inlet_radius, "inlet r"},
                                   {a.housing_radius, b.housing_radius, "housing r"},
                                   {a.housing_bottom_z, b.housing_bottom_z, "housing bottom"},
                                   {a.housing_top_z, b.housing_top_z, "housing top"},
                                   {a.stator_radius, b.stator_radius, "stator r"}, {a.stator_top_z, b.stator_top_z, "stator top"},
                                   {a.pump_head_radius, b.pump_head_radius, "pump head r"}})
    EXPECT_EQ(x, y) << what;
  EXPECT_GT(a.pump_head_top_z, b.pump_head_top_z);
  EXPECT_LT(a.pump_head_top_z, b.pump_head_top_z + 1.0 * mm);
}

TEST(UserSection, RingOfCircleArcsIsTheirInscribedPolygon) {
  // The flat geometry with the rectangular ring replaced by a disc of radius 1.5 mm about
  // (21, 28) mm, four builtin-kernel arcs of 32 pieces each: the inscribed 128-gon, area
  // (n/2) a² sin(2π/n), volume of revolution that area times 2π r_centre (Pappus).
  std::string geo = slurp(designs / "flat-user.geo");
  const std::regex ring_surface(R"(Physical Surface\("ring", (\d+)\) = \{\d+\};)");
  ASSERT_TRUE(std::regex_search(geo, ring_surface));
  geo = std::regex_replace(geo, ring_surface, "");
  geo += "Point(9001) = {0.021, 0.028, 0, 1};\n"
         "Point(9002) = {0.0225, 0.028, 0, 1}; Point(9003) = {0.021, 0.0295, 0, 1};\n"
         "Point(9004) = {0.0195, 0.028, 0, 1}; Point(9005) = {0.021, 0.0265, 0, 1};\n"
         "Circle(9001) = {9002, 9001, 9003}; Circle(9002) = {9003, 9001, 9004};\n"
         "Circle(9003) = {9004, 9001, 9005}; Circle(9004) = {9005, 9001, 9002};\n"
         "Physical Curve(\"ring\", 9001) = {9001, 9002, 9003, 9004};\n";
  const CrossSection section = cross_section(load_design(design_with_geometry("round-ring", "round-ring.geo", geo)));
  EXPECT_FALSE(section.ring_box);
  ASSERT_EQ(section.ring.size(), 128u);
  const double a = 1.5e-3, n = 128.0, pi = std::numbers::pi;
  const double area = n / 2.0 * a * a * std::sin(2.0 * pi / n);
  EXPECT_NEAR(section.ring_volume, 2.0 * pi * 21e-3 * area, 1e-9 * section.ring_volume);
  // Its level set: the distance to the polygon, zero on a vertex, minus the apothem at the centre.
  const auto ring = ring_level_set(section);
  EXPECT_NEAR(ring->value(Point<2>(22.5e-3, 28e-3)), 0.0, 1e-15);
  EXPECT_NEAR(ring->value(Point<2>(21e-3, 28e-3)), -a * std::cos(pi / n), 1e-12);
}

TEST(UserSection, MissingGroupIsAnInputErrorNamingGroupAndFile) {
  std::string geo = slurp(designs / "flat-user.geo");
  const std::regex holder_body(R"(Physical Surface\("holder_body", \d+\) = \{\d+\};)");
  ASSERT_TRUE(std::regex_search(geo, holder_body));
  const auto design = design_with_geometry("no-holder", "no-holder.geo", std::regex_replace(geo, holder_body, ""));
  const std::string message = load_error(design);
  EXPECT_NE(message.find("holder_body"), std::string::npos) << message;
  EXPECT_NE(message.find("no-holder.geo"), std::string::npos) << message;

  const std::regex inlet(R"(Physical Curve\("inlet", \d+\) = \{\d+\};)");
  const std::string without_inlet = load_error(design_with_geometry("no-inlet", "no-inlet.geo", std::regex_replace(geo, inlet, "")));
  EXPECT_NE(without_inlet.find("missing physical curve 'inlet'"), std::string::npos) << without_inlet;
}

TEST(UserSection, OpenOutlineAndVerticalFlangeAreInputErrors) {
  // flat-user.geo's line 2 is the outlet channel's wall (r = 4 mm, z from 0 up to the lower flange).
  const std::string geo = slurp(designs / "flat-user.geo");
  const std::string wall = "Physical Curve(\"wall\", 4) = {2, ", flange = "Physical Curve(\"lower_flange\", 6) = {3, 4};";
  ASSERT_NE(geo.find(wall), std::string::npos);
  ASSERT_NE(geo.find(flange), std::string::npos);
  std::string open = geo;
  open.replace(open.find(wall), wall.size(), "Physical Curve(\"wall\", 4) = {");
  const std::string not_closed = load_error(design_with_geometry("open", "open.geo", open));
  EXPECT_NE(not_closed.find("do not close into one loop: the point (4, 0) mm ends 1 of them"), std::string::npos) << not_closed;
  std::string vertical = open;
  vertical.replace(vertical.find(flange), flange.size(), "Physical Curve(\"lower_flange\", 6) = {2, 3, 4};");
  const std::string graph = load_error(design_with_geometry("vertical", "vertical.geo", vertical));
  EXPECT_NE(graph.find("key 'lower_flange'"), std::string::npos) << graph;
  EXPECT_NE(graph.find("vertical piece at r = 4 mm"), std::string::npos) << graph;
}

TEST(UserSection, StlAndUnknownFilesAreRefusedWithTheReason) {
  const std::string stl = load_error(design_with_geometry("stl", "pump.stl", "solid pump\nendsolid pump\n"));
  EXPECT_NE(stl.find("STL"), std::string::npos) << stl;
  EXPECT_NE(stl.find("3D solvers"), std::string::npos) << stl;
  EXPECT_NE(stl.find("geometry"), std::string::npos) << stl;
  const auto folder = std::filesystem::path(::testing::TempDir());
  std::ofstream(folder / "missing.yaml") << "geometry: not-there.geo\n";
  const std::string missing = load_error(folder / "missing.yaml");
  EXPECT_NE(missing.find("not-there.geo"), std::string::npos) << missing;
  std::ofstream(folder / "mixed.yaml") << "geometry: flat-user.geo\noutlet:\n  radius: 4\n  z: 0\n";
  const std::string mixed = load_error(folder / "mixed.yaml");
  EXPECT_NE(mixed.find("outlet"), std::string::npos) << mixed;
}

}  // namespace
}  // namespace wmbp::pump
