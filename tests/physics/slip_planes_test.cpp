// Symmetry planes of the flow (weak_slip: u . n = 0 and zero tangential traction by Nitsche's
// method, thesis Eq. 3.8) on planes of any orientation: a channel rotated so that none of its
// sides is axis-aligned, the sides along the flow slip planes. Couette flow is linear, so P1
// holds it exactly and the slip terms must not disturb it; a flow spreading across the channel
// converges to the one that the strong condition u_y = 0 gives on the aligned channel.
#include "flow_test_support.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <iostream>

namespace wmbp::physics::testing {
namespace {

constexpr double length = 1.0, width = 0.5, height = 0.5;  // channel along x', slip sides y' = 0, width
constexpr double mu = 1.0;

/// A frame of the channel in the mesh: rotated by 20 degrees about z after 30 degrees about x, so
/// that every side's normal has two or three nonzero Cartesian components; or aligned.
Eigen::Matrix3d oblique() {
  return (Eigen::AngleAxisd(20.0 * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(30.0 * std::numbers::pi / 180.0, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}
const Eigen::Matrix3d aligned = Eigen::Matrix3d::Identity();

/// The box [0, length] x [0, width] x [0, height] with n x n/2 x n/2 cells, turned into `frame`.
mesh::SimplexMesh<3> channel(int n, const Eigen::Matrix3d& frame) {
  const auto box = mesh::structured_simplex_mesh<3>({0, 0, 0}, {length, width, height}, {n, n / 2, n / 2});
  mesh::MeshDescription<3> description{.vertices = {},
                                       .cells = {box.cells().begin(), box.cells().end()},
                                       .tagged_facets = {},
                                       .facet_tag_names = box.facet_tag_names(),
                                       .cell_regions = {},
                                       .region_names = {}};
  for (const Point<3>& x : box.vertices()) description.vertices.push_back(frame * x);
  for (const auto& [name, tag] : box.facet_tag_names().entries())
    for (const Index f : box.facets_with_tag(name)) description.tagged_facets.push_back({box.facet(f).vertices, tag});
  return mesh::SimplexMesh<3>(std::move(description));
}

/// The symmetry condition on the channel's sides "bottom" and "top" (y' = 0, width).
enum class SideCondition { weak_slip, strong_normal_component };

/// Stokes in the channel: `velocity` on the ends ("left", "right") and on the plates ("front"
/// z' = 0, "back" z' = height), the symmetry condition `sides` on the sides.
StationaryFlowSolver<3, fem::Cartesian<3>> solve_channel(const mesh::SimplexMesh<3>& mesh, const VectorField<3>& velocity,
                                                         SideCondition sides,
                                                         VectorField<3> body_force = {}) {
  FlowProblem<3> problem{.parameters = {.fluid = {.density = 1.0, .viscosity = mu}, .penalties = {}},
                         .boundary_conditions = {},
                         .body_force = std::move(body_force),
                         .convection = false};
  auto& conditions = problem.boundary_conditions;
  for (const char* side : {"bottom", "top"}) {
    if (sides == SideCondition::weak_slip) conditions.nitsche.push_back(weak_slip<3>(side));
    else conditions.velocity.push_back({side, velocity, {false, true, false}});
  }
  for (const char* end_or_plate : {"left", "right", "front", "back"}) conditions.velocity.push_back({end_or_plate, velocity});
  StationaryFlowSolver<3, fem::Cartesian<3>> solver(mesh, std::move(problem));
  solver.run();
  return solver;
}

/// The velocity at every vertex, in the channel's frame.
std::vector<Eigen::Vector3d> vertex_velocities(const StationaryFlowSolver<3, fem::Cartesian<3>>& solver,
                                               const Eigen::Matrix3d& frame) {
  const auto& layout = solver.space().layout();
  std::vector<Eigen::Vector3d> velocities(solver.space().mesh().n_vertices());
  for (std::size_t i = 0; i < velocities.size(); ++i) {
    Eigen::Vector3d u;
    for (int c = 0; c < 3; ++c) u[c] = solver.solution()[layout.global(c, Index(i))];
    velocities[i] = frame.transpose() * u;
  }
  return velocities;
}

/// The largest |u . n| over the sides' vertices.
double largest_normal_velocity(const StationaryFlowSolver<3, fem::Cartesian<3>>& solver, const Eigen::Matrix3d& frame) {
  const auto velocities = vertex_velocities(solver, frame);
  double largest = 0.0;
  for (const char* side : {"bottom", "top"})
    for (const Index i : solver.space().boundary_dofs(side)) {
      largest = std::max(largest, std::abs(velocities[i][1]));
    }
  return largest;
}

TEST(SlipPlanes, HoldObliqueCouetteFlowExactly) {
  constexpr double lid_speed = 0.3;
  const Eigen::Matrix3d frame = oblique();
  const ExactFlow<3> couette{
      .velocity = [&](const Point<3>& x) { return Vector<3>(lid_speed * frame.col(2).dot(x) / height * frame.col(0)); },
      .velocity_gradient = [&](const Point<3>&) { return fem::Gradient<3>(lid_speed / height * frame.col(0) * frame.col(2).transpose()); },
      .pressure = [](const Point<3>&) { return 0.0; }};
  const auto mesh = channel(8, frame);
  const auto solver = solve_channel(mesh, couette.velocity, SideCondition::weak_slip);
  const double error = velocity_l2_error(solver, couette) / (lid_speed * std::sqrt(length * width * height));
  const double normal = largest_normal_velocity(solver, frame) / lid_speed;
  std::cout << fmt::format("oblique Couette: relative L2 velocity error {:.2e}, largest |u.n| on the slip sides {:.2e}\n",
                           error, normal);
  EXPECT_LT(error, 1e-10);
  EXPECT_LT(normal, 1e-10);
}

/// Poiseuille flow through the ends and a body force that pushes across the channel,
/// f = F sin(pi y'/w) sin(pi x'/l) e_y', odd about both sides: the sides must stop the cross flow
/// as mirrors do. The weak slip on the oblique channel and the strong u_y = 0 on the aligned one
/// approximate the same flow, so their difference converges at the order of the velocity, 2 (the
/// largest nodal difference: 0.057, 0.023, 0.0050 and 0.0012 of the peak speed at 4, 8, 16 and 32
/// cells along, orders 1.3, 2.2, 2.1; 32 takes 15 s and is left out). With a do-nothing outlet
/// instead, the corner where a weak slip side meets the outlet converges at order 1 in this norm.
TEST(SlipPlanes, ObliqueWeakSlipConvergesToTheAlignedStrongSymmetryCondition) {
  constexpr double peak = 0.25, force = 20.0;
  const auto inflow = [](const Eigen::Matrix3d& frame) {
    return [frame](const Point<3>& x) {
      const double z = frame.col(2).dot(x);
      return Vector<3>(4.0 * peak * z * (height - z) / (height * height) * frame.col(0));
    };
  };
  const auto across = [](const Eigen::Matrix3d& frame) {
    return [frame](const Point<3>& x) {
      const Eigen::Vector3d local = frame.transpose() * x;
      return Vector<3>(force * std::sin(std::numbers::pi * local[1] / width) *
                       std::sin(std::numbers::pi * local[0] / length) * frame.col(1));
    };
  };
  std::vector<double> sizes, differences;
  for (const int n : {4, 8, 16}) {
    const auto oblique_mesh = channel(n, oblique()), aligned_mesh = channel(n, aligned);
    const auto weak = solve_channel(oblique_mesh, inflow(oblique()), SideCondition::weak_slip, across(oblique()));
    const auto strong =
        solve_channel(aligned_mesh, inflow(aligned), SideCondition::strong_normal_component, across(aligned));
    const auto u_weak = vertex_velocities(weak, oblique()), u_strong = vertex_velocities(strong, aligned);
    double difference = 0.0, cross_flow = 0.0;
    for (std::size_t i = 0; i < u_weak.size(); ++i) {
      difference = std::max(difference, (u_weak[i] - u_strong[i]).norm() / peak);
      cross_flow = std::max(cross_flow, std::abs(u_strong[i][1]) / peak);
    }
    sizes.push_back(length / n);
    differences.push_back(difference);
    std::cout << fmt::format("{:2d} cells along: largest cross flow {:.3f} of the peak speed, weak - strong {:.3e}, "
                             "largest |u.n| on the oblique sides {:.2e}\n",
                             n, cross_flow, difference, largest_normal_velocity(weak, oblique()) / peak);
    EXPECT_GT(cross_flow, 0.01);  // the sides hold a flow that would leave through them
  }
  const auto orders = observed_orders(sizes, differences);
  std::cout << fmt::format("orders {:.2f}, {:.2f}\n", orders[0], orders[1]);
  EXPECT_GT(orders.back(), 1.7);
}

}  // namespace
}  // namespace wmbp::physics::testing
