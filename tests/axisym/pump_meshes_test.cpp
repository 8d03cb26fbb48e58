// The pump's meshes from the cross-section: every boundary facet carries the tag of the outline edge
// it lies on, the meshes have the polygons' areas and volumes of revolution (polyline geometry, so to
// rounding), the membrane has at least 4 cells through its thickness, the counts grow like the
// refinement squared, and a .msh file written and read back is the same mesh.
#include "axisym/pump_meshes.hpp"
#include "axisym/pump_picture.hpp"
#include "mesh/gmsh_mesh.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace wmbp::axisym {
namespace {

const std::filesystem::path designs = std::filesystem::path(WMBP_SOURCE_DIR) / "data/designs";

pump::CrossSection section_of(const char* name) { return pump::cross_section(pump::load_design(designs / name)); }

/// Distance from a point to the segment [a, b] [m].
double distance_to_segment(const Point<2>& x, const Point<2>& a, const Point<2>& b) {
  const Vector<2> ab = b - a;
  const double t = std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (x - (a + t * ab)).norm();
}

/// Every boundary facet of the mesh lies on an edge of the polygon and carries that edge's tag.
void expect_boundary_tags_match(const mesh::SimplexMesh<2>& mesh, const pump::TaggedPolygon& polygon) {
  const double scale = mesh.bounding_box().diagonal().norm();
  int checked = 0;
  for (const mesh::Index f : mesh.boundary_facets()) {
    const auto points = mesh.facet_points(f);
    const int tag = mesh.facet_tag(f);
    ASSERT_NE(tag, mesh::no_tag) << "untagged boundary facet at " << points[0].transpose();
    bool on_its_edge = false;
    for (std::size_t k = 0; k < polygon.vertices.size() && !on_its_edge; ++k) {
      const auto& a = polygon.vertices[k];
      const auto& b = polygon.vertices[(k + 1) % polygon.vertices.size()];
      on_its_edge = facet_tag(polygon.edge_tags[k]) == tag && distance_to_segment(points[0], a, b) < 1e-12 * scale &&
                    distance_to_segment(points[1], a, b) < 1e-12 * scale;
    }
    EXPECT_TRUE(on_its_edge) << "facet tagged " << mesh.facet_tag_names().name(tag) << " at " << points[0].transpose();
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

double mesh_area(const mesh::SimplexMesh<2>& mesh) {
  double area = 0.0;
  for (mesh::Index c = 0; c < mesh.n_cells(); ++c) area += mesh.cell_measure(c);
  return area;
}

/// 2π Σ |K| r(centroid of K): exact for triangles, since r is linear [m^3].
double mesh_revolved_volume(const mesh::SimplexMesh<2>& mesh) {
  double moment = 0.0;
  for (mesh::Index c = 0; c < mesh.n_cells(); ++c) {
    const auto p = mesh.cell_points(c);
    moment += mesh.cell_measure(c) * (p[0][0] + p[1][0] + p[2][0]) / 3.0;
  }
  return 2.0 * std::numbers::pi * moment;
}

class BackgroundMesh : public ::testing::TestWithParam<const char*> {};

TEST_P(BackgroundMesh, TagsAreaVolumeAndCoarseDefault) {
  const auto section = section_of(GetParam());
  const auto mesh = background_mesh(section);
  expect_boundary_tags_match(mesh, section.outline);
  for (const char* name : {"axis", "inlet", "outlet", "wall", "upper_flange", "lower_flange"})
    EXPECT_FALSE(mesh.facets_with_tag(name).empty()) << name;
  EXPECT_NEAR(mesh_area(mesh), section.outline.area(), 1e-10 * section.outline.area());
  EXPECT_NEAR(mesh_revolved_volume(mesh), section.chamber_volume, 1e-10 * section.chamber_volume);
  // The default mesh of an operating point in about a minute (axisym/README.md, convergence: its flow
  // rate within a few per cent of the 1.6x finer mesh's).
  EXPECT_GE(mesh.n_vertices(), 4000);
  EXPECT_LE(mesh.n_vertices(), 10000);
  fmt::print("{}: background mesh {} vertices, {} triangles\n", GetParam(), mesh.n_vertices(), mesh.n_cells());
}

TEST_P(BackgroundMesh, SizesFollowTheZones) {
  const auto section = section_of(GetParam());
  const auto mesh = background_mesh(section);
  const BackgroundMeshSize sizes;
  // Longest edge of the cells whose centroid lies in a box [m].
  const auto largest_in = [&](const Point<2>& lower, const Point<2>& upper) {
    double largest = 0.0;
    for (mesh::Index c = 0; c < mesh.n_cells(); ++c) {
      const auto p = mesh.cell_points(c);
      const Point<2> centroid = (p[0] + p[1] + p[2]) / 3.0;
      if ((centroid.array() >= lower.array()).all() && (centroid.array() <= upper.array()).all())
        largest = std::max(largest, mesh.cell_diameter(c));
    }
    return largest;
  };
  const auto& d = section.design;
  // Between the membrane and the flanges, in the clearance and in the inlet channel: gmsh's edges stay
  // within 1.5 times the size asked for.
  EXPECT_LT(largest_in(Point<2>(8e-3, 12e-3), Point<2>(18e-3, 13e-3)), 1.5 * sizes.pump_head);
  EXPECT_LT(largest_in(Point<2>(d.stator.radius * 1e-3, section.ring_box->lower[1]),
                       Point<2>(section.ring_box->lower[0], section.ring_box->upper[1])), 1.5 * sizes.ring_gap);
  EXPECT_GT(largest_in(Point<2>(0, (d.housing.top_z + 2) * 1e-3), Point<2>(1, 1)), 0.5 * sizes.inlet);
}

TEST_P(BackgroundMesh, CountsGrowLikeTheRefinementSquared) {
  const auto section = section_of(GetParam());
  const auto coarse = background_mesh(section, {.refinement = 1.0});
  const auto fine = background_mesh(section, {.refinement = 2.0});
  const double ratio = static_cast<double>(fine.n_cells()) / coarse.n_cells();
  EXPECT_NEAR(ratio, 4.0, 0.6) << coarse.n_cells() << " -> " << fine.n_cells();
  EXPECT_NEAR(mesh_area(fine), section.outline.area(), 1e-10 * section.outline.area());
}

INSTANTIATE_TEST_SUITE_P(IllustrativeDesigns, BackgroundMesh, ::testing::Values("flat.yaml", "jshape.yaml"));

/// Cells through the thickness at radius r: the thickness over the largest diameter of the cells
/// that the vertical line r crosses.
double cells_through_thickness(const mesh::SimplexMesh<2>& mesh, const pump::Membrane& m, double r) {
  double largest = 0.0;
  for (mesh::Index c = 0; c < mesh.n_cells(); ++c) {
    const auto p = mesh.cell_points(c);
    const double lo = std::min({p[0][0], p[1][0], p[2][0]}), hi = std::max({p[0][0], p[1][0], p[2][0]});
    if (lo <= r && r <= hi) largest = std::max(largest, mesh.cell_diameter(c));
  }
  return m.thickness_at(r * 1e3) * 1e-3 / largest;
}

TEST(MembraneMesh, FourCellsThroughTheThicknessTagsAndVolume) {
  for (const char* name : {"flat.yaml", "jshape.yaml"}) {
    const auto section = section_of(name);
    const auto mesh = membrane_mesh(section);
    expect_boundary_tags_match(mesh, section.membrane);
    EXPECT_NEAR(mesh_area(mesh), section.membrane.area(), 1e-10 * section.membrane.area());
    EXPECT_NEAR(mesh_revolved_volume(mesh), section.membrane_volume, 1e-10 * section.membrane_volume);
    const auto& m = section.design.membrane;
    double fewest = 1e9;
    for (int k = 0; k <= 200; ++k) {
      const double r = (m.inner_radius + (m.outer_radius - m.inner_radius) * k / 200.0) * 1e-3;
      fewest = std::min(fewest, cells_through_thickness(mesh, m, r));
    }
    EXPECT_GE(fewest, 4.0) << name;
    // The rim, bonded to the holder, is one straight edge of the rim's thickness: its facets add up to it.
    double rim = 0.0;
    for (const mesh::Index f : mesh.facets_with_tag("holder")) rim += mesh.facet_measure(f);
    EXPECT_NEAR(rim, m.thickness_outer * 1e-3, 1e-15);
    fmt::print("{}: membrane mesh {} vertices, {} triangles, at least {:.2f} cells through the thickness\n", name,
               mesh.n_vertices(), mesh.n_cells(), fewest);
  }
}

TEST(MshFiles, WrittenMeshReadsBackWithItsTags) {
  const auto section = section_of("jshape.yaml");
  for (const auto& mesh : {background_mesh(section), membrane_mesh(section)}) {
    const auto file = std::filesystem::path(::testing::TempDir()) / "wmbp-pump-round-trip.msh";
    mesh::write_gmsh(mesh, file);
    const auto back = mesh::read_gmsh<2>(file);
    ASSERT_EQ(back.n_vertices(), mesh.n_vertices());
    ASSERT_EQ(back.n_cells(), mesh.n_cells());
    EXPECT_NEAR(mesh_area(back), mesh_area(mesh), 1e-14 * mesh_area(mesh));
    for (const auto& [name, tag] : mesh.facet_tag_names().entries()) {
      EXPECT_EQ(back.facet_tag_names().id(name), tag);
      EXPECT_EQ(back.facets_with_tag(name).size(), mesh.facets_with_tag(name).size()) << name;
    }
    EXPECT_EQ(back.region_names().entries(), mesh.region_names().entries());
  }
}

TEST(Picture, NamesEveryPartAndDrawsTheMesh) {
  const auto section = section_of("flat.yaml");
  const auto mesh = background_mesh(section);
  const std::string svg = cross_section_svg(section, &mesh);
  for (const char* part : {"inlet", "outlet", "housing", "stator", "magnet ring", "holder", "membrane", "upper flange",
                           "lower flange", "axis", "5 mm"})
    EXPECT_NE(svg.find(std::string(">") + part), std::string::npos) << part;
  EXPECT_EQ(svg.rfind("</svg>"), svg.size() - 7);
  // One line per mesh edge, one per outline edge, and a few for labels and the scale.
  std::size_t lines = 0;
  for (auto at = svg.find("<line"); at != std::string::npos; at = svg.find("<line", at + 1)) ++lines;
  EXPECT_GE(lines, static_cast<std::size_t>(mesh.n_facets()) + section.outline.vertices.size());
}

}  // namespace
}  // namespace wmbp::axisym
