// Exact properties of the unsteady solver on cut meshes with moving bodies (unsteady_flow_solver.hpp):
//   - a flow that is uniform in space and linear in time, u = U0 + U1 t with p = -rho U1 . x, is
//     in the discrete space and in the range of both BDF schemes, of the extrapolated and the
//     implicit convection, of the transfer between dof maps (kept, extended) and of the Nitsche
//     data of a body that moves with the fluid: every step must reproduce it to round-off, in 2D,
//     axisymmetry and 3D, while the body is re-cut every step and dofs appear and disappear;
//   - the mass balance of each step closes to round-off (discrete continuity with q_h = 1), and the
//     force on the body is the exact rho U1 |body| (the Nitsche flux of the linear pressure);
//   - the force on a body moving through the mesh (the Nitsche flux, flow_functionals.hpp) is the
//     reaction of the step: minus the residual of the system the step solved, without the Nitsche
//     terms and with its time derivative, convection and backflow term, tested with e_k on the
//     dofs of the interface cells, at every step while cells are covered and uncovered;
//   - a solver restored from the level() of another after 3 steps (bodies placed and the domain
//     cut again at the saved time) goes on exactly as the one that never stopped: the same solution
//     after 3 more steps, BDF2 history included, to round-off;
//   - the directional do-nothing backflow term enters a pressure boundary with the sign and size of
//     -beta rho/2 (u . n)_- u: uniform inflow through it with the traction that balances the term
//     is reproduced exactly (and the exactness test above has it on an outflow, where it vanishes).
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <numbers>
#include <type_traits>
#include <vector>

#include "levelset/motion_laws.hpp"
#include "levelset/shapes.hpp"
#include "mesh/structured_mesh.hpp"
#include "physics/flow_functionals.hpp"
#include "physics/unsteady_flow_solver.hpp"

namespace wmbp::physics {
namespace {

const FluidProperties fluid{.density = 1000.0, .viscosity = 1e-3};

/// u = U0 + U1 t, p = -rho U1 . x (then rho d_t u = -grad p and the viscous and convective terms
/// vanish).
template <int dim>
struct LinearInTime {
  Vector<dim> u0, u1;
  Vector<dim> velocity(double t) const { return u0 + u1 * t; }
  double pressure(const Point<dim>& x) const { return -fluid.density * u1.dot(x); }
};

template <class Coords>
struct Scene;

template <>
struct Scene<fem::Cartesian<2>> {
  static constexpr int dim = 2;
  static mesh::SimplexMesh<2> mesh() { return mesh::structured_simplex_mesh<2>({0.0, 0.0}, {1.0, 1.0}, {12, 12}); }
  static std::shared_ptr<levelset::LevelSet<2>> body() {
    return std::make_shared<levelset::Ball<2>>(Point<2>(0.45, 0.5), 0.18);
  }
  static LinearInTime<2> flow() { return {{0.4, -0.2}, {-0.5, 0.3}}; }
  static std::vector<std::string> strong_sides() { return {"left", "bottom", "top"}; }
  static std::string pressure_side() { return "right"; }
  static constexpr int steps = 8;
  static constexpr double time_step = 0.05;
  static constexpr bool all_variants = true;
  static constexpr double box_volume = 1.0;
};

template <>
struct Scene<fem::Axisymmetric> {
  static constexpr int dim = 2;
  static mesh::SimplexMesh<2> mesh() { return mesh::structured_simplex_mesh<2>({0.0, 0.0}, {1.0, 1.0}, {12, 12}); }
  /// A sphere on the axis; a uniform flow in axisymmetry is axial.
  static std::shared_ptr<levelset::LevelSet<2>> body() {
    return std::make_shared<levelset::Ball<2>>(Point<2>(0.0, 0.45), 0.2);
  }
  static LinearInTime<2> flow() { return {{0.0, 0.4}, {0.0, -0.5}}; }
  static std::vector<std::string> strong_sides() { return {"right", "bottom"}; }
  static std::string pressure_side() { return "top"; }
  static constexpr int steps = 8;
  static constexpr double time_step = 0.05;
  static constexpr bool all_variants = true;
  static constexpr double box_volume = std::numbers::pi;  // the unit square revolved about r = 0
};

template <>
struct Scene<fem::Cartesian<3>> {
  static constexpr int dim = 3;
  static mesh::SimplexMesh<3> mesh() {
    return mesh::structured_simplex_mesh<3>({0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, {4, 4, 4});
  }
  static std::shared_ptr<levelset::LevelSet<3>> body() {
    return std::make_shared<levelset::Ball<3>>(Point<3>(0.46, 0.5, 0.52), 0.36);
  }
  static LinearInTime<3> flow() { return {{0.4, -0.2, 0.1}, {-0.5, 0.3, 0.2}}; }
  static std::vector<std::string> strong_sides() { return {"left", "bottom", "top", "front", "back"}; }
  static std::string pressure_side() { return "right"; }
  static constexpr int steps = 3;
  static constexpr double time_step = 0.12;
  /// 3D costs: BDF2 with extrapolated convection only (the schemes are the same code as in 2D).
  static constexpr bool all_variants = false;
  static constexpr double box_volume = 1.0;
};

struct Variant {
  TimeScheme scheme;
  ConvectionStep convection;
};

template <class Coords>
class UnsteadyFlowExactness : public ::testing::Test {};

using Geometries = ::testing::Types<fem::Cartesian<2>, fem::Axisymmetric, fem::Cartesian<3>>;
TYPED_TEST_SUITE(UnsteadyFlowExactness, Geometries);

TYPED_TEST(UnsteadyFlowExactness, LinearInTimeUniformFlowAroundABodyMovingWithIt) {
  using S = Scene<TypeParam>;
  constexpr int dim = S::dim;
  const auto background = S::mesh();
  const LinearInTime<dim> flow = S::flow();
  // the body moves with the fluid: x = x0 + U0 t + U1 t^2 / 2, so its wall data is u itself
  auto body = std::make_shared<levelset::MovingBody<dim>>(
      S::body(),
      levelset::translation_motion<dim>([flow](double t) { return (flow.u0 * t + 0.5 * flow.u1 * t * t).eval(); },
                                        [flow](double t) { return flow.velocity(t); }));
  UnsteadyFlowProblem<dim> problem{.parameters = {.fluid = fluid}};
  problem.boundary_conditions = [&](double t) {
    FlowBoundaryConditions<dim> conditions;
    for (const std::string& side : S::strong_sides())
      conditions.velocity.push_back({side, [&flow, t](const Point<dim>&) { return flow.velocity(t); }});
    conditions.traction.push_back({S::pressure_side(), [&flow](const Point<dim>& x, const Vector<dim>& n) {
                                     return (-flow.pressure(x) * n).eval();
                                   }});
    conditions.nitsche.push_back(moving_wall<dim>(*body));
    return conditions;
  };
  problem.backflow_stabilised = {S::pressure_side()};  // the fluid leaves there: no effect

  std::vector<Variant> variants = {{TimeScheme::bdf2, ConvectionStep::semi_implicit}};
  if (S::all_variants)
    variants.insert(variants.end(),
                    {{TimeScheme::bdf1, ConvectionStep::semi_implicit},
                     {TimeScheme::bdf2, ConvectionStep::implicit},
                     {TimeScheme::bdf2, ConvectionStep::implicit_modified}});
  for (const Variant variant : variants) {
    CutUnsteadyFlowSolver<dim, TypeParam> solver(background, {body, [&](double t) { body->set_time(t); }}, problem,
                                                 {.scheme = variant.scheme, .convection = variant.convection});
    solver.initialise(0.0, [&](const Point<dim>&) { return flow.velocity(0.0); });
    Index extended = 0;
    for (int k = 0; k < S::steps; ++k) {
      const StepDiagnostics& step = solver.step(S::time_step);
      extended += step.transfer.extended + step.transfer.extrapolated;
      EXPECT_NEAR(step.net_outflow, 0.0, 1e-12) << "step " << k;
      if (variant.scheme == TimeScheme::bdf2 && k > 0) {
        EXPECT_EQ(step.scheme, TimeScheme::bdf2);
      }
    }
    EXPECT_GT(extended, 0) << "the body uncovered no dofs: the extension was not exercised";

    const cut::FluidDomain<dim>& domain = solver.domain();
    const fem::BlockLayout& layout = solver.space().layout();
    const Vector<dim> expected = flow.velocity(solver.time());
    double velocity_error = 0.0, pressure_error = 0.0;
    for (Index d = 0; d < domain.n_dofs(); ++d) {
      if (domain.is_hidden(d)) continue;
      for (int c = 0; c < dim; ++c)
        velocity_error = std::max(velocity_error, std::abs(solver.solution()[layout.global(c, d)] - expected[c]));
      pressure_error = std::max(
          pressure_error, std::abs(solver.solution()[layout.global(dim, d)] - flow.pressure(domain.dof_point(d))));
    }
    EXPECT_LT(velocity_error, 1e-9) << "scheme " << int(variant.scheme) << ", convection " << int(variant.convection);
    EXPECT_LT(pressure_error, 1e-7 * fluid.density * flow.u1.norm());
    // the force of the fluid on the body: with sigma = -p I, int p n over the body's surface, which
    // the divergence theorem makes -int_body grad p = rho U1 |body|
    // (in axisymmetry only the axial component is a force: the radial one is no resultant)
    const Vector<dim> force = solver.boundary_force(embedded_interface);
    const Vector<dim> expected_force = fluid.density * flow.u1 * (S::box_volume - solver.fluid_volume());
    const int first = std::is_same_v<TypeParam, fem::Axisymmetric> ? dim - 1 : 0;
    EXPECT_LT((force - expected_force).tail(dim - first).norm(), 1e-8 * expected_force.norm());
    if (variant.convection == ConvectionStep::implicit) {
      EXPECT_LE(solver.last_step().nonlinear_iterations, 3);
    }
  }
}

TEST(UnsteadyFlowForce, NitscheFluxIsTheReactionOfTheStepOnTheInterfaceCells) {
  // a disc carried at 1 m/s through fluid at rest in a closed channel with one do-nothing end,
  // 0.4 h per step (Re = 20): cells are covered and uncovered every few steps
  const auto background = mesh::structured_simplex_mesh<2>({0.0, 0.0}, {1.0, 0.5}, {24, 12});
  const FluidProperties slow{.density = 1.0, .viscosity = 5e-3};
  const double h = 1.0 / 24.0, dt = 0.4 * h;
  auto disc = std::make_shared<levelset::MovingBody<2>>(
      std::make_shared<levelset::Ball<2>>(Point<2>(0.3, 0.26), 0.05),
      levelset::translation_motion<2>([](double t) { return Vector<2>(t, 0.0); },
                                      [](double) { return Vector<2>(1.0, 0.0); }));
  UnsteadyFlowProblem<2> problem{.parameters = {.fluid = slow}};
  problem.boundary_conditions = [&](double) {
    FlowBoundaryConditions<2> conditions;
    conditions.velocity = {no_slip<2>("bottom"), no_slip<2>("top"), no_slip<2>("right")};
    conditions.nitsche = {moving_wall<2>(*disc)};
    return conditions;
  };
  problem.backflow_stabilised = {"left"};
  CutUnsteadyFlowSolver<2, fem::Cartesian<2>> solver(background, {disc, [&](double t) { disc->set_time(t); }},
                                                     problem);
  solver.initialise(0.0);
  Index covered_or_uncovered = 0;
  for (int k = 0; k < 12; ++k) {
    const StepDiagnostics& step = solver.step(dt);
    covered_or_uncovered += step.transfer.dropped + step.transfer.extended + step.transfer.extrapolated;
    // the system of the step, before strong conditions, without the interface's Nitsche terms
    FlowProblem<2> volume_terms{.parameters = problem.parameters, .convection = problem.convection};
    volume_terms.boundary_conditions = problem.boundary_conditions(solver.time());
    volume_terms.boundary_conditions.nitsche.clear();
    const LinearSystem system = solver.step_system(volume_terms);
    const Eigen::VectorXd residual = system.matrix * solver.solution() - system.rhs;
    std::vector<Index> interface_cell_dofs;
    solver.space().for_each_boundary_piece(embedded_interface, [&](const auto&, const auto&, const auto& rows) {
      for (int i = 0; i <= 2; ++i) interface_cell_dofs.push_back(rows[CellUnknowns<2>::index(0, i)]);
    });
    std::ranges::sort(interface_cell_dofs);
    interface_cell_dofs.erase(std::unique(interface_cell_dofs.begin(), interface_cell_dofs.end()),
                              interface_cell_dofs.end());
    const Vector<2> reaction = reaction_force<2>(residual, solver.space().layout(), interface_cell_dofs);
    const Vector<2> nitsche = solver.boundary_force(embedded_interface);
    EXPECT_LT((reaction - nitsche).norm(), 1e-10 * nitsche.norm()) << "step " << k;
  }
  EXPECT_GT(covered_or_uncovered, 0) << "no cell was covered or uncovered";
}

TEST(UnsteadyFlowRestore, ARestoredSolverGoesOnAsTheOneThatNeverStopped) {
  // the disc of the test above, BDF2: a restored level must carry u^n, u^{n-1} and the dofs of its cut
  const auto background = mesh::structured_simplex_mesh<2>({0.0, 0.0}, {1.0, 0.5}, {24, 12});
  const double dt = 0.4 / 24.0;
  struct Scene {
    std::shared_ptr<levelset::MovingBody<2>> disc = std::make_shared<levelset::MovingBody<2>>(
        std::make_shared<levelset::Ball<2>>(Point<2>(0.3, 0.26), 0.05),
        levelset::translation_motion<2>([](double t) { return Vector<2>(t, 0.0); },
                                        [](double) { return Vector<2>(1.0, 0.0); }));
    UnsteadyFlowProblem<2> problem() const {
      UnsteadyFlowProblem<2> p{.parameters = {.fluid = {.density = 1.0, .viscosity = 5e-3}}};
      p.boundary_conditions = [body = disc](double) {
        FlowBoundaryConditions<2> conditions;
        conditions.velocity = {no_slip<2>("bottom"), no_slip<2>("top"), no_slip<2>("right")};
        conditions.nitsche = {moving_wall<2>(*body)};
        return conditions;
      };
      p.backflow_stabilised = {"left"};
      return p;
    }
    MovingBodies<2> bodies() const { return {disc, [body = disc](double t) { body->set_time(t); }}; }
  };
  const Scene through, stopped, resumed;
  CutUnsteadyFlowSolver<2, fem::Cartesian<2>> uninterrupted(background, through.bodies(), through.problem());
  CutUnsteadyFlowSolver<2, fem::Cartesian<2>> first_half(background, stopped.bodies(), stopped.problem());
  CutUnsteadyFlowSolver<2, fem::Cartesian<2>> second_half(background, resumed.bodies(), resumed.problem());
  uninterrupted.initialise(0.0);
  first_half.initialise(0.0);
  for (int k = 0; k < 3; ++k) {
    uninterrupted.step(dt);
    first_half.step(dt);
  }
  second_half.restore(first_half.level());
  EXPECT_DOUBLE_EQ(second_half.time(), 3 * dt);
  ASSERT_EQ(second_half.solution().size(), first_half.solution().size());
  const Vector<2> force = first_half.boundary_force("top");  // the reaction: history and u* of the level
  EXPECT_LT((second_half.boundary_force("top") - force).norm(), 1e-12 * force.norm());
  Index covered_or_uncovered = 0;
  for (int k = 0; k < 3; ++k) {
    uninterrupted.step(dt);
    const StepDiagnostics& step = second_half.step(dt);
    EXPECT_EQ(step.scheme, TimeScheme::bdf2) << "the restored level lost u^{n-1}";
    covered_or_uncovered += step.transfer.dropped + step.transfer.extended + step.transfer.extrapolated;
  }
  EXPECT_GT(covered_or_uncovered, 0) << "the dof map did not change after the restore";
  ASSERT_EQ(second_half.solution().size(), uninterrupted.solution().size());
  EXPECT_LT((second_half.solution() - uninterrupted.solution()).norm(), 1e-12 * uninterrupted.solution().norm());
  EXPECT_NEAR(second_half.flow_rate("left"), uninterrupted.flow_rate("left"), 1e-12 * std::abs(uninterrupted.flow_rate("left")));

  // a level that does not fit the cut at its time is refused
  FlowLevel wrong = first_half.level();
  wrong.solution.conservativeResize(wrong.solution.size() - 1);
  EXPECT_THROW(second_half.restore(wrong), std::invalid_argument);
}

TEST(BackflowStabilisation, UniformInflowWithTheBalancingTractionIsExact) {
  // u = U enters through "right" (U . n = -0.3), p = 0: sigma n = 0, so the traction that balances
  // the backflow term -beta rho/2 (U . n) U is t = -beta rho/2 (U . n)_- U.
  const auto background = mesh::structured_simplex_mesh<2>({0.0, 0.0}, {1.0, 1.0}, {10, 10});
  const Vector<2> U(-0.3, 0.1);
  const double beta = 1.0;
  auto fixed = std::make_shared<levelset::Ball<2>>(Point<2>(0.5, 0.5), 0.17);
  UnsteadyFlowProblem<2> problem{.parameters = {.fluid = fluid}};
  problem.boundary_conditions = [&](double) {
    FlowBoundaryConditions<2> conditions;
    for (const char* side : {"left", "bottom", "top"})
      conditions.velocity.push_back({side, [&](const Point<2>&) { return U; }});
    conditions.traction.push_back({"right", [&](const Point<2>&, const Vector<2>& n) {
                                     return (-0.5 * beta * fluid.density * std::min(U.dot(n), 0.0) * U).eval();
                                   }});
    conditions.nitsche.push_back({std::string(embedded_interface), [&](const Point<2>&) { return U; }});
    return conditions;
  };
  problem.backflow_stabilised = {"right"};
  problem.backflow_coefficient = beta;
  CutUnsteadyFlowSolver<2, fem::Cartesian<2>> solver(background, {fixed, {}}, problem);
  solver.initialise(0.0, [&](const Point<2>&) { return U; });
  for (int k = 0; k < 3; ++k) solver.step(0.1);
  double error = 0.0;
  for (Index d = 0; d < solver.domain().n_dofs(); ++d)
    if (!solver.domain().is_hidden(d))
      for (int c = 0; c < 2; ++c)
        error = std::max(error, std::abs(solver.solution()[solver.space().layout().global(c, d)] - U[c]));
  EXPECT_LT(error, 1e-10);
  EXPECT_NEAR(solver.flow_rate("right"), U.dot(Vector<2>(1.0, 0.0)), 1e-12);
}

}  // namespace
}  // namespace wmbp::physics
