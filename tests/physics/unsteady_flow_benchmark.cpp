// Time per step of the unsteady solver with a moving body versus the number of flow unknowns, and
// the share of the step spent cutting (moving the body, FluidDomain::update), changing the dof map
// (FieldTransfer plan and carry, new flow space and pattern), assembling and solving (UMFPACK). The
// scene is the piston of piston-axisym (an embedded piston face oscillating by 0.5 mm at 50 Hz in a
// tube with an open end, BDF2, semi-implicit convection, backflow-stabilised outlet) in the meridian
// plane, and its 3D version in a square duct. ctest label `benchmark`: prints the table, asserts
// only that the mass balance closed.
// Sample run: ctest --test-dir build -L benchmark -R UnsteadyFlowBenchmark -V
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>

#include "levelset/motion_laws.hpp"
#include "levelset/shapes.hpp"
#include "mesh/structured_mesh.hpp"
#include "physics/unsteady_flow_solver.hpp"

namespace wmbp::physics {
namespace {

constexpr double width = 8e-3;    // tube diameter or duct width [m]
constexpr double length = 16e-3;  // [m]
constexpr double frequency = 50.0;
constexpr int steps_per_period = 100;
constexpr int measured_steps = 10;

/// A piston face at z = length / 4 + 0.5 mm sin(2 pi f t) along the last axis.
template <int dim>
std::shared_ptr<levelset::MovingBody<dim>> piston() {
  Point<dim> face = Point<dim>::Zero();
  face[dim - 1] = 0.26 * length;
  return std::make_shared<levelset::MovingBody<dim>>(
      std::make_shared<levelset::HalfSpace<dim>>(face, Vector<dim>::Unit(dim - 1)),
      levelset::axial_stroke_motion<dim>(1e-3, frequency));
}

template <int dim, class Coords>
void run(const mesh::SimplexMesh<dim>& background, std::vector<VelocityCondition<dim>> walls, const char* outlet) {
  auto body = piston<dim>();
  UnsteadyFlowProblem<dim> problem{.parameters = {}};
  problem.boundary_conditions = [&](double) {
    FlowBoundaryConditions<dim> conditions;
    conditions.velocity = walls;
    conditions.nitsche = {moving_wall<dim>(*body)};
    return conditions;
  };
  problem.backflow_stabilised = {outlet};
  CutUnsteadyFlowSolver<dim, Coords> solver(background, {body, [&](double t) { body->set_time(t); }}, problem);
  solver.initialise(0.0);
  const double dt = 1.0 / (frequency * steps_per_period);
  solver.step(dt);  // the first step is BDF1 and analyses the pattern
  StepTimings sum;
  double max_residual = 0.0, max_rate = 0.0;
  for (int k = 0; k < measured_steps; ++k) {
    const StepDiagnostics& step = solver.step(dt);
    sum.cutting += step.timings.cutting;
    sum.transfer += step.timings.transfer;
    sum.assembly += step.timings.assembly;
    sum.solve += step.timings.solve;
    max_residual = std::max(max_residual, std::abs(step.net_outflow));
    max_rate = std::max(max_rate, std::abs(solver.flow_rate(outlet)));
  }
  const double total = sum.total();
  std::printf("%8lld  %8lld  %10.4f   %5.1f %%   %5.1f %%   %5.1f %%   %5.1f %%\n",
              static_cast<long long>(background.n_cells()), static_cast<long long>(solver.space().layout().n_dofs()),
              total / measured_steps, 100 * sum.cutting / total, 100 * sum.transfer / total, 100 * sum.assembly / total,
              100 * sum.solve / total);
  EXPECT_LT(max_residual, 1e-9 * max_rate);
}

void print_header(const char* title) {
  std::printf("\n%s\n   cells  unknowns  s per step   cutting  dof map   assembly  solve\n", title);
}

TEST(UnsteadyFlowBenchmark, PistonAxisymmetric) {
  print_header("piston, axisymmetric (r, z), BDF2 semi-implicit");
  for (const int n : {8, 16, 32}) {
    const auto background = mesh::structured_simplex_mesh<2>({0.0, 0.0}, {0.5 * width, length}, {n, 8 * n});
    run<2, fem::Axisymmetric>(background, {no_slip<2>("right")}, "top");
  }
}

TEST(UnsteadyFlowBenchmark, PistonInASquareDuct3D) {
  print_header("piston, 3D square duct, BDF2 semi-implicit");
  for (const int n : {4, 6, 8}) {
    const auto background = mesh::structured_simplex_mesh<3>({0.0, 0.0, 0.0}, {width, width, length}, {n, n, 2 * n});
    run<3, fem::Cartesian<3>>(
        background, {no_slip<3>("left"), no_slip<3>("right"), no_slip<3>("bottom"), no_slip<3>("top")}, "back");
  }
}

}  // namespace
}  // namespace wmbp::physics
