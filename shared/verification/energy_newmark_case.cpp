#include "verification/energy_newmark_case.hpp"

#include "mesh/structured_mesh.hpp"
#include "structure/elastic_structure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace wmbp::verification {
namespace {

constexpr double length = 10e-3;  // L [m]
constexpr double release_velocity = 10e-3;  // [m/s]
constexpr int n_steps = 1000;
constexpr int steps_per_period = 40;

using Beam = structure::ElasticStructure<2, fem::Cartesian<2>>;

/// Undeformed, with the transverse velocity on every free dof.
structure::StructureState released(const Beam& beam) {
  auto state = beam.at_rest(0.0);
  const auto layout = structure::displacement_layout(beam.dofs());
  for (mesh::Index i = 0; i < beam.dofs().n_dofs(); ++i) state.velocity[layout.global(1, i)] = release_velocity;
  for (const mesh::Index dof : beam.motion().dofs()) state.velocity[dof] = 0.0;
  return state;
}

struct History {
  double max_drift = 0.0;           ///< max_n |E^n - E^0| / E^0
  double max_increase = -1.0;       ///< max_n (E^{n+1} - E^n) / E^0
  double max_balance_error = 0.0;   ///< max_n |E^{n+1} - E^n + dissipation^n| / E^0
  double final_ratio = 1.0;         ///< E^N / E^0
  double first_period_ratio = 1.0;  ///< E after one period T_1 / E^0
};

template <class Scheme>
History run(const Beam& beam, double time_step) {
  Scheme scheme(beam.matrices(), beam.motion(), time_step, released(beam));
  const auto& matrices = beam.matrices();
  const double initial = structure::mechanical_energy(matrices, scheme.state()).total();
  History history;
  double before = initial;
  for (int n = 0; n < n_steps; ++n) {
    const structure::StructureState old = scheme.state();
    scheme.step();
    const double now = structure::mechanical_energy(matrices, scheme.state()).total();
    const Eigen::VectorXd dv = scheme.state().velocity - old.velocity;
    const Eigen::VectorXd dd = scheme.state().displacement - old.displacement;
    const double dissipation = 0.5 * dv.dot(matrices.mass * dv) + 0.5 * dd.dot(matrices.stiffness * dd);
    history.max_drift = std::max(history.max_drift, std::abs(now - initial) / initial);
    history.max_increase = std::max(history.max_increase, (now - before) / initial);
    history.max_balance_error = std::max(history.max_balance_error, std::abs(now - before + dissipation) / initial);
    before = now;
    if (n + 1 == steps_per_period) history.first_period_ratio = now / initial;
  }
  history.final_ratio = before / initial;
  return history;
}

struct Run {
  mesh::Index dofs;
  double period;  ///< T_1 [s]
  History newmark, backward;
};

Run run_cantilever(double thickness, int cells_along, int cells_across) {
  const auto mesh = mesh::structured_simplex_mesh<2>({0.0, 0.0}, {length, thickness}, {cells_along, cells_across});
  const Beam beam(mesh, structure::ElasticMaterial::membrane(), {structure::clamped<2>("left")});
  const double period = 1.0 / beam.modes(1).frequency(0);
  const double time_step = period / steps_per_period;
  return {beam.n_dofs(), period, run<structure::NewmarkScheme<2>>(beam, time_step),
          run<structure::BackwardScheme<2>>(beam, time_step)};
}

}  // namespace

verify::Report energy_newmark(Effort effort) {
  verify::Report report{"energy-newmark",
                        "energy of an undamped cantilever in vacuum over 1000 steps: conserved by Newmark average "
                        "acceleration, dissipated by the thesis's backward scheme",
                        {},
                        {}};
  const int cells_along = effort == Effort::full ? 20 : 10;
  const int cells_across = effort == Effort::full ? 4 : 2;
  const double thickness = length / 10.0;
  const Run plate = run_cantilever(thickness, cells_along, cells_across);
  report.notes.push_back(fmt::format("L = {} mm, t = {} mm, {} x {} cells P2 ({} dofs), plane strain, membrane material; "
                                     "T1 = {:.4e} s, dt = T1/{}, {} steps ({:.0f} periods)",
                                     1e3 * length, 1e3 * thickness, cells_along, cells_across, plate.dofs, plate.period,
                                     steps_per_period, n_steps, double(n_steps) / steps_per_period));
  report.notes.push_back(fmt::format("Newmark:  max |E^n - E^0| / E^0 = {:.2e}, E^N / E^0 = {:.12f}",
                                     plate.newmark.max_drift, plate.newmark.final_ratio));
  report.notes.push_back(fmt::format("backward: E(T1) / E^0 = {:.4f}, E^N / E^0 = {:.3e}, largest step change "
                                     "(E^(n+1) - E^n) / E^0 = {:+.2e}, energy balance error {:.1e}",
                                     plate.backward.first_period_ratio, plate.backward.final_ratio,
                                     plate.backward.max_increase, plate.backward.max_balance_error));
  // A mode of circular frequency omega keeps 1 / (1 + (omega dt)^2) of its energy per step.
  const double omega_dt = 2.0 * std::numbers::pi / steps_per_period;
  report.notes.push_back(fmt::format("backward scheme on the first mode at dt = T1/{}: energy factor per period "
                                     "(1 + (omega dt)^2)^-{} = {:.4f} (the thesis uses 42 steps per period)",
                                     steps_per_period, steps_per_period,
                                     std::pow(1.0 + omega_dt * omega_dt, -double(steps_per_period))));
  // Roundoff sets a floor to the drift of about eps cond(M / (beta dt^2) + K), which grows with
  // the slenderness: shown, not asserted, on a beam of L / t = 50.
  const Run slender = run_cantilever(length / 50.0, 25, 1);
  report.notes.push_back(fmt::format("slender beam L/t = 50, 25 x 1 cells ({} dofs): Newmark drift {:.2e} (roundoff "
                                     "floor), backward E^N / E^0 = {:.3e}",
                                     slender.dofs, slender.newmark.max_drift, slender.backward.final_ratio));
  report.quantities.push_back({"Newmark: max relative energy drift over 1000 steps", plate.newmark.max_drift, 1e-8, 0.0,
                               verify::Criterion::upper_bound, "",
                               "average acceleration conserves E exactly (roundoff only)"});
  report.quantities.push_back({"backward: largest energy increase over a step / E^0", plate.backward.max_increase,
                               1e-12, 0.0, verify::Criterion::upper_bound, "", "E^(n+1) <= E^n for the backward scheme"});
  report.quantities.push_back({"backward: energy balance error / E^0", plate.backward.max_balance_error, 1e-9, 0.0,
                               verify::Criterion::upper_bound, "",
                               "E^n - E^(n+1) = |v^(n+1) - v^n|_M^2 / 2 + |d^(n+1) - d^n|_K^2 / 2"});
  return report;
}

}  // namespace wmbp::verification
