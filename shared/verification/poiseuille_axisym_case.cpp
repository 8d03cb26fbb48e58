#include "verification/poiseuille_axisym_case.hpp"

#include "levelset/shapes.hpp"
#include "mesh/structured_mesh.hpp"
#include "physics/stationary_flow_solver.hpp"
#include "verification/convergence.hpp"
#include "verification/flow_error_norms.hpp"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace wmbp::verification {
namespace {

using Pipe = fem::Axisymmetric;

constexpr double radius = 4e-3;                 // R [m]
constexpr double length = 16e-3;                // L [m]
/// The wall crosses the cells of the column next to it at this fraction of their width, on every
/// level: the cut geometry is self-similar, so that the observed rate is that of h alone.
constexpr double wall_fraction = 0.37;
constexpr double inlet_pressure = 10.0;         // P_in [Pa]
constexpr double outlet_pressure = 2.0;         // P_out [Pa]
constexpr double pressure_gradient = (inlet_pressure - outlet_pressure) / length;  // G [Pa/m]
const physics::FluidProperties blood{};

double exact_flow_rate() { return std::numbers::pi * std::pow(radius, 4) * pressure_gradient / (8.0 * blood.viscosity); }

ExactVelocity<2> exact_velocity() {
  const double G = pressure_gradient, mu = blood.viscosity;
  return {[=](const Point<2>& x) { return Vector<2>(0.0, G * (radius * radius - x[0] * x[0]) / (4.0 * mu)); },
          [=](const Point<2>& x) {
            fem::Gradient<2> gradient = fem::Gradient<2>::Zero();
            gradient(1, 0) = -G * x[0] / (2.0 * mu);
            return gradient;
          }};
}

physics::FlowProblem<2> pipe_problem() {
  physics::FlowProblem<2> problem{.parameters = {.fluid = blood}, .convection = false};
  auto& conditions = problem.boundary_conditions;
  // axial direction z = 1: the tangential (radial) velocity vanishes at inlet and outlet
  conditions.velocity = {physics::zero_tangential_velocity<2>("bottom", 1),
                         physics::zero_tangential_velocity<2>("top", 1)};
  conditions.traction = {physics::prescribed_pressure<2>("bottom", inlet_pressure),
                         physics::prescribed_pressure<2>("top", outlet_pressure)};
  conditions.nitsche = {physics::weak_no_slip<2>(std::string(physics::embedded_interface))};
  return problem;
}

struct LevelResult {
  double h;  ///< radial grid spacing [m]
  mesh::Index unknowns;
  mesh::Index cut_cells;
  double flow_rate;   ///< through the outlet [m^3/s]
  double inflow;      ///< into the inlet [m^3/s]
  double velocity_l2;
};

/// Level with n whole cells across the radius: h = R / (n + wall_fraction), and the background
/// reaches two cells beyond the wall.
LevelResult solve_level(int n) {
  const double h = radius / (n + wall_fraction);
  const int axial_cells = int(std::lround(length / h));
  const auto mesh = mesh::structured_simplex_mesh<2>({0.0, 0.0}, {(n + 2) * h, length}, {n + 2, axial_cells});
  cut::FluidDomain<2> domain(mesh);
  // the wall: everything beyond r = R is solid
  domain.update(levelset::HalfSpace<2>({radius, 0.0}, {-1.0, 0.0}));
  physics::CutStationaryFlowSolver<2, Pipe> solver(domain, pipe_problem());
  solver.run();
  cut::FluidQuadrature<2> accurate(6);
  accurate.rebuild(domain);
  return {h,
          solver.space().layout().n_dofs(),
          domain.n_cut_cells(),
          solver.flow_rate("top"),
          -solver.flow_rate("bottom"),
          velocity_error_norms<Pipe>(solver.space(), accurate, solver.solution(), exact_velocity()).l2};
}

}  // namespace

verify::Report poiseuille_axisym(Effort effort) {
  verify::Report report{"poiseuille-axisym",
                        "Hagen-Poiseuille flow in the axisymmetric cut-FEM solver with the pipe wall embedded "
                        "(background mesh two cells beyond R, Nitsche no-slip on the level set r = R): flow rate and velocity "
                        "convergence against u_z = G (R^2 - r^2) / (4 mu)",
                        {},
                        {}};
  const physics::FlowPenalties penalties;
  report.notes.push_back(fmt::format("R = {} mm, L = {} mm, P_in - P_out = {} Pa, blood mu = {} Pa s; P1-P1, "
                                     "gamma_Sigma = {}, gamma_g = {}, CIP gamma_p = {}",
                                     1e3 * radius, 1e3 * length, inlet_pressure - outlet_pressure, blood.viscosity,
                                     penalties.nitsche, penalties.ghost, penalties.pressure_jump));
  report.notes.push_back("   n    h [mm]  unknowns   cut   Q error     inflow-outflow   |u - u_h|_L2   rate");
  std::vector<LevelResult> levels;
  const std::vector<int> divisions = effort == Effort::full ? std::vector<int>{4, 8, 16, 32, 64, 128} : std::vector<int>{4, 8, 16};
  const double Q = exact_flow_rate();
  for (const int n : divisions) {
    levels.push_back(solve_level(n));
    const LevelResult& now = levels.back();
    const LevelResult* before = levels.size() >= 2 ? &levels[levels.size() - 2] : nullptr;
    report.notes.push_back(fmt::format("{:4d}  {:8.4f}  {:8d}  {:4d}  {:+.3e}   {:+.3e}       {:.4e}  {}", n,
                                       1e3 * now.h, now.unknowns, now.cut_cells, now.flow_rate / Q - 1.0,
                                       (now.inflow - now.flow_rate) / Q, now.velocity_l2,
                                       rate_column(before ? &before->velocity_l2 : nullptr, now.velocity_l2,
                                                   before ? before->h : 0.0, now.h)));
  }
  // the moderate mesh: 16.37 cells across the pipe radius
  const LevelResult& moderate = levels[2];
  report.quantities.push_back({"flow rate through the outlet, 16.37 cells across R", moderate.flow_rate, Q,
                               5e-3, verify::Criterion::relative, "m^3/s", "Hagen-Poiseuille Q = pi R^4 G / (8 mu)"});
  const LevelResult& coarse = levels[levels.size() - 2];
  const LevelResult& fine = levels.back();
  report.quantities.push_back({"velocity L2 rate (finest pair)",
                               observed_rate(coarse.velocity_l2, fine.velocity_l2, coarse.h, fine.h), 2.0, 0.15,
                               verify::Criterion::absolute, "", "P1 a priori estimate, O(h^2)"});
  report.quantities.push_back({"mass balance |Q_in - Q_out| / Q (finest)", std::abs(fine.inflow - fine.flow_rate) / Q,
                               1e-10, 0.0, verify::Criterion::upper_bound, "",
                               "discrete continuity tested with q_h = 1"});
  return report;
}

}  // namespace wmbp::verification
