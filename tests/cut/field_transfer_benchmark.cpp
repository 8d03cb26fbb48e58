// Time of one step of a moving body on a fixed mesh, for the unsteady flow solver's budget: re-cut
// (FluidDomain::update), plan the transfer (FieldTransfer::plan) and carry the velocity
// (FieldTransfer::carry, dim blocks), for a ball translating by 0.3 cell diameters per step on the
// unit box: 2D 100k triangles, 3D 197k tetrahedra (ctest label `benchmark`; prints figures,
// asserts nothing about time).
// Sample run: ctest --test-dir build -L benchmark -R CutTransferBenchmark -V
#include "transfer_test_support.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

namespace wmbp::cut::test {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

template <int dim>
void report(int n, int steps) {
  std::array<int, dim> divisions;
  divisions.fill(n);
  const auto mesh = mesh::structured_simplex_mesh<dim>(Point<dim>::Zero(), Point<dim>::Ones(), divisions);
  const Vector<dim> step_length = 0.3 * unit_box_cell_diameter<dim>(n) * Vector<dim>::Ones().normalized();
  auto ball_at_rest = std::make_shared<levelset::Ball<dim>>(Point<dim>::Constant(0.4), 0.3);
  levelset::MovingBody<dim> ball =
      translated<dim>(ball_at_rest, [=](double step) { return Vector<dim>(step * step_length); });
  FluidDomain<dim> previous(mesh), current(mesh);
  FieldTransfer<dim> transfer;
  current.update(ball);
  Eigen::VectorXd velocity = Eigen::VectorXd::Ones(dim * Eigen::Index(current.n_dofs()));
  double update_time = 0.0, plan_time = 0.0, carry_time = 0.0;
  TransferStatistics total;
  for (int step = 1; step <= steps; ++step) {
    std::swap(previous, current);
    ball.set_time(step);
    const auto start = Clock::now();
    current.update(ball);
    update_time += seconds_since(start);
    const auto planned = Clock::now();
    transfer.plan(previous, current);
    plan_time += seconds_since(planned);
    const auto carried = Clock::now();
    velocity = transfer.carry(velocity, dim);
    carry_time += seconds_since(carried);
    accumulate(total, transfer.statistics());
  }
  std::printf("dim %d, %d cells, %d cut, %d dofs: per step update %.1f ms, plan %.1f ms, carry %.2f ms "
              "(plan / update %.2f); per step kept %d, extended %d, extrapolated %d, dropped %d\n",
              dim, mesh.n_cells(), current.n_cut_cells(), current.n_dofs(), 1e3 * update_time / steps,
              1e3 * plan_time / steps, 1e3 * carry_time / steps, plan_time / update_time, total.kept / steps,
              total.extended / steps, total.extrapolated / steps, total.dropped / steps);
  EXPECT_EQ(total.extrapolated, 0);
}

TEST(CutTransferBenchmark, TranslatingBall2d) { report<2>(224, 10); }  // 100k triangles
TEST(CutTransferBenchmark, TranslatingBall3d) { report<3>(32, 5); }    // 197k tetrahedra

}  // namespace
}  // namespace wmbp::cut::test
