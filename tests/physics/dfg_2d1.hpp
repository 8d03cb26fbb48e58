#pragma once
// Schaefer & Turek (1996) benchmark 2D-1, steady flow around a cylinder at Re = 20, on a fitted
// gmsh mesh (reference values and set-up in shared/reference/benchmarks.yaml):
//   channel [0, 2.2] x [0, 0.41], cylinder of diameter D = 0.1 centred at (0.2, 0.2),
//   rho = 1, mu = 1e-3, inflow u = 4 Um y (H - y) / H^2 with Um = 0.3 (mean 0.2), no-slip walls and
//   cylinder, do-nothing outlet;
//   c_D, c_L = 2 F / (rho Umean^2 D) from the reaction force on the cylinder,
//   delta_p = p(0.15, 0.2) - p(0.25, 0.2), the front and back points of the cylinder (mesh vertices).
// Level k halves the mesh size of level k - 1: h = D / (10 * 2^k) on the cylinder, four times that
// far from it.
#include "flow_test_support.hpp"
#include "mesh/gmsh_mesh.hpp"

#include <fmt/format.h>

#include <chrono>
#include <stdexcept>

namespace wmbp::physics::testing {

struct DfgReference {
  static constexpr double drag = 5.57953523384;
  static constexpr double lift = 0.010618948146;
  static constexpr double pressure_difference = 0.11752016697;
};

struct DfgResult {
  double drag_coefficient;
  double lift_coefficient;
  double pressure_difference;  // [Pa]
  mesh::Index cells;
  mesh::Index unknowns;
  int newton_iterations;
  double seconds;  // mesh + assembly + solves
};

inline constexpr double dfg_height = 0.41, dfg_diameter = 0.1, dfg_peak_velocity = 0.3, dfg_mean_velocity = 0.2;
inline constexpr FluidProperties dfg_fluid{.density = 1.0, .viscosity = 1e-3};

/// The channel with the cylinder as .geo text, refined towards the cylinder by a distance field.
inline std::string dfg_geometry(int level) {
  const double cylinder_size = dfg_diameter / (10.0 * (1 << level)), far_size = 4.0 * cylinder_size;
  return fmt::format(R"(
Point(1) = {{0, 0, 0}}; Point(2) = {{2.2, 0, 0}}; Point(3) = {{2.2, 0.41, 0}}; Point(4) = {{0, 0.41, 0}};
Point(5) = {{0.2, 0.2, 0}};
Point(6) = {{0.15, 0.2, 0}}; Point(7) = {{0.2, 0.25, 0}}; Point(8) = {{0.25, 0.2, 0}}; Point(9) = {{0.2, 0.15, 0}};
Line(1) = {{1, 2}}; Line(2) = {{2, 3}}; Line(3) = {{3, 4}}; Line(4) = {{4, 1}};
Circle(5) = {{6, 5, 7}}; Circle(6) = {{7, 5, 8}}; Circle(7) = {{8, 5, 9}}; Circle(8) = {{9, 5, 6}};
Curve Loop(1) = {{1, 2, 3, 4}}; Curve Loop(2) = {{5, 6, 7, 8}};
Plane Surface(1) = {{1, 2}};
Physical Curve("walls") = {{1, 3}}; Physical Curve("outlet") = {{2}}; Physical Curve("inlet") = {{4}};
Physical Curve("cylinder") = {{5, 6, 7, 8}};
Physical Surface("fluid") = {{1}};
Field[1] = Distance; Field[1].CurvesList = {{5, 6, 7, 8}}; Field[1].NumPointsPerCurve = 400;
Field[2] = Threshold; Field[2].InField = 1; Field[2].SizeMin = {0}; Field[2].SizeMax = {1};
Field[2].DistMin = 0.0; Field[2].DistMax = 0.25;
Background Field = 2;
Mesh.MeshSizeExtendFromBoundary = 0; Mesh.MeshSizeFromPoints = 0; Mesh.MeshSizeFromCurvature = 0;
)",
                     cylinder_size, far_size);
}

/// Nodal value of a scalar P1 field at a mesh vertex located at x.
inline double value_at_vertex(const mesh::SimplexMesh<2>& mesh, const Eigen::VectorXd& field, const Point<2>& x) {
  for (mesh::Index v = 0; v < mesh.n_vertices(); ++v)
    if ((mesh.vertex(v) - x).norm() < 1e-12) return field[v];
  throw std::invalid_argument(fmt::format("no mesh vertex at ({}, {})", x[0], x[1]));
}

inline FlowProblem<2> dfg_problem(const FlowPenalties& penalties) {
  FlowProblem<2> problem{.parameters = {.fluid = dfg_fluid, .penalties = penalties}, .convection = true};
  const VectorField<2> inflow = [](const Point<2>& x) {
    return Vector<2>(4.0 * dfg_peak_velocity * x[1] * (dfg_height - x[1]) / (dfg_height * dfg_height), 0.0);
  };
  problem.boundary_conditions.velocity = {{"inlet", inflow}, no_slip<2>("walls"), no_slip<2>("cylinder")};
  return problem;
}

/// Meshes level `level`, solves by Newton from the Stokes solution and evaluates the benchmark.
inline DfgResult solve_dfg(int level, const FlowPenalties& penalties = {}) {
  const auto start = std::chrono::steady_clock::now();
  const auto mesh = mesh::mesh_from_geo<2>(dfg_geometry(level));
  StationaryFlowSolver<2, fem::Cartesian<2>> solver(mesh, dfg_problem(penalties));
  solver.run();
  const Vector<2> force = solver.boundary_force("cylinder");
  const double scale = 2.0 / (dfg_fluid.density * dfg_mean_velocity * dfg_mean_velocity * dfg_diameter);
  const Eigen::VectorXd pressure = solver.component(2);
  const double delta_p = value_at_vertex(mesh, pressure, {0.15, 0.2}) - value_at_vertex(mesh, pressure, {0.25, 0.2});
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {scale * force[0],
          scale * force[1],
          delta_p,
          mesh.n_cells(),
          solver.space().layout().n_dofs(),
          int(solver.history().relative_updates.size()),
          seconds};
}

/// One row of the convergence table, with relative errors against the reference.
inline std::string dfg_row(int level, const DfgResult& r) {
  return fmt::format(
      "  level {}  {:7d} cells {:7d} unknowns  c_D {:.5f} ({:+.2e})  c_L {:.5f} ({:+.2e})  "
      "dp {:.5f} ({:+.2e})  {} Newton steps  {:.1f} s",
      level, r.cells, r.unknowns, r.drag_coefficient, r.drag_coefficient / DfgReference::drag - 1.0, r.lift_coefficient,
      r.lift_coefficient / DfgReference::lift - 1.0, r.pressure_difference,
      r.pressure_difference / DfgReference::pressure_difference - 1.0, r.newton_iterations, r.seconds);
}

}  // namespace wmbp::physics::testing
