#include "pump/user_section.hpp"

#include "core/errors.hpp"
#include "mesh/gmsh_mesh.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <tuple>

namespace wmbp::pump {
namespace {

constexpr std::array outline_tags{EdgeTag::axis, EdgeTag::inlet, EdgeTag::outlet, EdgeTag::wall, EdgeTag::upper_flange,
                                  EdgeTag::lower_flange};
constexpr std::array membrane_tags{EdgeTag::holder, EdgeTag::membrane_surface};

struct TaggedSegment {
  mesh::Segment2 ends;
  EdgeTag tag;
};

using Boundaries = std::map<std::string, mesh::PhysicalBoundary, std::less<>>;

/// The names every user geometry must hold, for the "allowed" part of the messages.
std::string required_groups() {
  std::vector<std::string> curves;
  for (const EdgeTag tag : outline_tags) curves.emplace_back(tag_name(tag));
  for (const EdgeTag tag : membrane_tags) curves.emplace_back(tag_name(tag));
  return fmt::format("physical surfaces fluid, membrane; physical curves {}; ring and holder_body as surfaces or "
                     "curves (axisym/README.md, user geometry)",
                     fmt::join(curves, ", "));
}

/// Reads a user geometry's physical groups and turns them into the polygons of a cross-section.
class UserGeometry {
 public:
  explicit UserGeometry(const std::filesystem::path& file) : source_(file.string()), groups_(mesh::physical_boundaries(file)) {}

  /// The segments of the physical group `name`; throws InputError if it is missing or of the wrong
  /// dimension (0: either).
  const std::vector<mesh::Segment2>& group(const std::string& name, int dimension, const std::string& meaning) const {
    const auto found = groups_.find(name);
    const char* kind = dimension == 1 ? "curve" : dimension == 2 ? "surface" : "group";
    if (found == groups_.end())
      throw InputError({source_, 0}, name, fmt::format("missing physical {} '{}' ({})", kind, name, meaning), required_groups());
    if (dimension != 0 && found->second.dimension != dimension)
      throw InputError({source_, 0}, name, fmt::format("'{}' must be a physical {} ({})", name, kind, meaning), required_groups());
    return found->second.segments;
  }

  /// The closed counter-clockwise polygon of the physical curves named by `tags`.
  TaggedPolygon tagged_loop(std::span<const EdgeTag> tags, const std::string& what) const {
    std::vector<TaggedSegment> pieces;
    for (const EdgeTag tag : tags)
      for (const auto& ends : group(std::string(tag_name(tag)), 1, "a part of the " + what + "'s boundary"))
        pieces.push_back({ends, tag});
    return closed_loop(pieces, what);
  }

  /// The polygon of a rigid body given as a physical surface or a closed physical curve.
  std::vector<Point<2>> body(const std::string& name, const std::string& meaning) const {
    std::vector<TaggedSegment> pieces;
    for (const auto& ends : group(name, 0, meaning)) pieces.push_back({ends, EdgeTag::wall});
    return closed_loop(pieces, name).vertices;
  }

  const std::string& source() const { return source_; }

 private:
  using Key = std::pair<double, double>;
  static Key key(const Point<2>& p) { return {p[0], p[1]}; }

  /// Chains segments that share end points (exactly: gmsh gives shared points one position) into one
  /// loop, oriented counter-clockwise, with collinear vertices between edges of one tag removed.
  TaggedPolygon closed_loop(const std::vector<TaggedSegment>& all_pieces, const std::string& what) const {
    std::vector<TaggedSegment> pieces;
    for (const auto& piece : all_pieces)
      if (key(piece.ends[0]) != key(piece.ends[1])) pieces.push_back(piece);
    std::map<Key, std::vector<std::size_t>> at_point;
    for (std::size_t k = 0; k < pieces.size(); ++k)
      for (const auto& end : pieces[k].ends) at_point[key(end)].push_back(k);
    for (const auto& [point, ends] : at_point)
      if (ends.size() != 2)
        throw InputError({source_, 0}, what,
                         fmt::format("the curves of the {} do not close into one loop: the point ({:.6g}, {:.6g}) mm "
                                     "ends {} of them",
                                     what, point.first * 1e3, point.second * 1e3, ends.size()),
                         "curves joined end to end, every point shared by exactly two");
    if (pieces.empty()) throw InputError({source_, 0}, what, fmt::format("the {} has no boundary curves", what));

    TaggedPolygon polygon;
    std::vector<bool> used(pieces.size(), false);
    std::size_t piece = 0;
    Point<2> from = pieces[0].ends[0];
    for (std::size_t n = 0; n < pieces.size() && !used[piece]; ++n) {
      used[piece] = true;
      const auto& ends = pieces[piece].ends;
      const Point<2> to = key(ends[0]) == key(from) ? ends[1] : ends[0];
      polygon.vertices.push_back(from);
      polygon.edge_tags.push_back(pieces[piece].tag);
      const auto& next = at_point.at(key(to));
      piece = next[0] == piece ? next[1] : next[0];
      from = to;
    }
    if (std::count(used.begin(), used.end(), true) != static_cast<std::ptrdiff_t>(pieces.size()))
      throw InputError({source_, 0}, what, fmt::format("the curves of the {} make more than one loop", what),
                       "one closed loop (no holes)");
    if (polygon.area() < 0.0) {
      const std::size_t n = polygon.vertices.size();
      TaggedPolygon reversed;
      for (std::size_t j = 0; j < n; ++j) {
        reversed.vertices.push_back(polygon.vertices[(n - j) % n]);
        reversed.edge_tags.push_back(polygon.edge_tags[n - 1 - j]);
      }
      polygon = std::move(reversed);
    }
    return starting_lowest_on_the_left(without_collinear_vertices(std::move(polygon)));
  }

  /// The loop from its vertex of smallest r (of those, smallest z), where the parametric polygons start
  /// (the outlet's centre, the membrane tip's lower corner): gmsh meshes a polygon written in the same
  /// order the same way.
  static TaggedPolygon starting_lowest_on_the_left(TaggedPolygon polygon) {
    const auto first = std::min_element(polygon.vertices.begin(), polygon.vertices.end(),
                                         [](const auto& a, const auto& b) { return std::tie(a[0], a[1]) < std::tie(b[0], b[1]); });
    const auto shift = first - polygon.vertices.begin();
    std::rotate(polygon.vertices.begin(), first, polygon.vertices.end());
    std::rotate(polygon.edge_tags.begin(), polygon.edge_tags.begin() + shift, polygon.edge_tags.end());
    return polygon;
  }

  /// A mesh's boundary has vertices along straight edges; they carry no shape and would hide that a
  /// body is a rectangle.
  static TaggedPolygon without_collinear_vertices(TaggedPolygon polygon) {
    for (bool removed = true; removed && polygon.vertices.size() > 3;) {
      removed = false;
      const std::size_t n = polygon.vertices.size();
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t before = (k + n - 1) % n;
        const Vector<2> in = polygon.vertices[k] - polygon.vertices[before];
        const Vector<2> out = polygon.vertices[(k + 1) % n] - polygon.vertices[k];
        const double cross = in[0] * out[1] - in[1] * out[0];
        if (polygon.edge_tags[before] == polygon.edge_tags[k] && in.dot(out) > 0.0 &&
            std::abs(cross) <= 1e-12 * in.norm() * out.norm()) {
          polygon.vertices.erase(polygon.vertices.begin() + static_cast<std::ptrdiff_t>(k));
          polygon.edge_tags.erase(polygon.edge_tags.begin() + static_cast<std::ptrdiff_t>(k));
          removed = true;
          break;
        }
      }
    }
    return polygon;
  }

  std::string source_;
  Boundaries groups_;
};

/// The vertical extent [z_min, z_max] of a polygon at radius r (r inside its radial range) [m].
std::pair<double, double> vertical_extent(const TaggedPolygon& polygon, double r) {
  double lower = std::numeric_limits<double>::infinity(), upper = -lower;
  const std::size_t n = polygon.vertices.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Point<2>& a = polygon.vertices[k];
    const Point<2>& b = polygon.vertices[(k + 1) % n];
    if (r < std::min(a[0], b[0]) || r > std::max(a[0], b[0])) continue;
    const auto include = [&](double z) {
      lower = std::min(lower, z);
      upper = std::max(upper, z);
    };
    if (a[0] == b[0]) {
      include(a[1]);
      include(b[1]);
    } else {
      include(a[1] + (r - a[0]) * (b[1] - a[1]) / (b[0] - a[0]));
    }
  }
  return {lower, upper};
}

/// A flange as z(r): piecewise linear through its vertices sorted by r; below the first vertex along
/// the first piece, beyond the last horizontally (a stator's side ends the upper flange; the line
/// carries on over the membrane's rim at that height).
class FlangeLine {
 public:
  FlangeLine(const TaggedPolygon& outline, EdgeTag tag, const std::string& source) {
    const std::size_t n = outline.vertices.size();
    for (std::size_t k = 0; k < n; ++k)
      if (outline.edge_tags[k] == tag) {
        points_.push_back(outline.vertices[k]);
        points_.push_back(outline.vertices[(k + 1) % n]);
      }
    std::sort(points_.begin(), points_.end(), [](const auto& a, const auto& b) { return std::tie(a[0], a[1]) < std::tie(b[0], b[1]); });
    points_.erase(std::unique(points_.begin(), points_.end()), points_.end());
    for (std::size_t k = 1; k < points_.size(); ++k)
      if (points_[k][0] == points_[k - 1][0])
        throw InputError({source, 0}, std::string(tag_name(tag)),
                         fmt::format("the {} has a vertical piece at r = {:.6g} mm; it must be a graph z(r)", tag_name(tag),
                                     points_[k][0] * 1e3),
                         "a flange rising or falling with r, no vertical parts (those belong to 'wall')");
    if (points_.size() < 2) throw InputError({source, 0}, std::string(tag_name(tag)), "the flange needs at least one curve");
  }

  double operator()(double r) const {
    if (r >= points_.back()[0]) return points_.back()[1];
    const auto after = std::max(points_.begin() + 1, std::upper_bound(points_.begin(), points_.end(), r,
                                                                      [](double value, const auto& p) { return value < p[0]; }));
    const Point<2>& a = *(after - 1);
    const Point<2>& b = *after;
    return a[1] + (r - a[0]) * (b[1] - a[1]) / (b[0] - a[0]);
  }

  double outer_radius() const { return points_.back()[0]; }

 private:
  std::vector<Point<2>> points_;
};

/// An axis-aligned rectangle as a box (4 vertices, every edge horizontal or vertical).
std::optional<RoundedBox> as_box(const std::vector<Point<2>>& polygon) {
  if (polygon.size() != 4) return std::nullopt;
  for (std::size_t k = 0; k < 4; ++k) {
    const Point<2>& a = polygon[k];
    const Point<2>& b = polygon[(k + 1) % 4];
    if (a[0] != b[0] && a[1] != b[1]) return std::nullopt;
  }
  return bounding_box(polygon);
}

double revolved_volume(const std::vector<Point<2>>& polygon) {
  return levelset::revolved_volume(levelset::closed_polygon(polygon));
}

OutlineFigures outline_figures(const TaggedPolygon& outline, const FlangeLine& upper_flange, double membrane_rim) {
  OutlineFigures f;
  const auto& v = outline.vertices;
  const std::size_t n = v.size();
  const auto largest_r_of = [&](EdgeTag tag) {
    double r = 0.0;
    for (std::size_t k = 0; k < n; ++k)
      if (outline.edge_tags[k] == tag) r = std::max({r, v[k][0], v[(k + 1) % n][0]});
    return r;
  };
  f.outlet_z = std::min_element(v.begin(), v.end(), [](const auto& a, const auto& b) { return a[1] < b[1]; })->y();
  f.inlet_z = std::max_element(v.begin(), v.end(), [](const auto& a, const auto& b) { return a[1] < b[1]; })->y();
  f.housing_radius = std::max_element(v.begin(), v.end(), [](const auto& a, const auto& b) { return a[0] < b[0]; })->x();
  f.outlet_radius = largest_r_of(EdgeTag::outlet);
  f.inlet_radius = largest_r_of(EdgeTag::inlet);
  f.housing_bottom_z = f.inlet_z;
  f.housing_top_z = f.outlet_z;
  std::vector<double> on_axis;
  for (const auto& p : v) {
    if (p[0] == f.housing_radius) f.housing_bottom_z = std::min(f.housing_bottom_z, p[1]);
    if (p[0] > f.inlet_radius) f.housing_top_z = std::max(f.housing_top_z, p[1]);
    if (p[0] == 0.0) on_axis.push_back(p[1]);
  }
  f.stator_radius = upper_flange.outer_radius();
  f.pump_head_radius = membrane_rim;
  f.pump_head_top_z = upper_flange(f.stator_radius);
  // On the axis from the top: the inlet boundary, the stator's top, the upper flange, the outlet.
  std::sort(on_axis.rbegin(), on_axis.rend());
  f.stator_top_z = on_axis.size() >= 4 ? on_axis[1] : f.housing_top_z;
  return f;
}

}  // namespace

CrossSection user_cross_section(const Design& design) {
  const UserGeometry geometry(design.geometry);
  geometry.group("fluid", 2, "the fixed fluid domain");
  geometry.group("membrane", 2, "the membrane at rest");
  CrossSection section;
  section.design = design;
  section.outline = geometry.tagged_loop(outline_tags, "fluid outline");
  section.membrane = geometry.tagged_loop(membrane_tags, "membrane");
  section.ring = geometry.body("ring", "the magnet ring's cross-section");
  section.ring_box = as_box(section.ring);
  section.holder = geometry.body("holder_body", "the holder's cross-section");
  section.holder_box = as_box(section.holder);
  if (design.geometry.extension() == ".msh") section.mesh_file = design.geometry;

  const FlangeLine lower(section.outline, EdgeTag::lower_flange, geometry.source());
  const FlangeLine upper(section.outline, EdgeTag::upper_flange, geometry.source());
  section.lower_flange_line = lower;
  section.upper_flange_line = upper;

  const auto& m = section.membrane.vertices;
  const double tip = std::min_element(m.begin(), m.end(), [](const auto& a, const auto& b) { return a[0] < b[0]; })->x();
  const double rim = std::max_element(m.begin(), m.end(), [](const auto& a, const auto& b) { return a[0] < b[0]; })->x();
  section.membrane_thickness = [membrane = section.membrane, tip, rim](double r) {
    const auto [lower_z, upper_z] = vertical_extent(membrane, std::clamp(r, tip, rim));
    return upper_z - lower_z;
  };
  const auto mid_plane = [&](double r) {
    const auto [lower_z, upper_z] = vertical_extent(section.membrane, r);
    return Point<2>(r, (lower_z + upper_z) / 2.0);
  };
  section.membrane_points = {mid_plane(tip), mid_plane((tip + rim) / 2.0), mid_plane(rim)};
  section.figures = outline_figures(section.outline, upper, rim);

  section.chamber_volume = section.outline.revolved_volume();
  section.membrane_volume = section.membrane.revolved_volume();
  section.ring_volume = revolved_volume(section.ring);
  section.holder_volume = revolved_volume(section.holder);
  section.fluid_volume = section.chamber_volume - section.membrane_volume - section.ring_volume - section.holder_volume;
  const double R = section.figures.housing_radius;
  section.housing_volume = std::numbers::pi * R * R * (section.figures.housing_top_z - section.figures.housing_bottom_z);

  const auto gap_above = [&](double r) { return upper(r) - vertical_extent(section.membrane, r).second; };
  const auto gap_below = [&](double r) { return vertical_extent(section.membrane, r).first - lower(r); };
  section.gaps = {gap_above(tip), gap_below(tip), gap_above(rim), gap_below(rim)};
  return section;
}

}  // namespace wmbp::pump
