#include "pump/cross_section.hpp"

#include "levelset/shapes.hpp"
#include "levelset/surface_distance.hpp"
#include "pump/user_section.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace wmbp::pump {
namespace {

constexpr double mm = 1e-3;
/// Segments of a quarter circle in the polylines of rounded corners: the chord error is
/// r (1 - cos(π/32)) ≈ 0.5 % of the radius, well below the finest mesh size near the corners.
constexpr int segments_per_quarter = 8;

Point<2> at(double r_mm, double z_mm) { return {r_mm * mm, z_mm * mm}; }

/// Builds a closed polygon edge by edge: each added point ends an edge that carries the given tag.
class PolygonBuilder {
 public:
  explicit PolygonBuilder(const Point<2>& start) { polygon_.vertices.push_back(start); }

  void line_to(const Point<2>& point, EdgeTag tag) {
    polygon_.edge_tags.push_back(tag);
    polygon_.vertices.push_back(point);
  }

  /// Arc about `center` from the current point to the angle `end_angle` [rad], the short way round,
  /// as a polyline.
  void arc_to(const Point<2>& center, double end_angle, EdgeTag tag) {
    const Vector<2> from = polygon_.vertices.back() - center;
    const double radius = from.norm();
    const double start_angle = std::atan2(from[1], from[0]);
    double sweep = end_angle - start_angle;
    if (sweep > std::numbers::pi) sweep -= 2.0 * std::numbers::pi;
    if (sweep < -std::numbers::pi) sweep += 2.0 * std::numbers::pi;
    const int n = std::max(2, static_cast<int>(std::ceil(std::abs(sweep) / (std::numbers::pi / 2.0) * segments_per_quarter)));
    for (int k = 1; k <= n; ++k) {
      const double angle = start_angle + sweep * k / n;
      line_to(center + radius * Vector<2>(std::cos(angle), std::sin(angle)), tag);
    }
  }

  TaggedPolygon close(EdgeTag tag) {
    polygon_.edge_tags.push_back(tag);
    return std::move(polygon_);
  }

 private:
  TaggedPolygon polygon_;
};

double lower_flange_z_mm(const Design& d, double r) {
  const auto& lf = d.lower_flange;
  if (r >= lf.cone_outer_radius) return lf.outer_z;
  return lf.inner_z + (r - d.outlet.radius) * (lf.outer_z - lf.inner_z) / (lf.cone_outer_radius - d.outlet.radius);
}

/// The fixed fluid domain, counter-clockwise from the outlet's centre.
TaggedPolygon fluid_outline(const Design& d) {
  const double R = d.stator.radius, c = d.stator.corner_radius;
  PolygonBuilder outline(at(0.0, d.outlet.z));
  outline.line_to(at(d.outlet.radius, d.outlet.z), EdgeTag::outlet);
  outline.line_to(at(d.outlet.radius, d.lower_flange.inner_z), EdgeTag::wall);
  outline.line_to(at(d.lower_flange.cone_outer_radius, d.lower_flange.outer_z), EdgeTag::lower_flange);
  outline.line_to(at(d.housing.inner_radius, d.lower_flange.outer_z), EdgeTag::lower_flange);
  outline.line_to(at(d.housing.inner_radius, d.housing.top_z), EdgeTag::wall);
  outline.line_to(at(d.inlet.radius, d.housing.top_z), EdgeTag::wall);
  outline.line_to(at(d.inlet.radius, d.inlet.top_z), EdgeTag::wall);
  outline.line_to(at(0.0, d.inlet.top_z), EdgeTag::inlet);
  outline.line_to(at(0.0, d.stator.top_z), EdgeTag::axis);
  // The stator's top, its rounded upper corner and its side.
  const double flange_at_side = d.upper_flange.z_at(R);
  if (c > 0.0) {
    outline.line_to(at(R - c, d.stator.top_z), EdgeTag::wall);
    outline.arc_to(at(R - c, d.stator.top_z - c), 0.0, EdgeTag::wall);
  } else {
    outline.line_to(at(R, d.stator.top_z), EdgeTag::wall);
  }
  // The lower corner: a circle of radius c inside the stator tangent to its side (r = R) and to the
  // cone z = z_at(R) + k (r - R); its centre lies at r = R - c, c above the cone along the normal.
  const double k = (d.upper_flange.outer_z - d.upper_flange.inner_z) / (d.upper_flange.outer_radius - d.upper_flange.inner_radius);
  const double s = std::sqrt(1.0 + k * k);
  if (c > 0.0) {
    const double center_z = flange_at_side - k * c + c * s;
    outline.line_to(at(R, center_z), EdgeTag::wall);
    outline.arc_to(at(R - c, center_z), std::atan2(-1.0 / s, k / s), EdgeTag::upper_flange);
  } else {
    outline.line_to(at(R, flange_at_side), EdgeTag::wall);
  }
  outline.line_to(at(0.0, d.upper_flange.z_at(0.0)), EdgeTag::upper_flange);
  return outline.close(EdgeTag::axis);
}

TaggedPolygon membrane_polygon(const Membrane& m) {
  PolygonBuilder membrane(at(m.inner_radius, m.mid_z - m.thickness_inner / 2.0));
  membrane.line_to(at(m.outer_radius, m.mid_z - m.thickness_outer / 2.0), EdgeTag::membrane_surface);
  membrane.line_to(at(m.outer_radius, m.mid_z + m.thickness_outer / 2.0), EdgeTag::holder);
  membrane.line_to(at(m.inner_radius, m.mid_z + m.thickness_inner / 2.0), EdgeTag::membrane_surface);
  return membrane.close(EdgeTag::membrane_surface);
}

/// The J: a foot of the rim's thickness bonded to the rim edge, turning up through two arcs into the
/// wall inner_radius <= r <= outer_radius that rises to top_z. Counter-clockwise from the rim's
/// lower corner.
TaggedPolygon j_holder_polygon(const Holder& h, const Membrane& m) {
  const double rim_bottom = m.mid_z - m.thickness_outer / 2.0, rim_top = m.mid_z + m.thickness_outer / 2.0;
  const double ro = h.bend_outer_radius, ri = h.bend_inner_radius;
  constexpr double down = -std::numbers::pi / 2.0;
  PolygonBuilder j(at(m.outer_radius, rim_bottom));
  if (h.outer_radius - ro > m.outer_radius) j.line_to(at(h.outer_radius - ro, rim_bottom), EdgeTag::holder);
  j.arc_to(at(h.outer_radius - ro, rim_bottom + ro), 0.0, EdgeTag::holder);
  j.line_to(at(h.outer_radius, h.top_z), EdgeTag::holder);
  j.line_to(at(h.inner_radius, h.top_z), EdgeTag::holder);
  if (ri > 0.0) {
    j.line_to(at(h.inner_radius, rim_top + ri), EdgeTag::holder);
    j.arc_to(at(h.inner_radius - ri, rim_top + ri), down, EdgeTag::holder);
  } else {
    j.line_to(at(h.inner_radius, rim_top), EdgeTag::holder);
  }
  if (h.inner_radius - ri > m.outer_radius) j.line_to(at(m.outer_radius, rim_top), EdgeTag::holder);
  return j.close(EdgeTag::holder);
}

TaggedPolygon box_polygon(const RoundedBox& box) {
  PolygonBuilder rectangle(box.lower);
  rectangle.line_to({box.upper[0], box.lower[1]}, EdgeTag::holder);
  rectangle.line_to(box.upper, EdgeTag::holder);
  rectangle.line_to({box.lower[0], box.upper[1]}, EdgeTag::holder);
  return rectangle.close(EdgeTag::holder);
}

/// Volume of revolution of a rounded rectangle: the rectangle's less the four corner pieces
/// (square minus quarter disc, area (1 - π/4) c²). An outer piece's centroid lies x̄ inside r_out
/// and an inner one's x̄ outside r_in, so their radii sum to r_out + r_in whatever x̄ is.
double revolved_volume(const RoundedBox& box) {
  const double ri = box.lower[0], ro = box.upper[0], height = box.upper[1] - box.lower[1], c = box.corner_radius;
  const double piece = (1.0 - std::numbers::pi / 4.0) * c * c;
  return 2.0 * std::numbers::pi * ((ro * ro - ri * ri) / 2.0 * height - 2.0 * piece * (ro + ri));
}

}  // namespace

std::string_view tag_name(EdgeTag tag) {
  switch (tag) {
    case EdgeTag::axis: return "axis";
    case EdgeTag::inlet: return "inlet";
    case EdgeTag::outlet: return "outlet";
    case EdgeTag::wall: return "wall";
    case EdgeTag::upper_flange: return "upper_flange";
    case EdgeTag::lower_flange: return "lower_flange";
    case EdgeTag::holder: return "holder";
    case EdgeTag::membrane_surface: return "membrane_surface";
  }
  return "";
}

double TaggedPolygon::area() const { return levelset::enclosed_measure(surface()); }

double TaggedPolygon::revolved_volume() const { return levelset::revolved_volume(surface()); }

levelset::ClosedSurface<2> TaggedPolygon::surface() const { return levelset::closed_polygon(vertices); }

RoundedBox bounding_box(const std::vector<Point<2>>& polygon) {
  RoundedBox box{polygon.front(), polygon.front(), 0.0};
  for (const auto& p : polygon) {
    box.lower = box.lower.cwiseMin(p);
    box.upper = box.upper.cwiseMax(p);
  }
  return box;
}

std::vector<Point<2>> rounded_box_polygon(const RoundedBox& box) {
  const double c = box.corner_radius;
  if (c <= 0.0) return box_polygon(box).vertices;
  constexpr double pi = std::numbers::pi;
  PolygonBuilder rounded({box.lower[0] + c, box.lower[1]});
  rounded.line_to({box.upper[0] - c, box.lower[1]}, EdgeTag::wall);
  rounded.arc_to({box.upper[0] - c, box.lower[1] + c}, 0.0, EdgeTag::wall);
  rounded.line_to({box.upper[0], box.upper[1] - c}, EdgeTag::wall);
  rounded.arc_to({box.upper[0] - c, box.upper[1] - c}, pi / 2.0, EdgeTag::wall);
  rounded.line_to({box.lower[0] + c, box.upper[1]}, EdgeTag::wall);
  rounded.arc_to({box.lower[0] + c, box.upper[1] - c}, pi, EdgeTag::wall);
  rounded.line_to({box.lower[0], box.lower[1] + c}, EdgeTag::wall);
  rounded.arc_to({box.lower[0] + c, box.lower[1] + c}, -pi / 2.0, EdgeTag::wall);
  std::vector<Point<2>> vertices = rounded.close(EdgeTag::wall).vertices;
  vertices.pop_back();  // the last arc ends at the start
  return vertices;
}

CrossSection cross_section(const Design& design) {
  if (!design.geometry.empty()) return user_cross_section(design);
  CrossSection section;
  section.design = design;
  section.outline = fluid_outline(design);
  section.membrane = membrane_polygon(design.membrane);
  section.lower_flange_line = [design](double r) { return lower_flange_z_mm(design, r / mm) * mm; };
  section.upper_flange_line = [flange = design.upper_flange](double r) { return flange.z_at(r / mm) * mm; };
  section.membrane_thickness = [m = design.membrane](double r) {
    return m.thickness_at(std::clamp(r * 1e3, m.inner_radius, m.outer_radius)) * 1e-3;
  };
  const auto& ring = design.magnet_ring;
  section.ring_box = RoundedBox{at(ring.inner_radius, ring.bottom_z), at(ring.outer_radius, ring.top_z), ring.corner_radius * mm};
  section.ring = rounded_box_polygon(*section.ring_box);
  const auto& h = design.holder;
  TaggedPolygon holder;
  if (h.shape == HolderShape::annulus) {
    section.holder_box = RoundedBox{at(h.inner_radius, h.bottom_z), at(h.outer_radius, h.top_z), 0.0};
    holder = box_polygon(*section.holder_box);
  } else {
    holder = j_holder_polygon(h, design.membrane);
  }
  section.holder = holder.vertices;

  const auto& m = design.membrane;
  section.membrane_points = {at(m.inner_radius, m.mid_z), at((m.inner_radius + m.outer_radius) / 2.0, m.mid_z),
                             at(m.outer_radius, m.mid_z)};

  section.chamber_volume = section.outline.revolved_volume();
  section.membrane_volume = section.membrane.revolved_volume();
  section.ring_volume = revolved_volume(*section.ring_box);
  section.holder_volume = holder.revolved_volume();
  section.fluid_volume = section.chamber_volume - section.membrane_volume - section.ring_volume - section.holder_volume;
  const double R = design.housing.inner_radius * mm;
  section.housing_volume = std::numbers::pi * R * R * (design.housing.top_z - design.lower_flange.outer_z) * mm;
  section.figures = {.outlet_z = design.outlet.z * mm,
                     .outlet_radius = design.outlet.radius * mm,
                     .inlet_z = design.inlet.top_z * mm,
                     .inlet_radius = design.inlet.radius * mm,
                     .housing_radius = R,
                     .housing_bottom_z = design.lower_flange.outer_z * mm,
                     .housing_top_z = design.housing.top_z * mm,
                     .stator_radius = design.stator.radius * mm,
                     .stator_top_z = design.stator.top_z * mm,
                     .pump_head_radius = std::max(h.inner_radius, m.outer_radius) * mm,
                     .pump_head_top_z = section.upper_flange_z(design.stator.radius * mm)};

  const auto gap_above = [&](double r) { return section.upper_flange_z(r * mm) - (m.mid_z + m.thickness_at(r) / 2.0) * mm; };
  const auto gap_below = [&](double r) { return (m.mid_z - m.thickness_at(r) / 2.0) * mm - section.lower_flange_z(r * mm); };
  section.gaps = {gap_above(m.inner_radius), gap_below(m.inner_radius), gap_above(m.outer_radius), gap_below(m.outer_radius)};
  return section;
}

levelset::LevelSetPtr<2> ring_level_set(const CrossSection& section) {
  if (section.ring_box)
    return std::make_shared<levelset::Box<2>>(section.ring_box->lower, section.ring_box->upper, section.ring_box->corner_radius);
  return std::make_shared<levelset::SurfaceDistance<2>>(levelset::closed_polygon(section.ring));
}

levelset::LevelSetPtr<2> holder_level_set(const CrossSection& section) {
  if (section.holder_box)
    return std::make_shared<levelset::Box<2>>(section.holder_box->lower, section.holder_box->upper, 0.0);
  return std::make_shared<levelset::SurfaceDistance<2>>(levelset::closed_polygon(section.holder));
}

}  // namespace wmbp::pump
