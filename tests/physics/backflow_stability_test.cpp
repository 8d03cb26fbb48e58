// Backflow through a pressure boundary (unsteady_flow_solver.hpp): without the directional
// do-nothing term a do-nothing end that fluid enters feeds kinetic energy into the flow, with it
// (beta = 1) the discrete energy law of the scheme holds.
//
// Scene: a channel [0, 2] x [0, 1] closed by no-slip walls on the left, bottom and top and open on
// the right (do-nothing, sigma n = 0), on 32 x 16 squares of two triangles (h = 1/16), no body
// cut; rho = 1, mu = 1e-3, Δt = 0.03 s, 100 steps. At t = 0 a Gaussian vortex,
//   psi = U r0 exp(-|x - c|^2 / (2 r0^2)),  u = (d psi / dy, -d psi / dx),  U = 1, r0 = 0.2,
// sits near the open end (c = (1.85, 0.5)). The channel is closed elsewhere, so the net flux
// through the open end is zero: wherever fluid leaves, as much enters (Re = U r0 rho / mu = 200).
//
// Energy estimate. All boundary data are zero, so testing the step with (u^{n+1}, p^{n+1}) leaves
// the time derivative, the dissipation (viscous, CIP: symmetric, positive semi-definite) and the
// boundary flux of the skew-symmetric convection (Eq. 3.31) with the backflow term,
//   rho/2 ∫ (u* . n) |u|^2 − beta rho/2 ∫ (u* . n)_− |u|^2,
// which for beta = 1 is rho/2 ∫ (u* . n)_+ |u|^2 >= 0. With E^n = rho/2 |u^n|^2 (consistent mass):
//   BDF1: E^{n+1} <= E^n;
//   BDF2: G^{n+1} <= G^n with G^n = rho/4 (|u^n|^2 + |2 u^n − u^{n−1}|^2) (G-stability), after a
//         first BDF1 step with E^1 <= E^0,
// at every step, to round-off. For beta = 0 the inflowing part −rho/2 ∫ (u* . n)_− |u|^2 is
// unbounded work: the energy, which the physical flow can only lose, grows (measured with BDF2:
// 7.6 E^0 at t = 3 s, about 1e6 E^0 before t = 9 s); with beta = 1 it has fallen to 0.15 E^0
// at t = 3 s.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "core/errors.hpp"
#include "levelset/shapes.hpp"
#include "mesh/structured_mesh.hpp"
#include "physics/unsteady_flow_solver.hpp"

namespace wmbp::physics {
namespace {

using Planar = fem::Cartesian<2>;

constexpr FluidProperties fluid{.density = 1.0, .viscosity = 1e-3};
constexpr double time_step = 0.03;
constexpr int steps = 100;

/// The velocity vectors u^0 .. u^steps of the vortex leaving the channel and the mass matrix rho M.
struct EnergyHistory {
  std::vector<Eigen::VectorXd> velocities;
  Eigen::SparseMatrix<double> mass;
  /// rho/2 |a|^2_M.
  double energy(const Eigen::VectorXd& a) const { return 0.5 * a.dot(mass * a); }
};

EnergyHistory vortex_leaving_the_channel(double beta, TimeScheme scheme) {
  const auto background = mesh::structured_simplex_mesh<2>({0.0, 0.0}, {2.0, 1.0}, {32, 16});
  // no body in the channel: the solver's level set is a disc outside it
  auto outside = std::make_shared<levelset::Ball<2>>(Point<2>(-5.0, 0.5), 0.1);
  UnsteadyFlowProblem<2> problem{.parameters = {.fluid = fluid}};
  problem.boundary_conditions = [](double) {
    FlowBoundaryConditions<2> conditions;
    conditions.velocity = {no_slip<2>("left"), no_slip<2>("bottom"), no_slip<2>("top")};
    return conditions;
  };
  problem.backflow_stabilised = {"right"};
  problem.backflow_coefficient = beta;
  CutUnsteadyFlowSolver<2, Planar> solver(background, {outside, {}}, problem, {.scheme = scheme});
  const Point<2> centre(1.85, 0.5);
  constexpr double speed = 1.0, radius = 0.2;
  solver.initialise(0.0, [&](const Point<2>& x) {
    const Vector<2> r = x - centre;
    const double decay = std::exp(-0.5 * r.squaredNorm() / (radius * radius));
    return Vector<2>(-speed * r[1] / radius * decay, speed * r[0] / radius * decay);
  });

  EnergyHistory history;
  const CutFlowAssembler<2, Planar> assembler(solver.domain(), problem.parameters);
  LinearSystem mass = assembler.zero_system();
  assembler.add_time_derivative(mass, 1.0, Eigen::VectorXd::Zero(mass.rhs.size()));
  history.mass = std::move(mass.matrix);
  history.velocities.push_back(solver.solution());
  for (int n = 0; n < steps; ++n) {
    solver.step(time_step);
    history.velocities.push_back(solver.solution());
  }
  return history;
}

TEST(BackflowStabilisation, WithoutItFluidEnteringADoNothingEndFeedsKineticEnergy) {
  EnergyHistory history;
  try {
    history = vortex_leaving_the_channel(0.0, TimeScheme::bdf2);
  } catch (const NumericalFailure&) {
    SUCCEED() << "the solver gave up: the flow blew up";
    return;
  }
  const double initial = history.energy(history.velocities.front());
  double largest = 0.0;
  for (const Eigen::VectorXd& u : history.velocities) {
    const double energy = history.energy(u);
    largest = std::isfinite(energy) ? std::max(largest, energy) : std::numeric_limits<double>::infinity();
  }
  // the energy estimate bounds E by E^0 (no data, no work); without the term it is exceeded threefold
  EXPECT_GT(largest, 3.0 * initial);
}

TEST(BackflowStabilisation, WithItTheEnergyOfBdf1DecaysAtEveryStep) {
  const EnergyHistory history = vortex_leaving_the_channel(1.0, TimeScheme::bdf1);
  const auto& u = history.velocities;
  for (std::size_t n = 1; n < u.size(); ++n)
    EXPECT_LE(history.energy(u[n]), history.energy(u[n - 1]) * (1.0 + 1e-12)) << "step " << n;
  // the vortex has left through the open end or decayed
  EXPECT_LT(history.energy(u.back()), 0.2 * history.energy(u.front()));
}

TEST(BackflowStabilisation, WithItTheGEnergyOfBdf2DecaysAtEveryStep) {
  const EnergyHistory history = vortex_leaving_the_channel(1.0, TimeScheme::bdf2);
  const auto& u = history.velocities;
  EXPECT_LE(history.energy(u[1]), history.energy(u[0]) * (1.0 + 1e-12)) << "first step (BDF1)";
  const auto g_energy = [&](std::size_t n) {
    return 0.5 * (history.energy(u[n]) + history.energy((2.0 * u[n] - u[n - 1]).eval()));
  };
  for (std::size_t n = 2; n < u.size(); ++n)
    EXPECT_LE(g_energy(n), g_energy(n - 1) * (1.0 + 1e-12)) << "step " << n;
  EXPECT_LT(history.energy(u.back()), 0.2 * history.energy(u.front()));
}

}  // namespace
}  // namespace wmbp::physics
