#include "verification/dfg_embedded_case.hpp"

#include "fem/affine_map.hpp"
#include "levelset/shapes.hpp"
#include "mesh/gmsh_mesh.hpp"
#include "physics/stationary_flow_solver.hpp"

#include <fmt/format.h>

#include <chrono>
#include <stdexcept>

namespace wmbp::verification {
namespace {

using Planar = fem::Cartesian<2>;

constexpr double height = 0.41, diameter = 0.1, peak_velocity = 0.3, mean_velocity = 0.2;
const Point<2> centre(0.2, 0.2);
constexpr physics::FluidProperties fluid{.density = 1.0, .viscosity = 1e-3};

/// The empty channel as .geo text, refined around the (absent) cylinder: cells of size
/// near = D / (10 2^level) within 0.07 of its centre, growing linearly to 4 near at 0.3, and in the
/// band about its circle r = D / 2 a size that starts at near / 2 on the circle and grows at a
/// slope of 1/4 with the distance |r - D / 2| until it meets the former (2 near away). The band
/// puts the resolution where the cut cells carry the boundary layer, the Nitsche forces and the
/// front and back pressures, for 4 % more cells; the mesh still does not fit the cylinder (the
/// band is graded the same way into the body, whose cells are hidden).
std::string channel_geometry(int level) {
  const double near = diameter / (10.0 * (1 << level)), far = 4.0 * near;
  return fmt::format(R"geo(
Point(1) = {{0, 0, 0}}; Point(2) = {{2.2, 0, 0}}; Point(3) = {{2.2, 0.41, 0}}; Point(4) = {{0, 0.41, 0}};
Point(5) = {{0.2, 0.2, 0}};
Line(1) = {{1, 2}}; Line(2) = {{2, 3}}; Line(3) = {{3, 4}}; Line(4) = {{4, 1}};
Curve Loop(1) = {{1, 2, 3, 4}}; Plane Surface(1) = {{1}};
Physical Curve("walls") = {{1, 3}}; Physical Curve("outlet") = {{2}}; Physical Curve("inlet") = {{4}};
Physical Surface("fluid") = {{1}};
Field[1] = Distance; Field[1].PointsList = {{5}};
Field[2] = Threshold; Field[2].InField = 1; Field[2].SizeMin = {0}; Field[2].SizeMax = {1};
Field[2].DistMin = {2}; Field[2].DistMax = {3};
Field[3] = MathEval; Field[3].F = "{4} + {5} * Abs(Sqrt((x - {6})^2 + (y - {7})^2) - {8})";
Field[4] = Min; Field[4].FieldsList = {{2, 3}};
Background Field = 4;
Mesh.MeshSizeExtendFromBoundary = 0; Mesh.MeshSizeFromPoints = 0; Mesh.MeshSizeFromCurvature = 0;
)geo",
                     near, far, 0.07, 0.3, 0.5 * near, 0.25, centre[0], centre[1], 0.5 * diameter);
}

physics::FlowProblem<2> dfg_problem() {
  physics::FlowProblem<2> problem{.parameters = {.fluid = fluid}, .convection = true};
  const physics::VectorField<2> inflow = [](const Point<2>& x) {
    return Vector<2>(4.0 * peak_velocity * x[1] * (height - x[1]) / (height * height), 0.0);
  };
  problem.boundary_conditions.velocity = {{"inlet", inflow}, physics::no_slip<2>("walls")};
  problem.boundary_conditions.nitsche = {physics::weak_no_slip<2>(std::string(physics::embedded_interface))};
  return problem;
}

/// The pressure at x of the first active cell whose background cell contains x [Pa]: the front
/// and back points of the cylinder lie on the interface, inside cut cells of one fluid component.
double pressure_at(const physics::CutFlowSpace<2, Planar>& space, const Eigen::VectorXd& solution, const Point<2>& x) {
  const cut::FluidDomain<2>& domain = space.domain();
  for (cut::ActiveIndex a = 0; a < domain.n_active(); ++a) {
    const Point<2> xi = fem::AffineMap<2>(domain.mesh().cell_points(domain.active_cell(a).cell)).to_reference(x);
    const std::array<double, 3> barycentric{1.0 - xi.sum(), xi[0], xi[1]};
    if (*std::min_element(barycentric.begin(), barycentric.end()) < -1e-12) continue;
    double p = 0.0;
    const auto dofs = domain.cell_dofs(a);
    for (int i = 0; i < 3; ++i) p += barycentric[i] * solution[space.layout().global(2, dofs[i])];
    return p;
  }
  throw std::invalid_argument(fmt::format("no active cell contains ({}, {})", x[0], x[1]));
}

}  // namespace

EmbeddedDfgResult solve_embedded_dfg(int level) {
  const auto start = std::chrono::steady_clock::now();
  const auto mesh = mesh::mesh_from_geo<2>(channel_geometry(level));
  cut::FluidDomain<2> domain(mesh);
  domain.update(levelset::Ball<2>(centre, 0.5 * diameter));
  physics::CutStationaryFlowSolver<2, Planar> solver(domain, dfg_problem());
  // Newton converges quadratically (updates 1e-5, 1e-10, 1e-15): the functionals are converged
  // to round-off once an update is below 1e-9, and the step after it would only cost a factorisation.
  solver.run({.tolerance = 1e-9});
  const Vector<2> force = solver.boundary_force(physics::embedded_interface);
  const double scale = 2.0 / (fluid.density * mean_velocity * mean_velocity * diameter);
  const double delta_p = pressure_at(solver.space(), solver.solution(), {0.15, 0.2}) -
                         pressure_at(solver.space(), solver.solution(), {0.25, 0.2});
  return {level,
          mesh.n_cells(),
          domain.n_cut_cells(),
          solver.space().layout().n_dofs(),
          scale * force[0],
          scale * force[1],
          delta_p,
          int(solver.history().relative_updates.size()),
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}

std::string embedded_dfg_row(const EmbeddedDfgResult& r) {
  return fmt::format("  {:5d} {:8d} {:5d} {:9d}  {:.5f} ({:+.2e})  {:.5f} ({:+.2e})  {:.5f} ({:+.2e})  {:6d}  {:7.1f}",
                     r.level, r.cells, r.cut_cells, r.unknowns, r.drag_coefficient,
                     r.drag_coefficient / DfgReference::drag_coefficient - 1.0, r.lift_coefficient,
                     r.lift_coefficient / DfgReference::lift_coefficient - 1.0, r.pressure_difference,
                     r.pressure_difference / DfgReference::pressure_difference - 1.0, r.newton_steps, r.seconds);
}

verify::Report dfg_2d1(Effort effort) {
  verify::Report report{"dfg-2d1",
                        "Schaefer-Turek DFG 2D-1 (Re = 20) with the cylinder embedded in a gmsh background mesh "
                        "that does not fit it: c_D, c_L (Nitsche flux) and delta_p against benchmarks.yaml",
                        {},
                        {}};
  const physics::FlowPenalties penalties;
  report.notes.push_back(fmt::format("P1-P1, Newton; gamma_v = {}, gamma_div = {}, gamma_p = {}, gamma_g = {}, "
                                     "gamma_Sigma = {}; h = D / (10 2^level) near the cylinder, half of it on its circle",
                                     penalties.velocity_jump, penalties.divergence_jump, penalties.pressure_jump,
                                     penalties.ghost, penalties.nitsche));
  report.notes.push_back("  level    cells   cut  unknowns  c_D (rel. error)     c_L (rel. error)     "
                         "delta_p (rel. error)  Newton  time [s]");
  const int checked_level = effort == Effort::full ? 2 : 1;
  const int finest_level = effort == Effort::full ? 3 : 1;
  EmbeddedDfgResult checked{};
  for (int level = 0; level <= finest_level; ++level) {
    const EmbeddedDfgResult result = solve_embedded_dfg(level);
    report.notes.push_back(embedded_dfg_row(result));
    if (level == checked_level) checked = result;
  }
  // quick: level 1, where the issue's tolerances are not yet reached, with its own bounds
  const bool full = effort == Effort::full;
  const std::string at = fmt::format(" (level {})", checked_level);
  report.quantities.push_back({"c_D" + at, checked.drag_coefficient, DfgReference::drag_coefficient,
                               full ? 5e-3 : 2e-2, verify::Criterion::relative, "", "benchmarks.yaml dfg_2d1.c_D"});
  report.quantities.push_back({"c_L" + at, checked.lift_coefficient, DfgReference::lift_coefficient,
                               full ? 5e-2 : 0.3, verify::Criterion::relative, "", "benchmarks.yaml dfg_2d1.c_L"});
  report.quantities.push_back({"delta_p" + at, checked.pressure_difference, DfgReference::pressure_difference,
                               full ? 1e-2 : 3e-2, verify::Criterion::relative, "Pa", "benchmarks.yaml dfg_2d1.delta_p"});
  // The wall time of each level is in the table, not a criterion: it depends on the machine's load.
  return report;
}

}  // namespace wmbp::verification
