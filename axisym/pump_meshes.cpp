#include "axisym/pump_meshes.hpp"

#include "mesh/gmsh_mesh.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <utility>

namespace wmbp::axisym {
namespace {

/// Distance from a point to an axis-aligned box (0 inside) [m].
double distance_to_box(const Point<2>& x, const Point<2>& lower, const Point<2>& upper) {
  const Vector<2> outside = (lower - x).cwiseMax(x - upper).cwiseMax(0.0);
  return outside.norm();
}

/// gmsh .geo text of polygons, each a plane surface in a physical surface of its own, the edges of
/// tagged polygons in physical curves by tag. Coordinates at full precision so that the mesh's area
/// is the polygon's to rounding. Point sizes are left large: the size callback decides.
class GeoText {
 public:
  /// Adds a polygon whose edge k (vertex k to k + 1) carries tags[k]; no tags: its edges are in no
  /// physical curve.
  void add(const std::vector<Point<2>>& vertices, const std::vector<pump::EdgeTag>& tags, const std::string& region) {
    const std::size_t n = vertices.size(), first = points_ + 1;
    std::vector<std::size_t> loop;
    for (std::size_t k = 0; k < n; ++k)
      text_ += fmt::format("Point({}) = {{{:.17g}, {:.17g}, 0, 1}};\n", first + k, vertices[k][0], vertices[k][1]);
    for (std::size_t k = 0; k < n; ++k) {
      text_ += fmt::format("Line({}) = {{{}, {}}};\n", first + k, first + k, first + (k + 1) % n);
      if (!tags.empty()) lines_by_tag_[tags[k]].push_back(first + k);
      loop.push_back(first + k);
    }
    ++surfaces_;
    text_ += fmt::format("Curve Loop({0}) = {{{1}}};\nPlane Surface({0}) = {{{0}}};\n", surfaces_, fmt::join(loop, ", "));
    regions_.emplace_back(region, surfaces_);
    points_ += n;
  }

  std::string text() const {
    std::string geo = text_;
    for (const auto& [tag, lines] : lines_by_tag_)
      geo += fmt::format("Physical Curve(\"{}\", {}) = {{{}}};\n", pump::tag_name(tag), facet_tag(tag), fmt::join(lines, ", "));
    for (const auto& [region, surface] : regions_)
      geo += fmt::format("Physical Surface(\"{}\", {}) = {{{}}};\n", region, surface, surface);
    return geo;
  }

 private:
  std::string text_;
  std::size_t points_ = 0;
  int surfaces_ = 0;
  std::map<pump::EdgeTag, std::vector<std::size_t>> lines_by_tag_;
  std::vector<std::pair<std::string, int>> regions_;
};

std::string polygon_geo(const pump::TaggedPolygon& polygon, const std::string& region) {
  GeoText geo;
  geo.add(polygon.vertices, polygon.edge_tags, region);
  return geo.text();
}

}  // namespace

int facet_tag(pump::EdgeTag tag) { return static_cast<int>(tag) + 1; }

double background_size_at(const pump::CrossSection& section, const BackgroundMeshSize& sizes, const Point<2>& x) {
  const pump::OutlineFigures& f = section.figures;
  const double margin = sizes.stroke_margin;
  // The pump head: from the lower flange's flat part to the upper flange at the stator's edge, out to
  // the holder (the membrane, its rim and the narrowing gaps, where contact happens).
  const double head_outer = f.pump_head_radius;
  const Point<2> head_lower(0.0, section.lower_flange_z(head_outer));
  const Point<2> head_upper(head_outer + margin, f.pump_head_top_z + margin);
  // The clearance between stator and ring over the ring's stroke.
  const pump::RoundedBox ring = section.ring_box ? *section.ring_box : pump::bounding_box(section.ring);
  const Point<2> gap_lower(f.stator_radius, ring.lower[1] - margin);
  const Point<2> gap_upper(ring.lower[0], ring.upper[1] + margin);
  // The moving bodies' neighbourhood: ring and holder, grown by the stroke.
  const pump::RoundedBox holder = pump::bounding_box(section.holder);
  const Vector<2> grow = Vector<2>::Constant(margin);

  const double base = x[1] > f.housing_top_z ? sizes.inlet : sizes.chamber;
  const auto graded = [&](double size, double distance) { return size + sizes.grading * distance; };
  const double size = std::min({base, graded(sizes.pump_head, distance_to_box(x, head_lower, head_upper)),
                                graded(sizes.ring_gap, distance_to_box(x, gap_lower, gap_upper)),
                                graded(sizes.bodies, distance_to_box(x, ring.lower - grow, ring.upper + grow)),
                                graded(sizes.bodies, distance_to_box(x, holder.lower - grow, holder.upper + grow))});
  return size / sizes.refinement;
}

mesh::SimplexMesh<2> background_mesh(const pump::CrossSection& section, const BackgroundMeshSize& sizes) {
  if (!section.mesh_file.empty()) return mesh::read_gmsh_region<2>(section.mesh_file, "fluid");
  mesh::MeshSizeControls<2> controls;
  controls.size_at = [&section, sizes](const Point<2>& x) { return background_size_at(section, sizes, x); };
  return mesh::mesh_from_geo<2>(polygon_geo(section.outline, "fluid"), controls);
}

mesh::SimplexMesh<2> membrane_mesh(const pump::CrossSection& section, const MembraneMeshSize& sizes) {
  if (!section.mesh_file.empty()) return mesh::read_gmsh_region<2>(section.mesh_file, "membrane");
  mesh::MeshSizeControls<2> controls;
  controls.size_at = [thickness = section.membrane_thickness, sizes](const Point<2>& x) {
    return thickness(x[0]) / (sizes.cells_through_thickness * sizes.refinement);
  };
  return mesh::mesh_from_geo<2>(polygon_geo(section.membrane, "membrane"), controls);
}

std::string cross_section_geo(const pump::CrossSection& section) {
  GeoText geo;
  geo.add(section.outline.vertices, section.outline.edge_tags, "fluid");
  geo.add(section.membrane.vertices, section.membrane.edge_tags, "membrane");
  geo.add(section.ring, {}, "ring");
  geo.add(section.holder, {}, "holder_body");
  return fmt::format("// The (r, z) cross-section of {} in metres, with the physical groups of a user geometry\n"
                     "// (axisym/README.md, user geometry): edit it and name it in a design file, geometry: FILE.\n{}",
                     section.design.file.filename().string(), geo.text());
}

void write_cross_section_msh(const pump::CrossSection& section, const mesh::SimplexMesh<2>& background,
                             const mesh::SimplexMesh<2>& membrane, const std::filesystem::path& file) {
  // The rigid bodies only need their outlines: gmsh's default size (the points' size 1 m) makes a few
  // triangles whose boundary is the polygon.
  const auto body_mesh = [](const std::vector<Point<2>>& polygon, const std::string& region) {
    GeoText geo;
    geo.add(polygon, {}, region);
    return mesh::mesh_from_geo<2>(geo.text());
  };
  const auto ring = body_mesh(section.ring, "ring");
  const auto holder = body_mesh(section.holder, "holder_body");
  mesh::write_gmsh<2>({&background, &membrane, &ring, &holder}, file);
}

}  // namespace wmbp::axisym
