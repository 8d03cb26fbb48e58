// The (r,z) cross-section of the illustrative designs against the design numbers: the outline's
// volume of revolution against its closed form, the gaps at the membrane's tip and rim
// (illustrative-designs.md: 1.36 and 2.75 mm), the membrane's and the ring's volumes, the tags.
#include "core/errors.hpp"
#include "pump/cross_section.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace wmbp::pump {
namespace {

const std::filesystem::path designs = std::filesystem::path(WMBP_SOURCE_DIR) / "data/designs";
constexpr double pi = std::numbers::pi;
constexpr double mm3 = 1e-9, cm3 = 1e-6;

/// Volume inside the fixed outline of a design with a sharp-cornered stator, in closed form [mm^3]:
/// the housing cylinder above the lower flange's flat part, plus the outlet and inlet channels,
/// less the solid of the flange's cone above its flat part and the stator above its conical face.
double sharp_outline_volume_mm3(const Design& d) {
  const double R = d.housing.inner_radius, ro = d.outlet.radius, rc = d.lower_flange.cone_outer_radius;
  const double cylinder = pi * R * R * (d.housing.top_z - d.lower_flange.outer_z);
  const double outlet = pi * ro * ro * (d.lower_flange.outer_z - d.outlet.z);
  const double inlet = pi * d.inlet.radius * d.inlet.radius * (d.inlet.top_z - d.housing.top_z);
  // Cone z = a + b r above the flat z0 for ro <= r <= rc: 2π ∫ (a + b r - z0) r dr.
  const double b_low = (d.lower_flange.outer_z - d.lower_flange.inner_z) / (rc - ro);
  const double a_low = d.lower_flange.inner_z - b_low * ro - d.lower_flange.outer_z;
  const double flange = 2 * pi * (a_low * (rc * rc - ro * ro) / 2 + b_low * (rc * rc * rc - ro * ro * ro) / 3);
  // Stator: 2π ∫_0^Rs (top - (a + b r)) r dr.
  const auto& uf = d.upper_flange;
  const double b_up = (uf.outer_z - uf.inner_z) / (uf.outer_radius - uf.inner_radius);
  const double a_up = uf.inner_z - b_up * uf.inner_radius;
  const double Rs = d.stator.radius;
  const double stator = 2 * pi * ((d.stator.top_z - a_up) * Rs * Rs / 2 - b_up * Rs * Rs * Rs / 3);
  return cylinder + outlet + inlet - flange - stator;
}

TEST(CrossSection, OutlineVolumeMatchesTheClosedFormForASharpStator) {
  for (const char* name : {"flat.yaml", "jshape.yaml"}) {
    Design d = load_design(designs / name);
    d.stator.corner_radius = 0.0;
    const CrossSection section = cross_section(d);
    EXPECT_NEAR(section.chamber_volume / mm3, sharp_outline_volume_mm3(d), 1e-9 * sharp_outline_volume_mm3(d)) << name;
  }
}

TEST(CrossSection, RoundedStatorCornersGiveBackLessThanTwoSquareCornerPieces) {
  // A rounded corner returns to the fluid the piece between the corner and its arc; at a right angle
  // the piece has area (1 - π/4) c² and lies within c of r = Rs. The lower corner is obtuse (the cone
  // rises outwards), so its piece is smaller.
  Design d = load_design(designs / "flat.yaml");
  const double rounded = cross_section(d).chamber_volume;
  const double c = d.stator.corner_radius, Rs = d.stator.radius;
  d.stator.corner_radius = 0.0;
  const double gained = (rounded - cross_section(d).chamber_volume) / mm3;
  const double square_piece = 2 * pi * Rs * (1 - pi / 4) * c * c;
  EXPECT_GT(gained, 0.0);
  EXPECT_LT(gained, 2.0 * square_piece);
  EXPECT_GT(gained, 2.0 * 0.8 * square_piece * (Rs - c) / Rs);
}

TEST(CrossSection, FlatDesignVolumesAgainstTheThesisChamber) {
  // The thesis gives the pump chamber's cylindrical body as ~75 cm³. The illustrative flat design's
  // cylinder inside the housing wall (r = 26 mm, from the lower flange's flat part at z = 9.435 up
  // to 44, stator included) is π 26² 34.565 mm³ = 73.4 cm³, 2 % short of 75; the fluid outline
  // (without the stator) encloses about 50 cm³.
  const CrossSection section = cross_section(load_design(designs / "flat.yaml"));
  EXPECT_NEAR(section.housing_volume / cm3, pi * 26 * 26 * (44 - 9.435) / 1000, 1e-9);
  EXPECT_NEAR(section.housing_volume / cm3, 75.0, 0.03 * 75.0);
  EXPECT_NEAR(section.chamber_volume / cm3, 50.0, 1.0);
  EXPECT_NEAR(section.fluid_volume, section.chamber_volume - section.membrane_volume - section.holder_volume -
                                        section.ring_volume, 1e-15);
}

TEST(CrossSection, GapsAtTipAndRimFollowFromTheDesignNumbers) {
  // The proposal's gaps, kept by the calibration that thickened the membrane (flat.yaml): tip r = 5,
  // faces at 14 ± 0.605, flanges at 12.5 - 1/9 - 0.355 and 15.5 + 1/9 + 0.355: gap 1.25 + 1/9; rim
  // r = 22, faces at 14 ± 1.815, lower flange 9.435, upper cone (extended) 18.565: gap 2.75. The
  // flange heights are written to 1e-9 mm.
  for (const char* name : {"flat.yaml", "jshape.yaml"}) {
    const CrossSection section = cross_section(load_design(designs / name));
    const double tip = (1.25 + 1.0 / 9.0) * 1e-3, rim = 2.75e-3;
    EXPECT_NEAR(section.gaps.tip_upper, tip, 1e-12) << name;
    EXPECT_NEAR(section.gaps.tip_lower, tip, 1e-12) << name;
    EXPECT_NEAR(section.gaps.rim_upper, rim, 1e-12) << name;
    EXPECT_NEAR(section.gaps.rim_lower, rim, 1e-12) << name;
    EXPECT_NEAR(section.gaps.tip_upper * 1e3, 1.36, 0.005) << "illustrative-designs.md";
  }
}

TEST(CrossSection, MembraneIsATaperedAnnulusBondedAtItsRim) {
  const CrossSection section = cross_section(load_design(designs / "flat.yaml"));
  // Volume of revolution of the trapezoid: 2π ∫_5^22 t(r) r dr with t = 2.42 (0.5 + (r - 5)/17) [mm].
  const auto primitive = [](double r) { return 2.42 * ((0.5 - 5.0 / 17.0) * r * r / 2 + r * r * r / 51.0); };
  EXPECT_NEAR(section.membrane_volume / mm3, 2 * pi * (primitive(22) - primitive(5)), 1e-9);
  EXPECT_NEAR(section.membrane.area(), (1.21 + 3.63) / 2 * 17 * 1e-6, 1e-18);
  int holder_edges = 0;
  for (std::size_t k = 0; k < section.membrane.vertices.size(); ++k) {
    if (section.membrane.edge_tags[k] != EdgeTag::holder) continue;
    ++holder_edges;
    const auto& a = section.membrane.vertices[k];
    const auto& b = section.membrane.vertices[(k + 1) % section.membrane.vertices.size()];
    EXPECT_DOUBLE_EQ(a[0], 22e-3);
    EXPECT_DOUBLE_EQ(b[0], 22e-3);
    EXPECT_NEAR(std::abs(b[1] - a[1]), 3.63e-3, 1e-15);
  }
  EXPECT_EQ(holder_edges, 1);
  EXPECT_NEAR(section.membrane_points.leading_edge[0], 5e-3, 1e-15);
  EXPECT_NEAR(section.membrane_points.midpoint[0], 13.5e-3, 1e-15);
  EXPECT_NEAR(section.membrane_points.trailing_edge[0], 22e-3, 1e-15);
  EXPECT_NEAR(section.membrane_points.midpoint[1], 14e-3, 1e-15);
}

TEST(CrossSection, RingVolumeOfTheRoundedBox) {
  // J-shape ring: 20 <= r <= 23, 32 <= z <= 40, corners rounded 1: π (23² - 20²) 8 less the four
  // corner pieces (1 - π/4) at radii summing to 2 (23 + 20) [mm³].
  const CrossSection section = cross_section(load_design(designs / "jshape.yaml"));
  const double expected = pi * (23 * 23 - 20 * 20) * 8 - 2 * pi * (1 - pi / 4) * 2 * (23 + 20);
  EXPECT_NEAR(section.ring_volume / mm3, expected, 1e-9 * expected);
  // The level set is the rounded box: zero on its faces, negative inside.
  const auto ring = ring_level_set(section);
  EXPECT_NEAR(ring->value(Point<2>(20e-3, 36e-3)), 0.0, 1e-15);
  EXPECT_LT(ring->value(Point<2>(21.5e-3, 36e-3)), 0.0);
  EXPECT_NEAR(ring->value(Point<2>(20e-3, 32e-3)), (std::sqrt(2.0) - 1.0) * 1e-3, 1e-12);
}

TEST(CrossSection, JHolderIsBondedToTheRimAndRisesToTheRing) {
  const CrossSection section = cross_section(load_design(designs / "jshape.yaml"));
  ASSERT_FALSE(section.holder_box);
  const auto holder = holder_level_set(section);
  // On the rim edge, inside the wall, and in both veins.
  EXPECT_NEAR(holder->value(Point<2>(22e-3, 14e-3)), 0.0, 1e-12);
  EXPECT_NEAR(holder->value(Point<2>(23e-3, 25e-3)), -0.5e-3, 1e-12);
  EXPECT_NEAR(holder->value(Point<2>(21e-3, 25e-3)), 1.5e-3, 1e-12);
  EXPECT_NEAR(holder->value(Point<2>(25e-3, 25e-3)), 1.5e-3, 1e-12);
  // The inner fillet: centre (22, rim top 15.815 + 0.5), radius 0.5.
  EXPECT_NEAR(holder->value(Point<2>(22e-3, 16.315e-3)), 0.5e-3, 0.01 * 0.5e-3);
  // The wall's top is the ring's lower face.
  double top = 0.0;
  for (const auto& p : section.holder) top = std::max(top, p[1]);
  EXPECT_DOUBLE_EQ(top, section.ring_box->lower[1]);
  // Area, the polyline's of the arcs aside, within 1 %: the outer arc's quarter disc (radius 1.5
  // about (22, z_c), z_c = rim bottom 12.185 + 1.5), the wall 1 x (32 - z_c) above it, the foot's
  // strip 22 <= r <= 22.5 from z_c to the rim top 15.815, and the fillet's 0.5² (1 - π/4).
  const double z_c = 12.185 + 1.5;
  const double wall = 1.0 * (32.0 - z_c) + 0.5 * (15.815 - z_c);
  const double bend = pi / 4 * 1.5 * 1.5 + 0.5 * 0.5 * (1 - pi / 4);
  const double area_mm2 = levelset::enclosed_measure(levelset::closed_polygon(section.holder)) * 1e6;
  EXPECT_NEAR(area_mm2, wall + bend, 0.01 * (wall + bend));
}

TEST(CrossSection, OutlineEdgesCarryTheirTags) {
  const CrossSection section = cross_section(load_design(designs / "flat.yaml"));
  const auto& outline = section.outline;
  ASSERT_EQ(outline.vertices.size(), outline.edge_tags.size());
  EXPECT_GT(outline.area(), 0.0) << "counter-clockwise";
  double inlet_length = 0, outlet_length = 0, axis_length = 0;
  for (std::size_t k = 0; k < outline.vertices.size(); ++k) {
    const auto& a = outline.vertices[k];
    const auto& b = outline.vertices[(k + 1) % outline.vertices.size()];
    const double length = (b - a).norm();
    switch (outline.edge_tags[k]) {
      case EdgeTag::inlet: inlet_length += length; EXPECT_DOUBLE_EQ(a[1], 54e-3); break;
      case EdgeTag::outlet: outlet_length += length; EXPECT_DOUBLE_EQ(a[1], 0.0); break;
      case EdgeTag::axis: axis_length += length; EXPECT_EQ(a[0], 0.0); EXPECT_EQ(b[0], 0.0); break;
      case EdgeTag::upper_flange: EXPECT_LE(std::max(a[0], b[0]), 19e-3 + 1e-15); break;
      case EdgeTag::lower_flange: EXPECT_LE(std::max(a[1], b[1]), 12.186764706e-3 + 1e-15); break;
      default: break;
    }
  }
  EXPECT_NEAR(inlet_length, 6e-3, 1e-15);
  EXPECT_NEAR(outlet_length, 4e-3, 1e-15);
  // The axis: below the stator (0 to the upper flange at r = 0, the proposal's 15.5 - 4/9 raised by
  // (s - 1) t0(0) / 2 = 0.71 (0.5 - 5/17)) and above it (38 to 54).
  EXPECT_NEAR(axis_length, (15.5 - 4.0 / 9.0 + 0.71 * (0.5 - 5.0 / 17.0)) * 1e-3 + 16e-3, 1e-12);
}

}  // namespace
}  // namespace wmbp::pump
