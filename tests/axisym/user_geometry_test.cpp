// The pump from a user's geometry file against the parametric flat design it was written from:
//   - .msh: write_cross_section_msh's file of the flat design's meshes, read back as a design's
//     geometry, gives the same background and membrane meshes (vertex and cell counts, areas, tags);
//     a short run on them pumps the parametric run's flow rate (same meshes and bodies: the same
//     numbers, to 1e-8 relative);
//   - .geo: data/designs/flat-user.geo is meshed by gmsh with the project's size fields like the
//     design, with one zone placed differently (the pump head's top: the design's cone at the
//     stator's side, a user's flange end, 0.86 mm higher with the 1 mm corner), so its mesh has a
//     few more vertices (+1.4 % at refinement 0.6, +1.7 % at 1) and the same areas; the membrane mesh is the design's (its vertices
//     to rounding). Its flow rate differs from the design's by less than the design's own change
//     from refinement 0.6 to 0.75: the extra fine cells are a local refinement, whose effect is
//     bounded by that of refining everywhere.
// One period at a reduced stroke on meshes coarser than the default (refinement 0.6), as
// pump_run_test.
#include "axisym/axisymmetric_pump.hpp"
#include "axisym/pump_meshes.hpp"
#include "core/units.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

namespace wmbp::axisym {
namespace {

const std::filesystem::path designs = std::filesystem::path(WMBP_SOURCE_DIR) / "data/designs";

double mesh_area(const mesh::SimplexMesh<2>& mesh) {
  double area = 0.0;
  for (mesh::Index c = 0; c < mesh.n_cells(); ++c) area += mesh.cell_measure(c);
  return area;
}

void expect_same_mesh(const mesh::SimplexMesh<2>& read, const mesh::SimplexMesh<2>& written) {
  ASSERT_EQ(read.n_vertices(), written.n_vertices());
  ASSERT_EQ(read.n_cells(), written.n_cells());
  EXPECT_NEAR(mesh_area(read), mesh_area(written), 1e-14 * mesh_area(written));
  // gmsh writes 16 significant digits: the positions come back to rounding.
  for (mesh::Index v = 0; v < read.n_vertices(); ++v)
    ASSERT_NEAR((read.vertex(v) - written.vertex(v)).norm(), 0.0, 1e-17) << "vertex " << v;
  for (const auto& [name, tag] : written.facet_tag_names().entries())
    EXPECT_EQ(read.facets_with_tag(name).size(), written.facets_with_tag(name).size()) << name;
  EXPECT_EQ(read.facet_tag_names().entries().size(), written.facet_tag_names().entries().size());
}

/// The flat design's meshes written as a user .msh geometry, and the design file naming it.
std::filesystem::path flat_msh_design(const pump::CrossSection& section, const mesh::SimplexMesh<2>& background,
                                      const mesh::SimplexMesh<2>& membrane) {
  const auto folder = std::filesystem::path(::testing::TempDir());
  write_cross_section_msh(section, background, membrane, folder / "flat-user.msh");
  std::ofstream(folder / "flat-msh.yaml") << "description: the flat design's meshes\ngeometry: flat-user.msh\n";
  return folder / "flat-msh.yaml";
}

struct Meshes {
  mesh::SimplexMesh<2> background, membrane;
};

Meshes meshes_of(const pump::CrossSection& section, double refinement) {
  return {background_mesh(section, {.refinement = refinement}), membrane_mesh(section, {.refinement = refinement})};
}

double one_period_flow_rate(const pump::CrossSection& section, const mesh::SimplexMesh<2>& background,
                            const mesh::SimplexMesh<2>& membrane) {
  PumpCase settings;
  settings.operating_point = {.head_Pa = 50.0 * units::mmHg, .frequency_Hz = 120.0, .stroke_m = 0.5e-3,
                              .outlet_pressure_Pa = 120.0 * units::mmHg};
  settings.membrane = structure::ElasticMaterial::membrane();
  settings.numerics.periods = 1;
  AxisymmetricPump pump(section, background, membrane, settings);
  std::vector<pump::PumpSample> samples{pump.sample()};
  for (int n = 0; n < settings.numerics.steps_per_period; ++n) {
    pump.step();
    samples.push_back(pump.sample());
  }
  return pump::last_period_balance(samples, settings.operating_point.period_s()).mean_outlet_flow_m3_s;
}

TEST(UserGeometry, MshFileGivesBackItsMeshesAndTheParametricFlowRate) {
  const pump::CrossSection parametric = pump::cross_section(pump::load_design(designs / "flat.yaml"));
  const auto background = background_mesh(parametric, {.refinement = 0.6});
  const auto membrane = membrane_mesh(parametric, {.refinement = 0.6});

  const pump::CrossSection user = pump::cross_section(pump::load_design(flat_msh_design(parametric, background, membrane)));
  ASSERT_FALSE(user.mesh_file.empty());
  const auto user_background = background_mesh(user, {.refinement = 2.0});  // sizes do not apply to a .msh
  const auto user_membrane = membrane_mesh(user);
  expect_same_mesh(user_background, background);
  expect_same_mesh(user_membrane, membrane);
  // The polygons are the meshes' boundaries: the outline's area and the bodies' volumes are the
  // design's to rounding, the rectangles boxes again.
  EXPECT_NEAR(user.outline.area(), parametric.outline.area(), 1e-12 * parametric.outline.area());
  EXPECT_NEAR(user.fluid_volume, parametric.fluid_volume, 1e-12 * parametric.fluid_volume);
  // (To the rounding of the .msh file's coordinates: 11.935 mm is not a binary fraction.)
  ASSERT_TRUE(user.ring_box && user.holder_box);
  EXPECT_LT((user.ring_box->lower - parametric.ring_box->lower).norm(), 1e-17);
  EXPECT_LT((user.ring_box->upper - parametric.ring_box->upper).norm(), 1e-17);
  EXPECT_LT((user.holder_box->lower - parametric.holder_box->lower).norm(), 1e-17);
  EXPECT_LT((user.holder_box->upper - parametric.holder_box->upper).norm(), 1e-17);

  const double q_parametric = one_period_flow_rate(parametric, background, membrane);
  const double q_user = one_period_flow_rate(user, user_background, user_membrane);
  EXPECT_NEAR(q_user, q_parametric, 1e-8 * std::abs(q_parametric));
  RecordProperty("Q_parametric_l_min", std::to_string(q_parametric / units::l_per_min));
  RecordProperty("Q_user_msh_l_min", std::to_string(q_user / units::l_per_min));
  std::printf("one period, H = 50 mmHg: Q parametric %.10f l/min, Q user .msh %.10f l/min (relative difference %.1e)\n",
              q_parametric / units::l_per_min, q_user / units::l_per_min, std::abs(q_user / q_parametric - 1.0));
}

TEST(UserGeometry, GeoFileIsMeshedWithTheProjectsSizes) {
  const pump::CrossSection parametric = pump::cross_section(pump::load_design(designs / "flat.yaml"));
  const pump::CrossSection user = pump::cross_section(pump::load_design(designs / "flat-user.yaml"));
  ASSERT_TRUE(user.mesh_file.empty());
  for (const double refinement : {0.6, 1.0}) {
    const auto design_mesh = background_mesh(parametric, {.refinement = refinement});
    const auto user_mesh = background_mesh(user, {.refinement = refinement});
    EXPECT_NEAR(mesh_area(user_mesh), parametric.outline.area(), 1e-10 * parametric.outline.area());
    // The pump head's fine zone reaches 0.86 mm higher beside the stator: a few per cent more vertices.
    EXPECT_GE(user_mesh.n_vertices(), design_mesh.n_vertices());
    EXPECT_LT(user_mesh.n_vertices(), 1.05 * design_mesh.n_vertices());
    std::printf("refinement %.1f: background vertices design %d, user .geo %d\n", refinement, design_mesh.n_vertices(),
                user_mesh.n_vertices());
  }
  // The membrane's size field is the thickness at r, the same function of the same polygon.
  const auto design_membrane = membrane_mesh(parametric);
  const auto user_membrane = membrane_mesh(user);
  EXPECT_EQ(user_membrane.n_vertices(), design_membrane.n_vertices());
  EXPECT_NEAR(mesh_area(user_membrane), mesh_area(design_membrane), 1e-12 * mesh_area(design_membrane));
}

TEST(UserGeometry, GeoFileFlowRateWithinTheDesignsMeshDependence) {
  const pump::CrossSection parametric = pump::cross_section(pump::load_design(designs / "flat.yaml"));
  const pump::CrossSection user = pump::cross_section(pump::load_design(designs / "flat-user.yaml"));
  const Meshes coarse = meshes_of(parametric, 0.6), finer = meshes_of(parametric, 0.75), from_geo = meshes_of(user, 0.6);
  const double q = one_period_flow_rate(parametric, coarse.background, coarse.membrane);
  const double q_finer = one_period_flow_rate(parametric, finer.background, finer.membrane);
  const double q_geo = one_period_flow_rate(user, from_geo.background, from_geo.membrane);
  EXPECT_LT(std::abs(q_geo - q), std::abs(q_finer - q));
  std::printf("one period, H = 50 mmHg: Q design %.6f (refinement 0.75: %.6f), Q user .geo %.6f l/min\n",
              q / units::l_per_min, q_finer / units::l_per_min, q_geo / units::l_per_min);
}

TEST(UserGeometry, CrossSectionGeoReadsBackAsTheSection) {
  // The .geo writer and reader together: the flat design written and read again has the same
  // polygons as the file in data/designs (which is this text, written by `wmbp mesh`).
  const pump::CrossSection parametric = pump::cross_section(pump::load_design(designs / "flat.yaml"));
  const auto folder = std::filesystem::path(::testing::TempDir());
  std::ofstream(folder / "written.geo") << cross_section_geo(parametric);
  std::ofstream(folder / "written.yaml") << "geometry: written.geo\n";
  const pump::CrossSection user = pump::cross_section(pump::load_design(folder / "written.yaml"));
  ASSERT_EQ(user.outline.vertices.size(), parametric.outline.vertices.size());
  EXPECT_NEAR(user.chamber_volume, parametric.chamber_volume, 1e-12 * parametric.chamber_volume);
  ASSERT_TRUE(user.ring_box);
  EXPECT_EQ(user.ring_box->lower, parametric.ring_box->lower);
  EXPECT_EQ(user.ring_box->upper, parametric.ring_box->upper);
  EXPECT_NEAR((user.membrane_points.trailing_edge - parametric.membrane_points.trailing_edge).norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace wmbp::axisym
