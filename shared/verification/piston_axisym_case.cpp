#include "verification/piston_axisym_case.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "levelset/motion_laws.hpp"
#include "levelset/shapes.hpp"
#include "mesh/structured_mesh.hpp"
#include "physics/unsteady_flow_solver.hpp"

namespace wmbp::verification {
namespace {

using Tube = fem::Axisymmetric;

constexpr double radius = 4e-3;         // R [m]
constexpr double length = 16e-3;        // tube length [m]
constexpr double piston_rest = 4.1e-3;  // height of the piston face at mid-stroke [m]
constexpr double stroke = 1e-3;         // Φ, peak to peak [m]
constexpr double frequency = 50.0;      // f [Hz]
const physics::FluidProperties blood{};

struct PistonRun {
  int radial_cells;
  int steps_per_period;
  mesh::Index unknowns = 0;
  double volume_out = 0.0;              ///< through the open end during the outward stroke [m^3]
  double volume_in = 0.0;               ///< back in during the return stroke [m^3]
  double max_mass_residual = 0.0;       ///< max |net outflow| over the steps [m^3/s]
  double max_flow_rate = 0.0;           ///< max |Q_out| [m^3/s]
  double volume_change_mismatch = 0.0;  ///< |Σ Δt Q_out + Δ|Ω^f|| over the period [m^3]
  mesh::Index extended_dofs = 0;        ///< dofs extended into newly uncovered cells (Eq. 3.39), total
  double seconds_per_step = 0.0;
};

PistonRun run(int n, int steps_per_period) {
  const double h = radius / n;
  const auto mesh = mesh::structured_simplex_mesh<2>({0.0, 0.0}, {radius, length}, {n, int(std::lround(length / h))});
  auto piston = std::make_shared<levelset::MovingBody<2>>(
      std::make_shared<levelset::HalfSpace<2>>(Point<2>(0.0, piston_rest), Vector<2>(0.0, 1.0)),
      levelset::axial_stroke_motion<2>(stroke, frequency));

  physics::UnsteadyFlowProblem<2> problem{.parameters = {.fluid = blood}};
  problem.boundary_conditions = [piston](double) {
    physics::FlowBoundaryConditions<2> conditions;
    conditions.velocity = {physics::no_slip<2>("right")};
    conditions.nitsche = {physics::moving_wall<2>(*piston)};
    return conditions;  // "top": do-nothing, zero pressure
  };
  problem.backflow_stabilised = {"top"};
  physics::CutUnsteadyFlowSolver<2, Tube> solver(mesh, {piston, [piston](double t) { piston->set_time(t); }}, problem,
                                                 {.scheme = physics::TimeScheme::bdf2});
  const double period = 1.0 / frequency, dt = period / steps_per_period;
  solver.initialise(-0.25 * period);

  PistonRun result{n, steps_per_period};
  const double volume_start = solver.fluid_volume();
  double volume_through_top = 0.0, seconds = 0.0;
  for (int k = 1; k <= steps_per_period; ++k) {
    const auto& step = solver.step(dt);
    const double outflow = solver.flow_rate("top");
    // the outward stroke is the first half period
    (k <= steps_per_period / 2 ? result.volume_out : result.volume_in) += dt * outflow;
    volume_through_top += dt * outflow;
    result.max_mass_residual = std::max(result.max_mass_residual, std::abs(step.net_outflow));
    result.max_flow_rate = std::max(result.max_flow_rate, std::abs(outflow));
    result.extended_dofs += step.transfer.extended + step.transfer.extrapolated;
    seconds += step.timings.total();
  }
  result.volume_in = -result.volume_in;
  result.volume_change_mismatch = std::abs(volume_through_top + solver.fluid_volume() - volume_start);
  result.unknowns = solver.space().layout().n_dofs();
  result.seconds_per_step = seconds / steps_per_period;
  return result;
}

}  // namespace

verify::Report piston_axisym(Effort effort) {
  verify::Report report{"piston-axisym",
                        "unsteady cut-FEM flow with a moving body: an embedded piston oscillating in a tube with an "
                        "open end, volume through the open end against the swept volume, mass balance per step",
                        {},
                        {}};
  const double swept = std::numbers::pi * radius * radius * stroke;
  report.notes.push_back(
      fmt::format("R = {} mm, stroke {} mm at {} Hz (peak piston speed {:.3f} m/s, Re = {:.0f}), "
                  "blood; BDF2, semi-implicit convection, backflow-stabilised open end; "
                  "V_swept = pi R^2 stroke = {:.6e} m^3",
                  1e3 * radius, 1e3 * stroke, frequency, std::numbers::pi * frequency * stroke,
                  std::numbers::pi * frequency * stroke * 2.0 * radius * blood.density / blood.viscosity, swept));
  report.notes.push_back(
      "cells/R  steps/T  unknowns  V_out/V_swept-1  V_in/V_swept-1  max|mass res|/max Q  |sum dt Q + dV|/V  "
      "extended dofs  s/step");
  const std::vector<std::pair<int, int>> levels = effort == Effort::full
                                                      ? std::vector<std::pair<int, int>>{{8, 100}, {16, 200}, {32, 200}}
                                                      : std::vector<std::pair<int, int>>{{8, 100}};
  std::vector<PistonRun> runs;
  for (const auto& [n, steps] : levels) {
    runs.push_back(run(n, steps));
    const PistonRun& r = runs.back();
    report.notes.push_back(fmt::format(
        "{:7d}  {:7d}  {:8d}  {:+.3e}       {:+.3e}      {:.2e}             {:.2e}"
        "          {:6d}  {:.4f}",
        n, steps, r.unknowns, r.volume_out / swept - 1.0, r.volume_in / swept - 1.0,
        r.max_mass_residual / r.max_flow_rate, r.volume_change_mismatch / swept, r.extended_dofs, r.seconds_per_step));
  }
  const PistonRun& finest = runs.back();
  const std::string source = "incompressibility: V_out = pi R^2 stroke";
  report.quantities.push_back({"volume out of the open end over the outward stroke", finest.volume_out, swept, 1e-3,
                               verify::Criterion::relative, "m^3", source});
  report.quantities.push_back({"volume drawn back in over the return stroke (backflow)", finest.volume_in, swept, 1e-3,
                               verify::Criterion::relative, "m^3", source});
  report.quantities.push_back({"mass balance max |net outflow| / max |Q_out| over the steps",
                               finest.max_mass_residual / finest.max_flow_rate, 1e-10, 0.0,
                               verify::Criterion::upper_bound, "", "discrete continuity tested with q_h = 1"});
  return report;
}

}  // namespace wmbp::verification
