// The cut of the 3D membrane over a full period of motion at the largest stroke, 2 mm (issue 7
// acceptance): the sector pump of the flat design (contact with the flanges on) runs one period
// at stroke 2 mm from rest without a failure of the cut or the solver, with the fluid in one
// piece open to the ports at every step (no closed pocket, whose pressure nothing would fix), and
// the whole period's volume balance within 1e-3 of the swept volume. Coarse meshes; several
// minutes: label verification.
#include "coarse_sector_pump.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <numeric>

namespace wmbp::sector3d {
namespace {

/// The fluid dofs not connected through the active cells to a dof on the inlet or the outlet.
mesh::Index dofs_in_closed_pockets(const SectorPump& pump) {
  const auto& space = pump.solver().flow().space();
  const auto& domain = space.domain();
  std::vector<mesh::Index> parent(domain.n_dofs());
  std::iota(parent.begin(), parent.end(), mesh::Index(0));
  const auto root = [&](mesh::Index i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (mesh::Index a = 0; a < domain.n_active(); ++a) {
    const auto dofs = domain.cell_dofs(a);
    for (const mesh::Index d : dofs) parent[root(d)] = root(dofs[0]);
  }
  std::vector<bool> open(domain.n_dofs(), false);
  for (const char* port : {"inlet", "outlet"})
    for (const mesh::Index d : space.boundary_dofs(port)) open[root(d)] = true;
  mesh::Index closed = 0;
  for (mesh::Index d = 0; d < domain.n_dofs(); ++d) closed += !domain.is_hidden(d) && !open[root(d)];
  return closed;
}

TEST(SectorPumpStroke, OnePeriodAtTwoMillimetres) {
  testing::CoarseSectorPump scene(2e-3);
  SectorPump& pump = scene.pump;
  const axisym::PumpCase& settings = scene.settings;
  std::vector<pump::PumpSample> samples{pump.sample()};
  double most_contact_force = 0.0;
  for (int n = 1; n <= settings.numerics.steps_per_period; ++n) {
    const fsi::FsiStepDiagnostics& d = pump.step();
    samples.push_back(pump.sample());
    most_contact_force = std::max(most_contact_force, samples.back().contact_force_N);
    const mesh::Index closed = dofs_in_closed_pockets(pump);
    if (n % 6 == 0 || closed > 0)
      fmt::print("step {:2d}: holder {:+.3f} mm, leading edge {:+.3f} mm, Q_out {:+.3f} l/min, {} cut cells, "
                 "{} GMRES iterations, contact force {:.3f} N, dofs in closed pockets {}\n",
                 n, samples.back().holder_displacement_m / units::mm, samples.back().sensor_displacement_m[0] / units::mm,
                 samples.back().outlet_flow_m3_s / units::l_per_min, pump.solver().flow().domain().n_cut_cells(),
                 d.gmres_iterations, samples.back().contact_force_N, closed);
    EXPECT_EQ(closed, 0) << "step " << n;
  }
  const pump::PeriodBalance balance = pump::last_period_balance(samples, settings.operating_point.period_s());
  const double swept = scene.swept_volume();
  fmt::print("one period at 2 mm: Q = {:.3f} l/min, volume imbalance {:.2e} of the swept volume, largest contact "
             "force {:.3f} N\n",
             balance.mean_outlet_flow_m3_s / units::l_per_min, std::abs(balance.imbalance_m3()) / swept,
             most_contact_force);
  EXPECT_LT(std::abs(balance.imbalance_m3()) / swept, 1e-3);
}

}  // namespace
}  // namespace wmbp::sector3d
