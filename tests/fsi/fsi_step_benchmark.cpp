// Benchmark of the monolithic FSI step (issue 5). Prints figures, asserts nothing on time.
//   2D: the thin-membrane channel of the thin-membrane-leak case on four meshes, one period each
//       (UMFPACK): wall time per step against the size of the system, and the share of its parts.
//   3D: an elastic block immersed in a pressurised box (the scene of the FSI unit test), three steps
//       with UMFPACK on the whole system and with GMRES + the block Gauss-Seidel preconditioner of
//       Eq. (3.61): time per step, GMRES iterations, and their ratio, in the same process.
#include "fsi/monolithic_fsi_solver.hpp"
#include "mesh/structured_mesh.hpp"
#include "verification/thin_membrane_leak_case.hpp"

#include <fmt/format.h>

#include <sys/resource.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

using namespace wmbp;

/// Peak resident memory of the process so far [MB].
double peak_memory_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

void benchmark_2d() {
  using namespace wmbp::verification;
  fmt::print("2D planar FSI step (UMFPACK), membrane channel, 20 steps per period, 1 period\n");
  fmt::print("  cells  unknowns  s/step   geometry  cutting  transfer  flow asm  coupling   solve\n");
  double previous_unknowns = 0.0, previous_time = 0.0;
  for (const int cells : {20, 40, 80, 160}) {
    const ThinMembraneRun run = run_thin_membrane(cells, 20, 1);
    const FsiStepShares& s = run.per_step;
    const double total = s.total();
    fmt::print("  {:5d}  {:8d}  {:6.3f}   {:6.1f}%  {:6.1f}%  {:6.1f}%  {:6.1f}%  {:6.1f}%  {:6.1f}%", run.cells, run.unknowns,
               total, 100 * s.geometry / total, 100 * s.cutting / total, 100 * s.transfer / total,
               100 * s.flow_assembly / total, 100 * s.coupling / total, 100 * s.solve / total);
    if (previous_unknowns > 0.0)
      fmt::print("   time ~ unknowns^{:.2f}", std::log(total / previous_time) / std::log(run.unknowns / previous_unknowns));
    fmt::print("   peak memory so far {:.0f} MB\n", peak_memory_mb());
    previous_unknowns = double(run.unknowns);
    previous_time = total;
  }
}

struct Run3d {
  long unknowns = 0;
  double seconds_per_step = 0.0, solve_per_step = 0.0;
  int gmres_iterations = 0;
};

Run3d block_3d(int cells, fsi::MonolithicSolver linear_solver) {
  using Coords = fem::Cartesian<3>;
  const auto background = mesh::structured_simplex_mesh<3>(Point<3>::Zero(), Point<3>::Ones(), {cells, cells, cells});
  const auto block_mesh = mesh::structured_simplex_mesh<3>(Point<3>::Constant(0.313), Point<3>::Constant(0.687), {2, 2, 2});
  const structure::ElasticStructure<3, Coords> block(
      block_mesh, structure::ElasticMaterial::from_young_poisson(1e6, 0.3, 1000.0), {});
  fsi::FsiProblem<3> problem;
  problem.flow.parameters = {.fluid = {.density = 1000.0, .viscosity = 1.0}};
  problem.flow.convection = false;
  problem.flow.boundary_conditions = [](double) {
    physics::FlowBoundaryConditions<3> conditions;
    for (const auto side : mesh::box_side_names)
      conditions.traction.push_back(physics::prescribed_pressure<3>(std::string(side), 1e4));
    return conditions;
  };
  fsi::MonolithicFsiSolver<3, Coords> solver(background, block, problem,
                                            {.time_step_s = 0.05, .solver = linear_solver});
  solver.initialise(0.0);
  Run3d run;
  constexpr int steps = 3;
  for (int n = 0; n < steps; ++n) {
    const fsi::FsiStepDiagnostics& step = solver.step();
    run.seconds_per_step += (step.flow.timings.total() + step.timings.geometry + step.timings.coupling +
                             step.timings.solve) / steps;
    run.solve_per_step += step.timings.solve / steps;
    run.gmres_iterations = std::max(run.gmres_iterations, step.gmres_iterations);
    run.unknowns = step.n_unknowns;
  }
  return run;
}

void benchmark_3d() {
  fmt::print("\n3D FSI step, block in a pressurised box, 3 steps: UMFPACK vs GMRES + block Gauss-Seidel (Eq. 3.61)\n");
  fmt::print("  cells^3  unknowns  direct s/step (solve)  GMRES s/step (solve)  GMRES its  solve ratio GMRES/direct  "
             "peak memory so far [MB]\n");
  for (const int cells : {8, 12, 16}) {
    const Run3d direct = block_3d(cells, fsi::MonolithicSolver::direct);
    const Run3d gmres = block_3d(cells, fsi::MonolithicSolver::gmres_block_gauss_seidel);
    fmt::print("  {:7d}  {:8d}  {:8.2f} ({:6.2f})      {:8.2f} ({:6.2f})     {:5d}      {:.2f}                  {:.0f}\n",
               cells, direct.unknowns, direct.seconds_per_step, direct.solve_per_step, gmres.seconds_per_step,
               gmres.solve_per_step, gmres.gmres_iterations, gmres.solve_per_step / direct.solve_per_step,
               peak_memory_mb());
  }
}

}  // namespace

int main() {
  benchmark_2d();
  benchmark_3d();
}
