// The gmsh door: meshes from .geo text and files, physical groups as tags, size controls, and
// InputError for files that cannot be read; several overlapping meshes in one file read back region
// by region; the boundaries of physical groups from a geometry (sampled arcs: the inscribed polygon's
// perimeter) and from a mesh (its boundary facets).
#include "core/errors.hpp"
#include "mesh/gmsh_mesh.hpp"
#include "mesh_measures.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <numbers>

namespace wmbp::mesh {
namespace {

const std::filesystem::path data_dir = std::filesystem::path(WMBP_SOURCE_DIR) / "tests/mesh/data";

/// The unit disc by gmsh's built-in kernel with element size h; boundary "wall", region "blood".
std::string disc_geo(double h, const std::string& extra = "") {
  return fmt::format(R"(
h = {};
Point(1) = {{0, 0, 0, h}}; Point(2) = {{1, 0, 0, h}}; Point(3) = {{0, 1, 0, h}};
Point(4) = {{-1, 0, 0, h}}; Point(5) = {{0, -1, 0, h}};
Circle(1) = {{2, 1, 3}}; Circle(2) = {{3, 1, 4}}; Circle(3) = {{4, 1, 5}}; Circle(4) = {{5, 1, 2}};
Curve Loop(1) = {{1, 2, 3, 4}};
Plane Surface(1) = {{1}};
Physical Curve("wall") = {{1, 2, 3, 4}};
Physical Surface("blood") = {{1}};
{}
)", h, extra);
}

const std::string unit_ball_geo = R"(
SetFactory("OpenCASCADE");
Sphere(1) = {0, 0, 0, 1};
Physical Surface("wall") = {1};
Physical Volume("blood") = {1};
)";

using testing::tagged_measure;
using testing::total_measure;

/// Observed order of the error between two mesh sizes.
double rate(double coarse_error, double fine_error, double coarse_h, double fine_h) {
  return std::log(coarse_error / fine_error) / std::log(coarse_h / fine_h);
}

/// Least-squares slope of log(error) over log(h): the order of a sequence whose errors scatter.
double fitted_rate(const std::vector<double>& sizes, const std::vector<double>& errors) {
  const auto n = static_cast<double>(sizes.size());
  double mean_x = 0.0, mean_y = 0.0;
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    mean_x += std::log(sizes[k]) / n;
    mean_y += std::log(errors[k]) / n;
  }
  double sxy = 0.0, sxx = 0.0;
  for (std::size_t k = 0; k < sizes.size(); ++k) {
    sxy += (std::log(sizes[k]) - mean_x) * (std::log(errors[k]) - mean_y);
    sxx += std::pow(std::log(sizes[k]) - mean_x, 2);
  }
  return sxy / sxx;
}

TEST(MeshGmsh, DiscAreaConvergesAtSecondOrderWithNamedGroups) {
  const GmshSession session;
  std::vector<double> errors;
  const std::vector<double> sizes = {0.2, 0.1, 0.05};
  for (const double h : sizes) {
    const auto mesh = mesh_from_geo<2>(disc_geo(h));
    errors.push_back(std::abs(total_measure(mesh) - std::numbers::pi));
    std::cout << fmt::format("disc h = {:5.3f}: {:7d} triangles, area error {:.3e}\n", h, mesh.n_cells(), errors.back());
    EXPECT_NEAR(tagged_measure(mesh, "wall"), 2.0 * std::numbers::pi, 2.0 * h * h);
    // every boundary facet is on the wall, and every cell in the blood region
    for (const Index f : mesh.boundary_facets()) EXPECT_EQ(mesh.facet_tag(f), mesh.facet_tag_names().id("wall"));
    for (Index c = 0; c < mesh.n_cells(); ++c) EXPECT_EQ(mesh.cell_region(c), mesh.region_names().id("blood"));
  }
  for (std::size_t k = 1; k < sizes.size(); ++k)
    EXPECT_NEAR(rate(errors[k - 1], errors[k], sizes[k - 1], sizes[k]), 2.0, 0.15) << "level " << k;
}

TEST(MeshGmsh, BallVolumeConvergesAtSecondOrder) {
  const GmshSession session;
  std::vector<double> errors;
  const std::vector<double> sizes = {0.3, 0.2, 0.125, 0.09};
  for (const double h : sizes) {
    const auto mesh = mesh_from_geo<3>(unit_ball_geo, {.min_size = 0.0, .max_size = h, .size_at = {}});
    errors.push_back(std::abs(total_measure(mesh) - 4.0 / 3.0 * std::numbers::pi));
    std::cout << fmt::format("ball h = {:5.3f}: {:7d} tetrahedra, volume error {:.3e}\n", h, mesh.n_cells(), errors.back());
    EXPECT_NEAR(tagged_measure(mesh, "wall"), 4.0 * std::numbers::pi, 3.0 * h * h);
    EXPECT_EQ(mesh.facets_with_tag("wall").size(), mesh.boundary_facets().size());
    EXPECT_EQ(mesh.cell_region(0), mesh.region_names().id("blood"));
  }
  // unstructured surface triangulations scatter the error around C h^2: fit the order
  EXPECT_NEAR(fitted_rate(sizes, errors), 2.0, 0.15);
}

/// Largest diameter of the cells within `radius` of `centre` [m].
double largest_cell_near(const SimplexMesh<2>& mesh, const Point<2>& centre, double radius) {
  double largest = 0.0;
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    Point<2> centroid = Point<2>::Zero();
    for (const auto& x : mesh.cell_points(c)) centroid += x / 3.0;
    if ((centroid - centre).norm() < radius) largest = std::max(largest, mesh.cell_diameter(c));
  }
  return largest;
}

TEST(MeshGmsh, SizeCallbackRefinesAroundAPoint) {
  const Point<2> focus(0.5, 0.0);
  const auto uniform = mesh_from_geo<2>(disc_geo(0.2));
  const auto refined = mesh_from_geo<2>(disc_geo(0.2), {.min_size = 0.0, .max_size = 0.0, .size_at = [&](const Point<2>& x) {
                                          return 0.02 + 0.5 * (x - focus).norm();
                                        }});
  EXPECT_GT(refined.n_cells(), uniform.n_cells());
  EXPECT_LT(largest_cell_near(refined, focus, 0.05), 0.06);
  EXPECT_GT(largest_cell_near(uniform, focus, 0.2), 0.15);
}

TEST(MeshGmsh, DistanceThresholdFieldInGeoTextRefinesNearACurve) {
  const auto mesh = mesh_from_geo<2>(disc_geo(0.2, R"(
Field[1] = Distance; Field[1].CurvesList = {1};
Field[2] = Threshold; Field[2].InField = 1; Field[2].SizeMin = 0.02; Field[2].SizeMax = 0.2;
Field[2].DistMin = 0.05; Field[2].DistMax = 0.3;
Background Field = 2;
)"));
  const double angle = std::numbers::pi / 4;  // the middle of curve 1, the first quadrant arc
  EXPECT_LT(largest_cell_near(mesh, Point<2>(0.97 * std::cos(angle), 0.97 * std::sin(angle)), 0.03), 0.05);
  EXPECT_GT(largest_cell_near(mesh, Point<2>(-0.5, -0.2), 0.1), 0.12);
}

TEST(MeshGmsh, MaxSizeBoundsTheCells) {
  const auto mesh = mesh_from_geo<2>(disc_geo(0.5), {.min_size = 0.0, .max_size = 0.1, .size_at = {}});
  for (Index c = 0; c < mesh.n_cells(); ++c) EXPECT_LT(mesh.cell_diameter(c), 0.2);
}

TEST(MeshGmsh, ReadsMsh41FileWithPhysicalGroups) {
  const auto mesh = read_gmsh<2>(data_dir / "unit_square.msh");
  EXPECT_NEAR(total_measure(mesh), 1.0, 1e-14);
  EXPECT_NEAR(tagged_measure(mesh, "inflow"), 1.0, 1e-14);
  EXPECT_NEAR(tagged_measure(mesh, "outflow"), 1.0, 1e-14);
  EXPECT_NEAR(tagged_measure(mesh, "walls"), 2.0, 1e-14);
  for (const Index f : mesh.facets_with_tag("inflow"))
    for (const auto& x : mesh.facet_points(f)) EXPECT_DOUBLE_EQ(x[0], 0.0);
  EXPECT_EQ(mesh.cell_region(0), mesh.region_names().id("fluid"));
}

TEST(MeshGmsh, MeshesGeoFileOnLoad) {
  const auto from_geo = read_gmsh<2>(data_dir / "unit_square.geo");
  EXPECT_NEAR(total_measure(from_geo), 1.0, 1e-14);
  EXPECT_EQ(from_geo.facet_tag_names().entries().size(), 3u);
}

/// Writes `text` to a fresh file in the temporary directory and returns its path.
std::filesystem::path write_temporary(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / fmt::format("wmbp-mesh-test-{}-{}", ::testing::UnitTest::GetInstance()->random_seed(), name);
  std::ofstream(path) << text;
  return path;
}

/// Expects InputError whose location and message name `file`.
template <class Read>
void expect_input_error_naming(const std::string& file, Read&& read) {
  try {
    read();
    FAIL() << "no InputError for " << file;
  } catch (const InputError& error) {
    EXPECT_EQ(error.where().file, file);
    EXPECT_NE(std::string(error.what()).find(file), std::string::npos) << error.what();
  }
}

TEST(MeshGmsh, MissingFileIsInputError) {
  const std::string missing = (data_dir / "no_such_mesh.msh").string();
  expect_input_error_naming(missing, [&] { read_gmsh<2>(missing); });
}

TEST(MeshGmsh, MalformedFilesAreInputErrors) {
  const auto garbage = write_temporary("garbage.msh", "this is not a mesh\n");
  expect_input_error_naming(garbage.string(), [&] { read_gmsh<2>(garbage); });
  const auto truncated = write_temporary("truncated.msh", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 3 1 3\n2 1 0 3\n");
  expect_input_error_naming(truncated.string(), [&] { read_gmsh<2>(truncated); });
  const auto bad_geo = write_temporary("bad.geo", "Point(1) = {0, 0, 0, 0.1};\nCircle(1) = {1, 2};\n");
  expect_input_error_naming(bad_geo.string(), [&] { read_gmsh<2>(bad_geo); });
  for (const auto& path : {garbage, truncated, bad_geo}) std::filesystem::remove(path);
  // gmsh keeps working after a malformed file
  EXPECT_NEAR(total_measure(read_gmsh<2>(data_dir / "unit_square.msh")), 1.0, 1e-14);
}

TEST(MeshGmsh, MalformedGeoTextIsInputError) {
  expect_input_error_naming("<geo text>", [] { mesh_from_geo<2>("Point(1) = {0, 0, 0};\nLine(1) = {1, 7};\n"); });
}

TEST(MeshGmsh, RejectsQuadrilateralsAndSecondOrderElements) {
  EXPECT_THROW(mesh_from_geo<2>(disc_geo(0.3, "Recombine Surface{1};")), InputError);
  EXPECT_THROW(mesh_from_geo<2>(disc_geo(0.3, "Mesh.ElementOrder = 2;")), InputError);
}

const std::string unit_square_geo = R"(
Point(1) = {0, 0, 0, 0.25}; Point(2) = {1, 0, 0, 0.25}; Point(3) = {1, 1, 0, 0.25}; Point(4) = {0, 1, 0, 0.25};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Physical Curve("edge") = {1, 2, 3, 4};
Physical Surface("tissue") = {1};
)";

TEST(MeshGmsh, OverlappingMeshesInOneFileReadBackRegionByRegion) {
  // The disc and the square share tag and region number 1: in one file the square's groups take the
  // next free numbers, and each region comes back with only its own facets and names.
  const auto disc = mesh_from_geo<2>(disc_geo(0.2));
  const auto square = mesh_from_geo<2>(unit_square_geo);
  const auto file = write_temporary("two.msh", "");
  write_gmsh<2>({&disc, &square}, file);
  const auto disc_again = read_gmsh_region<2>(file, "blood");
  const auto square_again = read_gmsh_region<2>(file, "tissue");
  for (const auto& [read, written] : {std::pair{&disc_again, &disc}, std::pair{&square_again, &square}}) {
    EXPECT_EQ(read->n_vertices(), written->n_vertices());
    EXPECT_EQ(read->n_cells(), written->n_cells());
    EXPECT_NEAR(total_measure(*read), total_measure(*written), 1e-14);
    EXPECT_EQ(read->facet_tag_names().entries().size(), 1u);
  }
  EXPECT_NEAR(tagged_measure(disc_again, "wall"), tagged_measure(disc, "wall"), 1e-14);
  EXPECT_NEAR(tagged_measure(square_again, "edge"), 4.0, 1e-14);
  EXPECT_FALSE(disc_again.facet_tag_names().find("edge"));
  expect_input_error_naming(file.string(), [&] { read_gmsh_region<2>(file, "bone"); });
  std::filesystem::remove(file);
}

TEST(MeshGmsh, PhysicalBoundariesOfAGeometryAndOfAMesh) {
  // The unit disc's four arcs sampled in 32 pieces each: the inscribed 128-gon, perimeter
  // 2 n sin(π/n); the surface's boundary is the same curves.
  const auto geo = write_temporary("disc.geo", disc_geo(0.2));
  const auto length = [](const std::vector<Segment2>& segments) {
    double sum = 0.0;
    for (const auto& s : segments) sum += (s[1] - s[0]).norm();
    return sum;
  };
  const auto from_geometry = physical_boundaries(geo);
  ASSERT_EQ(from_geometry.count("wall"), 1u);
  EXPECT_EQ(from_geometry.at("wall").dimension, 1);
  EXPECT_EQ(from_geometry.at("wall").segments.size(), 128u);
  const double n = 128.0, pi = std::numbers::pi;
  EXPECT_NEAR(length(from_geometry.at("wall").segments), 2.0 * n * std::sin(pi / n), 1e-14);
  EXPECT_EQ(from_geometry.at("blood").dimension, 2);
  EXPECT_NEAR(length(from_geometry.at("blood").segments), 2.0 * n * std::sin(pi / n), 1e-14);
  // A mesh's groups: the wall's facets, and the triangles' boundary edges for the surface.
  const auto mesh = mesh_from_geo<2>(disc_geo(0.2));
  const auto msh = write_temporary("disc.msh", "");
  write_gmsh(mesh, msh);
  const auto from_mesh = physical_boundaries(msh);
  EXPECT_EQ(from_mesh.at("wall").segments.size(), mesh.facets_with_tag("wall").size());
  EXPECT_NEAR(length(from_mesh.at("wall").segments), tagged_measure(mesh, "wall"), 1e-14);
  EXPECT_NEAR(length(from_mesh.at("blood").segments), tagged_measure(mesh, "wall"), 1e-14);
  std::filesystem::remove(geo);
  std::filesystem::remove(msh);
}

TEST(MeshGmsh, ThreeDimensionalFileReadAsTwoDimensionalIsInputError) {
  EXPECT_THROW(mesh_from_geo<2>(unit_ball_geo, {.min_size = 0.0, .max_size = 0.5, .size_at = {}}), InputError);
}

}  // namespace
}  // namespace wmbp::mesh
