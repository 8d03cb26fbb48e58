// The fields for ParaView of the axisymmetric pump (axisym/pump_fields), flat design at a reduced
// stroke (0.5 mm), a mesh coarser than the default (refinement 0.6), after 6 steps (t = T/7, the membrane moving up):
//   - the fluid dataset carries the solver's own nodal values on its dofs: the flow rate through the
//     inlet integrated from the dataset's points (P1 u_z times r: Simpson's rule is exact) equals the
//     solver's flow_rate("inlet") to 1e-10;
//   - the strong conditions show in it exactly: u = 0 at the wall and flange points of the fluid
//     cells (no slip), u_r = 0 at every point on the axis r = 0; cells without fluid carry zeros;
//   - the membrane dataset: the axial displacement of the vertices bonded to the holder is
//     phi(t) = stroke/2 sin(2 pi f t) (thesis Eq. 3.4) to 1e-15 m, and its von Mises stress is the
//     one of the blood-damage metrics (same maximum);
//   - the levels written by default: every third step of the last period (FieldLevels).
#include "axisym/axisymmetric_pump.hpp"
#include "axisym/pump_fields.hpp"
#include "axisym/pump_meshes.hpp"
#include "core/units.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <set>

namespace wmbp::axisym {
namespace {

const std::filesystem::path designs = std::filesystem::path(WMBP_SOURCE_DIR) / "data/designs";

const std::vector<double>& array(const std::vector<io::DataArray>& arrays, const std::string& name) {
  const auto found = std::find_if(arrays.begin(), arrays.end(), [&](const auto& a) { return a.name == name; });
  EXPECT_NE(found, arrays.end()) << name;
  return found->values;
}

class PumpFields : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    section_ = std::make_unique<pump::CrossSection>(pump::cross_section(pump::load_design(designs / "flat.yaml")));
    background_ = std::make_unique<mesh::SimplexMesh<2>>(background_mesh(*section_, {.refinement = 0.6}));
    membrane_ = std::make_unique<mesh::SimplexMesh<2>>(membrane_mesh(*section_, {.refinement = 0.6}));
    PumpCase settings;
    settings.operating_point = {.head_Pa = 50.0 * units::mmHg, .frequency_Hz = 120.0, .stroke_m = 0.5e-3,
                                .outlet_pressure_Pa = 120.0 * units::mmHg};
    settings.membrane = structure::ElasticMaterial::membrane();
    settings.numerics.periods = 1;
    pump_ = std::make_unique<AxisymmetricPump>(*section_, *background_, *membrane_, settings);
    for (int n = 0; n < 6; ++n) pump_->step();
  }
  static void TearDownTestSuite() {
    pump_.reset();
    membrane_.reset();
    background_.reset();
    section_.reset();
  }
  static inline std::unique_ptr<pump::CrossSection> section_;
  static inline std::unique_ptr<mesh::SimplexMesh<2>> background_, membrane_;
  static inline std::unique_ptr<AxisymmetricPump> pump_;
};

TEST_F(PumpFields, FluidPointsCarryTheSolversNodalValues) {
  const auto& flow = pump_->solver().flow();
  const cut::FluidDomain<2>& domain = flow.domain();
  const io::SimplexGrid grid = fluid_grid(flow);
  const auto points = grid.points();
  const auto cells = grid.cells();
  const std::vector<double>& velocity = array(grid.point_data(), "velocity_m_s");
  const std::vector<double>& pressure = array(grid.point_data(), "pressure_Pa");
  const std::vector<double>& fluid = array(grid.cell_data(), "fluid");
  // The active cells come first, in their order, then the cells without fluid.
  std::size_t no_fluid = 0;
  for (mesh::Index c = 0; c < background_->n_cells(); ++c) no_fluid += domain.component_count(c) == 0;
  ASSERT_EQ(grid.n_cells(), std::size_t(domain.n_active()) + no_fluid);
  ASSERT_GT(no_fluid, 0u);
  EXPECT_EQ(std::count(fluid.begin(), fluid.end(), 1.0), domain.n_active());

  // Outward flux through the inlet, 2 pi int (u . n) r ds over its facets from the grid's points.
  double inlet_flux = 0.0;
  for (const mesh::Index f : background_->facets_with_tag(std::string(pump::tag_name(pump::EdgeTag::inlet)))) {
    const mesh::Facet<2>& facet = background_->facet(f);
    const cut::ActiveIndex a = domain.active_index(facet.cells[0], 0);
    ASSERT_TRUE(domain.is_whole_cell(a));
    const int opposite = facet.local_index[0];
    const std::int32_t p0 = cells[3 * a + (opposite + 1) % 3], p1 = cells[3 * a + (opposite + 2) % 3];
    const std::int32_t q = cells[3 * a + opposite];
    const Vector<2> x0(points[3 * p0], points[3 * p0 + 1]), x1(points[3 * p1], points[3 * p1 + 1]),
        inside(points[3 * q], points[3 * q + 1]);
    Vector<2> normal(x1[1] - x0[1], x0[0] - x1[0]);
    normal.normalize();
    if (normal.dot(inside - x0) > 0) normal = -normal;
    const double u0 = velocity[3 * p0] * normal[0] + velocity[3 * p0 + 1] * normal[1];
    const double u1 = velocity[3 * p1] * normal[0] + velocity[3 * p1 + 1] * normal[1];
    inlet_flux += 2 * std::numbers::pi * (x1 - x0).norm() / 6 *
                  (2 * u0 * x0[0] + u0 * x1[0] + u1 * x0[0] + 2 * u1 * x1[0]);
  }
  const double solver_flux = flow.flow_rate(pump::tag_name(pump::EdgeTag::inlet));
  EXPECT_GT(std::abs(solver_flux), 1e-7);  // m^3/s, i.e. well above round-off
  EXPECT_NEAR(inlet_flux, solver_flux, 1e-10 * std::abs(solver_flux));
  std::printf("inlet flow rate: %.12e m^3/s from the dataset, %.12e m^3/s from the solver\n", inlet_flux, solver_flux);

  // No slip at the walls and flanges of the fluid cells.
  int wall_points = 0;
  for (const pump::EdgeTag wall : {pump::EdgeTag::wall, pump::EdgeTag::upper_flange, pump::EdgeTag::lower_flange})
    for (const mesh::Index f : background_->facets_with_tag(std::string(pump::tag_name(wall)))) {
      const mesh::Facet<2>& facet = background_->facet(f);
      if (domain.component_count(facet.cells[0]) != 1) continue;
      const cut::ActiveIndex a = domain.active_index(facet.cells[0], 0);
      if (!domain.is_whole_cell(a)) continue;
      for (const int local : {1, 2}) {
        const std::int32_t p = cells[3 * a + (facet.local_index[0] + local) % 3];
        EXPECT_EQ(velocity[3 * p], 0.0);
        EXPECT_EQ(velocity[3 * p + 1], 0.0);
        ++wall_points;
      }
    }
  EXPECT_GT(wall_points, 100);
  // The symmetry axis, and zeros without fluid.
  int axis_points = 0;
  for (std::size_t p = 0; p < grid.n_points(); ++p) {
    EXPECT_EQ(velocity[3 * p + 2], 0.0);
    if (points[3 * p] == 0.0) {
      EXPECT_EQ(velocity[3 * p], 0.0);
      ++axis_points;
    }
  }
  EXPECT_GT(axis_points, 10);
  for (std::size_t c = domain.n_active(); c < grid.n_cells(); ++c)
    for (int k = 0; k < 3; ++k) {
      const std::int32_t p = cells[3 * c + k];
      EXPECT_EQ(velocity[3 * p], 0.0);
      EXPECT_EQ(velocity[3 * p + 1], 0.0);
      EXPECT_EQ(pressure[p], 0.0);
    }
}

TEST_F(PumpFields, MembraneRimFollowsTheHolderAndCarriesTheMetricsStress) {
  const io::SimplexGrid grid = membrane_grid(pump_->membrane(), pump_->solver().structure_state().displacement);
  ASSERT_EQ(grid.n_points(), std::size_t(membrane_->n_vertices()));
  ASSERT_EQ(grid.n_cells(), std::size_t(membrane_->n_cells()));
  const std::vector<double>& displacement = array(grid.point_data(), "displacement_m");
  const double t = pump_->time();
  const double phi = 0.25e-3 * std::sin(2 * std::numbers::pi * 120.0 * t);
  EXPECT_GT(phi, 0.1e-3);
  std::set<mesh::Index> bonded;
  for (const mesh::Index f : membrane_->facets_with_tag(std::string(pump::tag_name(pump::EdgeTag::holder))))
    for (const mesh::Index v : membrane_->facet(f).vertices) bonded.insert(v);
  ASSERT_GT(bonded.size(), 2u);
  for (const mesh::Index v : bonded) {
    EXPECT_EQ(grid.points()[3 * v], membrane_->vertex(v)[0]);  // reference configuration
    EXPECT_NEAR(displacement[3 * v], 0.0, 1e-15);
    EXPECT_NEAR(displacement[3 * v + 1], phi, 1e-15);
  }
  const std::vector<double>& stress = array(grid.cell_data(), "von_mises_Pa");
  EXPECT_DOUBLE_EQ(*std::max_element(stress.begin(), stress.end()),
                   pump_->blood_damage_sample().membrane_von_mises.max);
}

// The default schedule writes the last period only: for 3 periods of 42 steps, every third level
// from step 84 on (15 levels, 84 and 126 included), none before.
TEST(FieldLevels, LastPeriodEveryThirdStep) {
  const FieldLevels levels{.every_steps = 3, .first_step = 84};
  int written = 0;
  for (int step = 0; step <= 126; ++step)
    if (levels.includes(step)) {
      EXPECT_GE(step, 84);
      EXPECT_EQ((step - 84) % 3, 0) << step;
      ++written;
    }
  EXPECT_EQ(written, 15);
  EXPECT_TRUE(levels.includes(126));
  EXPECT_FALSE(levels.includes(81));
}

}  // namespace
}  // namespace wmbp::axisym
