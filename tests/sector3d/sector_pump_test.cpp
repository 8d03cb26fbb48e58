// The 120-degree sector pump scene (sector3d/sector_pump) over the first steps of the flat design
// at a reduced stroke, on meshes coarser than the default:
//   - the trailing-edge sensor sits on the rim bonded to the holder: it follows phi(t) =
//     stroke/2 sin(2 pi f t) exactly (thesis Eq. 3.4, strong Dirichlet motion);
//   - the membrane stays symmetric: its nodes on the cut planes move in the planes (Eq. 3.9);
//   - mass balance: V_out - V_in equals the membrane's volume change (the whole pump's, from its
//     surface with the mirror images), within 1e-3 of the swept volume as in 2D.
#include "coarse_sector_pump.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

namespace wmbp::sector3d {
namespace {

/// The largest |d . n| of the membrane's nodes on its cut planes, relative to the largest |d|.
double largest_normal_displacement(const SectorPump& pump) {
  const auto& dofs = pump.membrane().dofs();
  const auto& mesh = dofs.mesh();
  const Eigen::VectorXd& d = pump.solver().structure_state().displacement;
  const auto points = dofs.dof_coordinates();
  const auto displacement = [&](mesh::Index i) { return Vector<3>(d[i], d[dofs.n_dofs() + i], d[2 * dofs.n_dofs() + i]); };
  double largest = 0.0, normal = 0.0;
  for (mesh::Index i = 0; i < dofs.n_dofs(); ++i) largest = std::max(largest, displacement(i).norm());
  for (const CutPlane plane : {CutPlane::start, CutPlane::end}) {
    const double azimuth = plane == CutPlane::start ? 0.0 : sector_angle;
    const Vector<3> n(-std::sin(azimuth), std::cos(azimuth), 0.0);
    for (const mesh::Index f : mesh.facets_with_tag(cut_plane_name(plane)))
      for (const mesh::Index v : mesh.facet(f).vertices) normal = std::max(normal, std::abs(displacement(v).dot(n)));
  }
  return normal / largest;
}

TEST(SectorPump, FirstStepsFollowTheHolderKeepTheSymmetryAndBalanceTheVolume) {
  testing::CoarseSectorPump scene(0.5e-3);
  SectorPump& pump = scene.pump;
  std::vector<pump::PumpSample> samples{pump.sample()};
  fmt::print("background {} tetrahedra, membrane {} tetrahedra (P2: {} dofs)\n", scene.background.n_cells(),
             scene.membrane.n_cells(), pump.membrane().n_dofs());
  for (int n = 0; n < 3; ++n) {
    const auto start = std::chrono::steady_clock::now();
    const fsi::FsiStepDiagnostics& d = pump.step();
    samples.push_back(pump.sample());
    const auto& s = samples.back();
    const double normal = largest_normal_displacement(pump);
    fmt::print("step {}: {} unknowns, {} GMRES iterations, {:.1f} s (cut {:.1f}, flow assembly {:.1f}, coupling {:.1f}, "
               "solve {:.1f}); Q_in {:.4f}, Q_out {:.4f} l/min; trailing edge {:.4e} m (holder {:.4e}); |d.n| on the "
               "cut planes {:.1e} of max |d|\n",
               n + 1, d.n_unknowns, d.gmres_iterations,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), d.flow.timings.cutting,
               d.flow.timings.assembly, d.timings.coupling, d.timings.solve, s.inlet_flow_m3_s / units::l_per_min,
               s.outlet_flow_m3_s / units::l_per_min, s.sensor_displacement_m[2], s.holder_displacement_m, normal);
    // the sensor sits a sagitta inside the bonded rim
    EXPECT_NEAR(s.sensor_displacement_m[2], s.holder_displacement_m, 1e-4 * s.holder_displacement_m);
    EXPECT_LT(normal, 1e-3);
    EXPECT_GT(d.gmres_iterations, 0);
  }
  const pump::PeriodBalance balance = pump::last_period_balance(samples, samples.back().time_s);
  const double imbalance = std::abs(balance.imbalance_m3()) / scene.swept_volume();
  fmt::print("volume balance over {} steps: V_in {:.4e}, V_out {:.4e}, dV_s {:.4e} ml; imbalance {:.2e} of the swept "
             "volume\n",
             samples.size() - 1, balance.inlet_volume_m3 / units::ml, balance.outlet_volume_m3 / units::ml,
             balance.structure_volume_change_m3 / units::ml, imbalance);
  EXPECT_LT(imbalance, 1e-3);
}

}  // namespace
}  // namespace wmbp::sector3d
