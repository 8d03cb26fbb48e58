// Time of one stationary Stokes solve on a cut mesh, split into
//   cut       FluidDomain::update: narrow-band level set, classification, clipping, XFEM dofs;
//   assembly  the flow space (fluid quadrature, pattern) and the system: Stokes cells, CIP (Eq. 3.32)
//             on F^s, ghost penalty (Eq. 3.33) on F^g, Nitsche no-slip (Eq. 3.36) on the embedded
//             ball, strong inflow and walls, then the strong conditions;
//   solve     sparse LU (UMFPACK): symbolic analysis, factorisation, solve;
// on structured meshes of the unit box with a ball of radius 0.2 embedded: 2D from 10k to 400k
// triangles, 3D from 10k to 1M tetrahedra. The direct solver's fill grows like n^(4/3) and its
// memory beyond what is practical in 3D: the 3D solve stops at `largest_3d_solve` cells and the
// larger meshes report cut and assembly only, as do all meshes after a solve that fails (UMFPACK
// out of memory on a shared machine). Prints the table and the least-squares exponents
// of time against cells; asserts nothing.
// Sample run: ctest --test-dir build -L benchmark -R benchmark_cut_flow -V (or build/.../benchmark_cut_flow 3
// for the 3D table alone)
#include "core/errors.hpp"
#include "fem/direct_solver.hpp"
#include "fem/sparse_assembly.hpp"
#include "levelset/shapes.hpp"
#include "mesh/structured_mesh.hpp"
#include "physics/flow_assembler.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <string_view>
#include <vector>

namespace {

using namespace wmbp;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

/// Slope of the least-squares line through (log x, log y).
double exponent(const std::vector<double>& x, const std::vector<double>& y) {
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += std::log(x[i]) / double(x.size());
    my += std::log(y[i]) / double(y.size());
  }
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (std::log(x[i]) - mx) * (std::log(y[i]) - my);
    sxx += (std::log(x[i]) - mx) * (std::log(x[i]) - mx);
  }
  return sxy / sxx;
}

/// Cells beyond which the 3D direct solve is skipped: at 100k tetrahedra the LU already takes
/// about a minute and several GB, and both grow faster than the mesh.
constexpr mesh::Index largest_3d_solve = 110'000;

/// Stokes flow entering the box at x = 0 with u = e_x, walls y = 0, 1 (and z = 0, 1) no-slip,
/// do-nothing at x = 1, no-slip on the ball.
template <int dim>
physics::FlowProblem<dim> flow_past_ball() {
  physics::FlowProblem<dim> problem{.parameters = {.fluid = {.density = 1.0, .viscosity = 1.0}}, .convection = false};
  auto& conditions = problem.boundary_conditions;
  conditions.velocity = {{"left", [](const Point<dim>&) { return Vector<dim>::Unit(0).eval(); }}};
  for (const char* wall : {"bottom", "top", "front", "back"})
    if (dim == 3 || std::string_view(wall) == "bottom" || std::string_view(wall) == "top")
      conditions.velocity.push_back(physics::no_slip<dim>(wall));
  conditions.nitsche = {physics::weak_no_slip<dim>(std::string(physics::embedded_interface))};
  return problem;
}

template <int dim>
void report(const std::vector<int>& divisions_per_axis) {
  using Coords = fem::Cartesian<dim>;
  const physics::FlowProblem<dim> problem = flow_past_ball<dim>();
  Point<dim> centre = Point<dim>::Constant(0.5);
  centre[0] = 0.4;
  const levelset::Ball<dim> ball(centre, 0.2);
  std::vector<double> cells, cut_times, assembly_times, solved_cells, solve_times;
  std::optional<std::string> solver_failed;
  fmt::print("dim {}: Stokes past an embedded ball, P1-P1 CIP + ghost penalty + Nitsche\n", dim);
  fmt::print("{:>9} {:>7} {:>10} {:>11} {:>9} {:>13} {:>10}  {:>7}\n", "cells", "cut", "unknowns", "nonzeros", "cut [s]",
             "assembly [s]", "solve [s]", "ns/cell");
  for (const int n : divisions_per_axis) {
    std::array<int, dim> divisions;
    divisions.fill(n);
    const auto mesh = mesh::structured_simplex_mesh<dim>(Point<dim>::Zero(), Point<dim>::Ones(), divisions);

    auto start = Clock::now();
    cut::FluidDomain<dim> domain(mesh);
    domain.update(ball);
    const double cut_time = seconds_since(start);

    start = Clock::now();
    const physics::CutFlowAssembler<dim, Coords> assembler(domain, problem.parameters);
    physics::LinearSystem system =
        assembler.assemble(problem, Eigen::VectorXd::Zero(assembler.layout().n_dofs()));
    const physics::DirichletConstraints constraints = assembler.space().constraints(problem.boundary_conditions.velocity);
    fem::apply_dirichlet(system.matrix, system.rhs, constraints.dofs, constraints.values);
    const double assembly_time = seconds_since(start);

    std::string solve_column = "skipped";
    if (!solver_failed && (dim == 2 || mesh.n_cells() <= largest_3d_solve)) {
      start = Clock::now();
      try {
        fem::DirectSolver solver;
        solver.factorize(system.matrix);
        const Eigen::VectorXd solution = solver.solve(system.rhs);
        const double solve_time = seconds_since(start);
        solve_column = fmt::format("{:.2f}", solve_time);
        solved_cells.push_back(mesh.n_cells());
        solve_times.push_back(solve_time);
      } catch (const NumericalFailure& failure) {
        // UMFPACK out of memory: the larger meshes report cut and assembly only
        solve_column = "failed";
        solver_failed = failure.what();
      }
    }
    fmt::print("{:>9} {:>7} {:>10} {:>11} {:>9.3f} {:>13.3f} {:>10}  {:>7.0f}\n", mesh.n_cells(), domain.n_cut_cells(),
               assembler.layout().n_dofs(), system.matrix.nonZeros(), cut_time, assembly_time, solve_column,
               1e9 * (cut_time + assembly_time) / mesh.n_cells());
    std::fflush(stdout);
    cells.push_back(mesh.n_cells());
    cut_times.push_back(cut_time);
    assembly_times.push_back(assembly_time);
  }
  fmt::print("exponents of time against cells: cut {:.3f}, assembly {:.3f}", exponent(cells, cut_times),
             exponent(cells, assembly_times));
  if (solved_cells.size() >= 2) fmt::print(", solve {:.3f} (over {} meshes)", exponent(solved_cells, solve_times), solved_cells.size());
  if (solver_failed)
    fmt::print("\ndirect solve stopped at the first failure, larger meshes report cut and assembly only:\n  {}",
               *solver_failed);
  else if (solved_cells.size() < cells.size())
    fmt::print("\n3D direct solve stopped above {} cells: LU fill and memory grow too fast for a direct solver", largest_3d_solve);
  fmt::print("\n\n");
}

}  // namespace

/// Without arguments both tables; `benchmark_cut_flow 2` or `benchmark_cut_flow 3` only one.
int main(int argc, char** argv) {
  const std::string_view only = argc > 1 ? argv[1] : "";
  // 2D: 10k, 25k, 50k, 100k, 200k, 400k triangles; 3D: 10k, 30k, 100k, 300k, 1M tetrahedra
  if (only != "3") report<2>({71, 112, 158, 224, 316, 447});
  if (only != "2") report<3>({12, 17, 26, 37, 55});
}
