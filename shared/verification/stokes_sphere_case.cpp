#include "verification/stokes_sphere_case.hpp"

#include "levelset/shapes.hpp"
#include "mesh/gmsh_mesh.hpp"
#include "physics/stationary_flow_solver.hpp"
#include "verification/convergence.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace wmbp::verification {
namespace {

constexpr double tube_radius = 2e-3;                // R [m]
constexpr double sphere_radius = tube_radius / 4;   // a [m], lambda = 1/4
constexpr double half_length = 4.0 * tube_radius;   // Z [m]: the tube is [-Z, Z]
constexpr double speed = 1e-3;                      // U [m/s]
const physics::FluidProperties blood{};

physics::FlowProblem<2> sphere_problem() {
  physics::FlowProblem<2> problem{.parameters = {.fluid = blood}, .convection = false};
  const physics::VectorField<2> moving_frame = [](const Point<2>&) { return Vector<2>(0.0, -speed); };
  problem.boundary_conditions.velocity = {{"wall", moving_frame}, {"upstream", moving_frame}};
  problem.boundary_conditions.nitsche = {physics::weak_no_slip<2>(std::string(physics::embedded_interface))};
  return problem;
}

struct LevelResult {
  int cells_across_sphere_radius;
  mesh::Index cells;
  mesh::Index unknowns;
  double drag;  ///< [N], in the direction of the flow (-z)
};

/// The meridian section of the tube as .geo text, with cells of size a / m within 1.3 a of the
/// sphere centre, growing to 8 times that (at most R / 6) beyond 3 a. The sphere is not part of
/// the geometry: the mesh does not fit it.
std::string tube_geometry(int m) {
  const double near = sphere_radius / m, far = std::min(8.0 * near, tube_radius / 6.0);
  return fmt::format(R"(
Point(1) = {{0, {0}, 0}}; Point(2) = {{{1}, {0}, 0}}; Point(3) = {{{1}, {2}, 0}}; Point(4) = {{0, {2}, 0}};
Point(5) = {{0, 0, 0}};
Line(1) = {{1, 2}}; Line(2) = {{2, 3}}; Line(3) = {{3, 4}}; Line(4) = {{4, 1}};
Curve Loop(1) = {{1, 2, 3, 4}}; Plane Surface(1) = {{1}};
Physical Curve("downstream") = {{1}}; Physical Curve("wall") = {{2}}; Physical Curve("upstream") = {{3}};
Physical Curve("axis") = {{4}}; Physical Surface("fluid") = {{1}};
Field[1] = Distance; Field[1].PointsList = {{5}};
Field[2] = Threshold; Field[2].InField = 1; Field[2].SizeMin = {3}; Field[2].SizeMax = {4};
Field[2].DistMin = {5}; Field[2].DistMax = {6};
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0; Mesh.MeshSizeFromPoints = 0; Mesh.MeshSizeFromCurvature = 0;
)",
                     -half_length, tube_radius, half_length, near, far, 1.3 * sphere_radius, 3.0 * sphere_radius);
}

LevelResult solve_level(int m) {
  const auto mesh = mesh::mesh_from_geo<2>(tube_geometry(m));
  cut::FluidDomain<2> domain(mesh);
  domain.update(levelset::Ball<2>({0.0, 0.0}, sphere_radius));
  physics::CutStationaryFlowSolver<2, fem::Axisymmetric> solver(domain, sphere_problem());
  solver.run();
  return {m, mesh.n_cells(), solver.space().layout().n_dofs(),
          -solver.boundary_force(physics::embedded_interface)[1]};
}

}  // namespace

double haberman_sayre_wall_factor(double radius_ratio) {
  const double l = radius_ratio;
  return (1.0 - 0.75857 * std::pow(l, 5)) /
         (1.0 - 2.1050 * l + 2.0865 * std::pow(l, 3) - 1.7068 * std::pow(l, 5) + 0.72603 * std::pow(l, 6));
}

verify::Report stokes_sphere_axisym(Effort effort) {
  const double lambda = sphere_radius / tube_radius;
  const double stokes_drag = 6.0 * std::numbers::pi * blood.viscosity * sphere_radius * speed;
  const double reference = stokes_drag * haberman_sayre_wall_factor(lambda);
  verify::Report report{"stokes-sphere-axisym",
                        "Stokes drag on a sphere embedded on the axis of a tube (axisymmetric cut-FEM, Nitsche "
                        "no-slip), against 6 pi mu a U K(a/R) with the wall correction of Haberman & Sayre (1958)",
                        {},
                        {}};
  const physics::FlowPenalties penalties;
  report.notes.push_back(fmt::format("a = {} mm, R = {} mm (a/R = {}), tube length {} R, U = {} m/s, mu = {} Pa s; "
                                     "K = {:.5f}, 6 pi mu a U = {:.5e} N; gamma_Sigma = {}, gamma_g = {}",
                                     1e3 * sphere_radius, 1e3 * tube_radius, lambda, 2.0 * half_length / tube_radius,
                                     speed, blood.viscosity, haberman_sayre_wall_factor(lambda), stokes_drag,
                                     penalties.nitsche, penalties.ghost));
  report.notes.push_back("  cells/a     cells  unknowns     drag [N]    rel. error   rate");
  std::vector<LevelResult> levels;
  std::vector<double> coarse_errors;
  for (const int m : effort == Effort::full ? std::vector<int>{4, 8, 16, 32, 64, 128} : std::vector<int>{8, 16, 32}) {
    levels.push_back(solve_level(m));
    const LevelResult& now = levels.back();
    const double error = std::abs(now.drag / reference - 1.0);
    const double* coarse_error = levels.size() >= 2 ? &coarse_errors.back() : nullptr;
    report.notes.push_back(fmt::format("  {:7d}  {:8d}  {:8d}  {:.6e}  {:+.3e}  {}", m, now.cells, now.unknowns, now.drag,
                                       now.drag / reference - 1.0, rate_column(coarse_error, error, 2.0, 1.0)));
    coarse_errors.push_back(error);
  }
  report.quantities.push_back({fmt::format("drag with {} cells across the sphere radius", levels.back().cells_across_sphere_radius),
                               levels.back().drag, reference, 1e-2, verify::Criterion::relative, "N",
                               "6 pi mu a U x Haberman & Sayre (1958) wall factor"});
  return report;
}

}  // namespace wmbp::verification
