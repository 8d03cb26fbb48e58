#include "verification/thin_membrane_leak_case.hpp"

#include "fsi/monolithic_fsi_solver.hpp"
#include "mesh/structured_mesh.hpp"
#include "verification/convergence.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <numbers>

namespace wmbp::verification {
namespace {

using Planar = fem::Cartesian<2>;

constexpr double length = 10e-3, height = 5e-3;       // channel [m]
constexpr double thickness = 0.08e-3;                 // membrane, below a third of every cell leg [m]
constexpr double membrane_x = 5.093e-3;               // off the grid [m]
constexpr double overhang = 0.3e-3;                   // the clamped ends lie outside the channel [m]
constexpr double pressure_amplitude = 1000.0;         // upstream port [Pa]: a deflection of h / 2
constexpr double frequency = 20.0;                    // [Hz]
constexpr physics::FluidProperties blood{.density = 1060.0, .viscosity = 3.5e-3};

/// int over the upstream face of the membrane of d' . n_f: the interface points whose material
/// point lies on the upstream face at rest. Not the sign of n_f . e_x: where the thin membrane's
/// faces pass close to the lines of a refined cut cell, the cut has tiny interface pieces of either
/// orientation on both faces.
double upstream_displaced_flux(const fsi::MonolithicFsiSolver<2, Planar>& solver) {
  double flux = 0.0;
  solver.flow().space().for_each_boundary_piece(physics::embedded_interface, [&](const auto& values, const auto& points,
                                                                                 const auto&) {
    for (int q = 0; q < values.n_points(); ++q)
      if (solver.surface().material_point(values.point(q)).position[0] < membrane_x)
        flux += values.JxW(q) * solver.structure_velocity(values.point(q)).dot(points.normals[q]);
  });
  return flux;
}

}  // namespace

ThinMembraneRun run_thin_membrane(int cells, int steps_per_period, int periods) {
  const auto background =
      mesh::structured_simplex_mesh<2>({0.0, 0.0}, {length, height}, {cells, cells / 2});
  const auto membrane_mesh = mesh::structured_simplex_mesh<2>(
      {membrane_x - 0.5 * thickness, -overhang}, {membrane_x + 0.5 * thickness, height + overhang}, {2, 28});
  const structure::ElasticStructure<2, Planar> membrane(
      membrane_mesh, structure::ElasticMaterial::membrane(),
      {structure::clamped<2>("bottom"), structure::clamped<2>("top")});

  fsi::FsiProblem<2> problem;
  problem.flow.parameters = {.fluid = blood};
  problem.flow.boundary_conditions = [](double time_s) {
    physics::FlowBoundaryConditions<2> conditions;
    conditions.velocity = {physics::no_slip<2>("bottom"), physics::no_slip<2>("top")};
    conditions.traction = {
        physics::prescribed_pressure<2>("left", pressure_amplitude * std::sin(2.0 * std::numbers::pi * frequency * time_s)),
        physics::prescribed_pressure<2>("right", 0.0)};
    return conditions;
  };
  problem.flow.backflow_stabilised = {"left", "right"};
  const double time_step = 1.0 / (frequency * steps_per_period);
  fsi::MonolithicFsiSolver<2, Planar> solver(background, membrane, problem, {.time_step_s = time_step});
  solver.initialise(0.0);
  const double initial_volume = solver.flow().fluid_volume();

  ThinMembraneRun result{cells, length / cells, 0, steps_per_period * periods, 0.0, 0.0, 0.0, 0.0, {}};
  FsiStepShares& shares = result.per_step;
  double worst_leak = 0.0, port_volume = 0.0, last_port_flux = 0.0;
  const mesh::Index n_scalar = membrane.dofs().n_dofs();
  for (int n = 0; n < result.steps; ++n) {
    const fsi::FsiStepDiagnostics& step = solver.step();
    shares.geometry += step.timings.geometry;
    shares.cutting += step.flow.timings.cutting;
    shares.transfer += step.flow.timings.transfer;
    shares.flow_assembly += step.flow.timings.assembly;
    shares.coupling += step.timings.coupling;
    shares.solve += step.timings.solve;
    const double port_flux = solver.flow().flow_rate("left") + solver.flow().flow_rate("right");
    const double displaced = upstream_displaced_flux(solver);
    worst_leak = std::max(worst_leak, std::abs(solver.flow().flow_rate("left") + displaced));
    result.displaced_flux = std::max(result.displaced_flux, std::abs(displaced));
    result.peak_deflection = std::max(result.peak_deflection,
                                      solver.structure_state().displacement.head(n_scalar).cwiseAbs().maxCoeff());
    port_volume += time_step * port_flux;
    last_port_flux = port_flux;
  }
  for (double* share : {&shares.geometry, &shares.cutting, &shares.transfer, &shares.flow_assembly, &shares.coupling,
                        &shares.solve})
    *share /= result.steps;
  result.unknowns = solver.last_step().n_unknowns;
  result.worst_leak = worst_leak / result.displaced_flux;
  // The last cut used d^(N-1): the fluxes of steps 1 .. N-1 moved the fluid volume to it.
  const double volume_change = solver.flow().fluid_volume() - initial_volume;
  const double displaced_volume = result.displaced_flux / (2.0 * std::numbers::pi * frequency);
  result.volume_balance = std::abs(volume_change + port_volume - time_step * last_port_flux) / displaced_volume;
  return result;
}

verify::Report thin_membrane_leak(Effort effort) {
  verify::Report report{"thin-membrane-leak",
                        "FSI: an elastic membrane thinner than the fluid cells between two ports, oscillated by the "
                        "pressure difference: no fluid crosses it, fluid volume balance",
                        {},
                        {}};
  report.notes.push_back(fmt::format(
      "channel {} x {} mm, membrane {} mm thick (P2, membrane material), clamped outside the channel; "
      "blood, Navier-Stokes; upstream port {} sin(2 pi {} t) Pa, downstream 0; BDF1 + backward structure, steps per period = cells along",
      1e3 * length, 1e3 * height, 1e3 * thickness, pressure_amplitude, frequency));
  report.notes.push_back("  cells   h [mm]  h/t  unknowns  steps  max displaced flux [m^2/s]  peak deflection [m]  "
                         "max leak / displaced  volume balance  rate");
  // h and dt refined together: 20 steps per period on 20 cells, and so on.
  const std::vector<int> meshes = effort == Effort::full ? std::vector<int>{20, 40, 80} : std::vector<int>{20, 40};
  const int periods = effort == Effort::full ? 2 : 1;
  double worst_leak = 0.0, finest_balance = 0.0, worst_rate = 1e9;
  const ThinMembraneRun* previous = nullptr;
  std::vector<ThinMembraneRun> runs;
  runs.reserve(meshes.size());
  for (const int cells : meshes) {
    const ThinMembraneRun& r = runs.emplace_back(run_thin_membrane(cells, cells, periods));
    const double rate = previous ? observed_rate(previous->volume_balance, r.volume_balance, previous->cell_size,
                                                 r.cell_size)
                                 : 0.0;
    report.notes.push_back(fmt::format("  {:5d}  {:6.3f}  {:4.1f}  {:8d}  {:5d}  {:.4e}  {:.4e}  {:.2e}  {:.2e}  {}",
                                       r.cells, 1e3 * r.cell_size, r.cell_size / thickness, r.unknowns, r.steps,
                                       r.displaced_flux, r.peak_deflection, r.worst_leak, r.volume_balance,
                                       previous ? fmt::format("{:.2f}", rate) : std::string("-")));
    if (previous) worst_rate = std::min(worst_rate, rate);
    worst_leak = std::max(worst_leak, r.worst_leak);
    finest_balance = r.volume_balance;
    previous = &r;
  }
  report.quantities.push_back({"max |Q_in + displaced flux| / max displaced flux", worst_leak, 1e-8, 0.0,
                               verify::Criterion::upper_bound, "",
                               "separate dofs on the two sides of the membrane (XFEM components)"});
  // The explicit geometric coupling (Ω^f(d^n)) and BDF1 are first order in time: the balance must
  // converge at least at that rate (verify::Criterion has no lower bound: 0.9 / rate <= 1).
  report.quantities.push_back({"fluid volume balance: order under joint refinement of h and dt, 0.9 / rate",
                               worst_rate > 0.0 ? 0.9 / worst_rate : std::numeric_limits<double>::infinity(), 1.0, 0.0,
                               verify::Criterion::upper_bound, "", "first order: explicit geometry and BDF1"});
  report.quantities.push_back({"fluid volume balance / displaced volume on the finest mesh", finest_balance, 1e-2, 0.0,
                               verify::Criterion::upper_bound, "", "d|Ω^f|/dt = - sum of the port fluxes"});
  return report;
}

}  // namespace wmbp::verification
