#include "axisym/pump_picture.hpp"

#include "core/errors.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>

namespace wmbp::axisym {
namespace {

/// Millimetres of the cross-section to SVG pixels, z up on the page.
class PageFrame {
 public:
  PageFrame(double z_top_m, double scale_px_per_mm) : z_top_(z_top_m), scale_(scale_px_per_mm) {}

  double x(double r_m) const { return margin + r_m * 1e3 * scale_; }
  double y(double z_m) const { return margin + (z_top_ - z_m) * 1e3 * scale_; }
  double length(double meters) const { return meters * 1e3 * scale_; }

  std::string points(const std::vector<Point<2>>& polygon) const {
    std::string text;
    for (const auto& p : polygon) text += fmt::format("{:.2f},{:.2f} ", x(p[0]), y(p[1]));
    return text;
  }

  static constexpr double margin = 30.0;

 private:
  double z_top_;
  double scale_;
};

std::string edge_style(pump::EdgeTag tag) {
  switch (tag) {
    case pump::EdgeTag::axis: return R"(stroke="#777" stroke-width="1.5" stroke-dasharray="8,4,2,4")";
    case pump::EdgeTag::inlet:
    case pump::EdgeTag::outlet: return R"(stroke="#1a9641" stroke-width="4")";
    case pump::EdgeTag::upper_flange:
    case pump::EdgeTag::lower_flange: return R"(stroke="#d95f02" stroke-width="3")";
    default: return R"(stroke="#222" stroke-width="2")";
  }
}

/// A label at the right of the picture with a leader line to the point it names.
std::string label(const PageFrame& page, double label_x, double label_y, const Point<2>& target, const std::string& text) {
  return fmt::format(R"(<line x1="{:.1f}" y1="{:.1f}" x2="{:.1f}" y2="{:.1f}" stroke="#555" stroke-width="0.8"/>)"
                     R"(<circle cx="{:.1f}" cy="{:.1f}" r="2.5" fill="#555"/>)"
                     R"(<text x="{:.1f}" y="{:.1f}" font-size="14" dominant-baseline="middle">{}</text>)" "\n",
                     label_x - 4, label_y, page.x(target[0]), page.y(target[1]), page.x(target[0]), page.y(target[1]),
                     label_x, label_y, text);
}

}  // namespace

std::string cross_section_svg(const pump::CrossSection& section, const mesh::SimplexMesh<2>* background) {
  const pump::OutlineFigures& f = section.figures;
  constexpr double mm = 1e-3;
  constexpr double scale = 14.0;  // px per mm
  const PageFrame page(f.inlet_z, scale);
  const double width = page.x(f.housing_radius) + 190.0;
  const double height = page.y(f.outlet_z) + 60.0;

  std::string svg = fmt::format(R"(<svg xmlns="http://www.w3.org/2000/svg" width="{:.0f}" height="{:.0f}" )"
                                R"(font-family="sans-serif">)" "\n", width, height);
  const pump::Design& design = section.design;
  svg += fmt::format(R"(<text x="{:.1f}" y="18" font-size="15">{}: (r, z) cross-section, {}</text>)" "\n", PageFrame::margin,
                     design.file.stem().string(),
                     design.geometry.empty() ? "illustrative design" : "user geometry " + design.geometry.filename().string());
  svg += fmt::format(R"(<polygon points="{}" fill="#e3eefa" stroke="none"/>)" "\n", page.points(section.outline.vertices));
  if (background) {
    svg += R"(<g stroke="#8aa" stroke-width="0.25" fill="none">)" "\n";
    for (const auto& facet : background->facets()) {
      const auto& a = background->vertex(facet.vertices[0]);
      const auto& b = background->vertex(facet.vertices[1]);
      svg += fmt::format(R"(<line x1="{:.2f}" y1="{:.2f}" x2="{:.2f}" y2="{:.2f}"/>)" "\n", page.x(a[0]), page.y(a[1]),
                         page.x(b[0]), page.y(b[1]));
    }
    svg += "</g>\n";
  }
  const auto& outline = section.outline;
  for (std::size_t k = 0; k < outline.vertices.size(); ++k) {
    const auto& a = outline.vertices[k];
    const auto& b = outline.vertices[(k + 1) % outline.vertices.size()];
    svg += fmt::format(R"(<line x1="{:.2f}" y1="{:.2f}" x2="{:.2f}" y2="{:.2f}" {} stroke-linecap="round"/>)" "\n",
                       page.x(a[0]), page.y(a[1]), page.x(b[0]), page.y(b[1]), edge_style(outline.edge_tags[k]));
  }
  svg += fmt::format(R"(<polygon points="{}" fill="#7b3294" fill-opacity="0.8"/>)" "\n", page.points(section.ring));
  svg += fmt::format(R"(<polygon points="{}" fill="#636363" fill-opacity="0.85"/>)" "\n", page.points(section.holder));
  svg += fmt::format(R"(<polygon points="{}" fill="#ca0020" fill-opacity="0.85"/>)" "\n", page.points(section.membrane.vertices));

  // Labels in a column right of the housing, each with a leader to its part.
  const double column = page.x(f.housing_radius) + 40.0;
  const double R = f.stator_radius;
  const auto row = [&](double z) { return page.y(z); };
  const auto by_z = [](const auto& a, const auto& b) { return a[1] < b[1]; };
  const double membrane_z = section.membrane_points.midpoint[1];
  svg += label(page, column, row(f.inlet_z - 1 * mm), {f.inlet_radius * 0.5, f.inlet_z}, "inlet");
  svg += label(page, column, row(f.housing_top_z - 6 * mm), {f.housing_radius, f.housing_top_z - 6 * mm}, "housing");
  const double ring_bottom = std::min_element(section.ring.begin(), section.ring.end(), by_z)->y();
  const double ring_top = std::max_element(section.ring.begin(), section.ring.end(), by_z)->y();
  Point<2> ring_centre = Point<2>::Zero();
  for (const auto& p : section.ring) ring_centre += p / double(section.ring.size());
  svg += label(page, column, row((ring_bottom + ring_top) / 2 + 3 * mm), ring_centre, "magnet ring");
  const auto& holder_top = *std::max_element(section.holder.begin(), section.holder.end(), by_z);
  svg += label(page, column, row(membrane_z + 6 * mm), {holder_top[0], (holder_top[1] + membrane_z) / 2}, "holder");
  svg += label(page, column, row(membrane_z + 3.5 * mm), {R - 3 * mm, section.upper_flange_z(R - 3 * mm)}, "upper flange");
  svg += label(page, column, row(membrane_z), section.membrane_points.midpoint, "membrane");
  const double lower_label_r = section.membrane_points.midpoint[0];
  svg += label(page, column, row(membrane_z - 4 * mm), {lower_label_r, section.lower_flange_z(lower_label_r)}, "lower flange");
  svg += label(page, column, row(f.outlet_z + 2 * mm), {f.outlet_radius * 0.5, f.outlet_z}, "outlet");
  const double stator_middle = (section.upper_flange_z(R) + f.stator_top_z) / 2;
  svg += fmt::format(R"(<text x="{:.1f}" y="{:.1f}" font-size="16" text-anchor="middle">stator (fixed)</text>)" "\n",
                     page.x(R / 2), page.y(stator_middle));
  // The symmetry axis over the whole height (inside the stator too), named below the outlet.
  svg += fmt::format(R"(<line x1="{0:.1f}" y1="{1:.1f}" x2="{0:.1f}" y2="{2:.1f}" stroke="#777" stroke-width="1" )"
                     R"(stroke-dasharray="8,4,2,4"/><text x="{0:.1f}" y="{3:.1f}" font-size="13" fill="#555">axis r = 0</text>)" "\n",
                     page.x(0), page.y(f.inlet_z) - 10, page.y(f.outlet_z) + 10, page.y(f.outlet_z) + 26);

  // Scale bar: 5 mm.
  const double bar_y = page.y(f.outlet_z) + 30.0, bar_x = page.x(f.housing_radius) - page.length(5 * mm);
  svg += fmt::format(R"(<line x1="{:.1f}" y1="{:.1f}" x2="{:.1f}" y2="{:.1f}" stroke="#000" stroke-width="3"/>)"
                     R"(<text x="{:.1f}" y="{:.1f}" font-size="13" text-anchor="middle">5 mm</text>)" "\n",
                     bar_x, bar_y, bar_x + page.length(5 * mm), bar_y, bar_x + page.length(2.5 * mm), bar_y - 8);
  svg += "</svg>\n";
  return svg;
}

void write_cross_section_svg(const std::filesystem::path& file, const pump::CrossSection& section,
                             const mesh::SimplexMesh<2>* background) {
  std::ofstream out(file);
  out << cross_section_svg(section, background);
  if (!out) throw InputError({file.string(), 0}, "", "cannot write the picture");
}

}  // namespace wmbp::axisym
