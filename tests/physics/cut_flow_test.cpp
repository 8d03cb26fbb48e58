// The flow forms on cut meshes (CutFlowSpace), on every coordinate system:
//   - patch test: a linear solenoidal velocity with a linear pressure (body force grad p) is in the
//     discrete space and every term is consistent for it (CIP and ghost penalty vanish, Nitsche
//     holds the exact velocity on the embedded interface, strong and traction data on the fluid
//     parts of the box sides), so the solution is the interpolant to round-off, on cut and split
//     cells alike;
//   - ghost penalty (Eq. 3.33) and CIP (Eq. 3.32) assembled on a cut space vanish on linear fields
//     and are symmetric positive semi-definite;
//   - in axisymmetry every dof on the axis, each XFEM copy included, has u_r = 0;
//   - Navier-Stokes past an embedded cylinder: Picard and Newton reach the same solution, Newton
//     quadratically; the flow rates of the box sides cancel, the weak flux through the interface is
//     small; the Nitsche
//     force on the body equals minus the cell, CIP and ghost-penalty residual tested with
//     w_h = e_k on the cells that carry the interface (flow_functionals.hpp).
#include "fem/sparse_assembly.hpp"
#include "penalty_properties.hpp"
#include "levelset/booleans.hpp"
#include "levelset/shapes.hpp"
#include "mesh/structured_mesh.hpp"
#include "physics/flow_functionals.hpp"
#include "physics/stationary_flow_solver.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <memory>

namespace wmbp::physics {
namespace {

/// A linear flow: u = A x + b with trace A = 0 (div u = 0, in axisymmetry u = (c r, -2 c z)),
/// p = p0 + g . x, body force f = g, velocity gradient A.
template <int dim>
struct LinearFlow {
  fem::Gradient<dim> gradient;
  Vector<dim> offset;
  double pressure_level;
  Vector<dim> pressure_gradient;

  Vector<dim> velocity(const Point<dim>& x) const { return gradient * x + offset; }
  double pressure(const Point<dim>& x) const { return pressure_level + pressure_gradient.dot(x); }
  /// sigma n = mu (A + A^T) n - p n [Pa].
  Vector<dim> traction(const Point<dim>& x, const Vector<dim>& n, double viscosity) const {
    return viscosity * (gradient + gradient.transpose()) * n - pressure(x) * n;
  }
};

template <class Coords>
LinearFlow<Coords::dimension> linear_flow();

template <>
LinearFlow<2> linear_flow<fem::Cartesian<2>>() {
  fem::Gradient<2> A;
  A << 0.3, -0.7, 1.1, -0.3;
  return {A, Vector<2>(0.2, -0.1), 5.0, Vector<2>(-2.0, 3.0)};
}

template <>
LinearFlow<2> linear_flow<fem::Axisymmetric>() {
  // (u_r, u_z) = (c r, -2 c z + d): a stagnation flow, u_r = 0 on the axis
  fem::Gradient<2> A;
  A << 0.4, 0.0, 0.0, -0.8;
  return {A, Vector<2>(0.0, 0.3), 5.0, Vector<2>(0.0, 3.0)};
}

template <>
LinearFlow<3> linear_flow<fem::Cartesian<3>>() {
  fem::Gradient<3> A;
  A << 0.3, -0.7, 0.2, 1.1, -0.5, 0.4, -0.6, 0.9, 0.2;
  return {A, Vector<3>(0.2, -0.1, 0.05), 5.0, Vector<3>(-2.0, 3.0, 1.0)};
}

const FlowParameters parameters{.fluid = {.density = 1.0, .viscosity = 0.1}};

/// A box with a ball inside (off the axis in axisymmetry it is a torus) and a tilted half-space at
/// the top: two embedded bodies that cut cells in every way a structured mesh allows.
template <int dim>
levelset::LevelSetPtr<dim> two_bodies() {
  Point<dim> centre = Point<dim>::Constant(0.45);
  Vector<dim> normal = Vector<dim>::Zero();
  normal[0] = 0.15;
  normal[dim - 1] = -1.0;
  Point<dim> on_plane = Point<dim>::Constant(0.5);
  on_plane[dim - 1] = 0.83;
  return std::make_shared<levelset::Union<dim>>(std::vector<levelset::LevelSetPtr<dim>>{
      std::make_shared<levelset::Ball<dim>>(centre, 0.23), std::make_shared<levelset::HalfSpace<dim>>(on_plane, normal)});
}

/// The nodal interpolant of a flow on the XFEM dofs of a cut space.
template <int dim, class Coords, class Flow>
Eigen::VectorXd interpolant(const CutFlowSpace<dim, Coords>& space, const Flow& flow) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(space.layout().n_dofs());
  for (Index d = 0; d < space.domain().n_dofs(); ++d) {
    if (space.domain().is_hidden(d)) continue;
    const Point<dim>& at = space.domain().dof_point(d);
    for (int c = 0; c < dim; ++c) x[space.layout().global(c, d)] = flow.velocity(at)[c];
    x[space.layout().global(dim, d)] = flow.pressure(at);
  }
  return x;
}

template <class Coords>
class CutStokesPatch : public ::testing::Test {};
using CoordinateSystems = ::testing::Types<fem::Cartesian<2>, fem::Axisymmetric, fem::Cartesian<3>>;
TYPED_TEST_SUITE(CutStokesPatch, CoordinateSystems);

TYPED_TEST(CutStokesPatch, LinearFlowIsReproducedOnCutAndSplitCells) {
  constexpr int dim = TypeParam::dimension;
  std::array<int, dim> divisions;
  divisions.fill(dim == 2 ? 9 : 5);
  const auto mesh = mesh::structured_simplex_mesh<dim>(Point<dim>::Zero(), Point<dim>::Ones(), divisions);
  cut::FluidDomain<dim> domain(mesh);
  domain.update(*two_bodies<dim>());
  ASSERT_GT(domain.n_cut_cells(), 0);

  const LinearFlow<dim> flow = linear_flow<TypeParam>();
  const VectorField<dim> velocity = [flow](const Point<dim>& x) { return flow.velocity(x); };
  FlowProblem<dim> problem{.parameters = parameters, .convection = false};
  problem.body_force = [flow](const Point<dim>&) { return flow.pressure_gradient; };
  auto& conditions = problem.boundary_conditions;
  conditions.velocity = {{"bottom", velocity}};
  for (const std::string side : {"right", "top", "left", "front", "back"}) {
    if (dim == 2 && (side == "front" || side == "back")) continue;
    if (std::is_same_v<TypeParam, fem::Axisymmetric> && side == "left") continue;  // the axis
    conditions.traction.push_back({side, [flow](const Point<dim>& x, const Vector<dim>& n) {
                                     return flow.traction(x, n, parameters.fluid.viscosity);
                                   }});
  }
  conditions.nitsche = {{std::string(embedded_interface), velocity}};
  CutStationaryFlowSolver<dim, TypeParam> solver(domain, problem);
  solver.run();

  const Eigen::VectorXd exact = interpolant(solver.space(), flow);
  EXPECT_LT((solver.solution() - exact).template lpNorm<Eigen::Infinity>(), 1e-9 * exact.template lpNorm<Eigen::Infinity>());
}

template <class Coords>
class CutPenalties : public ::testing::Test {};
TYPED_TEST_SUITE(CutPenalties, CoordinateSystems);

using testing::expect_penalty_properties;

TYPED_TEST(CutPenalties, VanishOnLinearFieldsAndArePositiveSemiDefinite) {
  constexpr int dim = TypeParam::dimension;
  std::array<int, dim> divisions;
  divisions.fill(dim == 2 ? 5 : 3);
  const auto mesh = mesh::structured_simplex_mesh<dim>(Point<dim>::Zero(), Point<dim>::Ones(), divisions);
  cut::FluidDomain<dim> domain(mesh);
  domain.update(*two_bodies<dim>());
  const CutFlowAssembler<dim, TypeParam> assembler(domain, parameters);
  const Eigen::VectorXd linear = interpolant(assembler.space(), linear_flow<TypeParam>());

  auto ghost = assembler.zero_system();
  assembler.add_ghost_penalty(ghost);
  expect_penalty_properties(ghost.matrix, linear);

  // CIP with a stabilisation velocity of Re_F around 1, so that every weight is active.
  LinearFlow<dim> stabilisation = linear_flow<TypeParam>();
  stabilisation.gradient *= 2.0;
  auto cip = assembler.zero_system();
  assembler.add_interior_penalty(cip, interpolant(assembler.space(), stabilisation));
  expect_penalty_properties(cip.matrix, linear);
}

TEST(CutAxisymmetricFlow, EveryDofOnTheAxisHasNoRadialVelocity) {
  // A wall across the axis, thinner than a cell: the cells it crosses are split, and their axis
  // vertices get one copy per side.
  const auto mesh = mesh::structured_simplex_mesh<2>({0.0, 0.0}, {1.0, 1.0}, {6, 6});
  cut::FluidDomain<2> domain(mesh);
  domain.update(levelset::Box<2>({-1.0, 0.51}, {2.0, 0.54}));
  const CutFlowSpace<2, fem::Axisymmetric> space(domain);
  const DirichletConstraints constraints = space.constraints({});
  int copies_on_axis = 0;
  for (Index d = 0; d < domain.n_dofs(); ++d) {
    if (domain.is_hidden(d) || domain.dof_point(d)[0] != 0.0) continue;
    copies_on_axis += d >= mesh.n_vertices() ? 1 : 0;
    const Index radial = space.layout().global(fem::Axisymmetric::radial_component, d);
    const Index axial = space.layout().global(1, d);
    EXPECT_TRUE(std::ranges::binary_search(constraints.dofs, radial)) << "dof " << d;
    EXPECT_FALSE(std::ranges::binary_search(constraints.dofs, axial)) << "dof " << d;
  }
  EXPECT_GT(copies_on_axis, 0) << "the test needs XFEM copies on the axis";
}

/// A channel [0, 1.1] x [0, 0.41] with an embedded cylinder (DFG 2D-1 shape at Re = 20 on a coarse
/// mesh): parabolic inflow, no-slip walls, do-nothing outlet, Nitsche no-slip on the cylinder.
struct EmbeddedCylinder {
  mesh::SimplexMesh<2> mesh = mesh::structured_simplex_mesh<2>({0.0, 0.0}, {1.1, 0.41}, {55, 21});
  cut::FluidDomain<2> domain{mesh};
  FlowProblem<2> problem{.parameters = {.fluid = {.density = 1.0, .viscosity = 1e-3}}, .convection = true};

  EmbeddedCylinder() {
    domain.update(levelset::Ball<2>({0.2, 0.2}, 0.05));
    const VectorField<2> inflow = [](const Point<2>& x) {
      return Vector<2>(4.0 * 0.3 * x[1] * (0.41 - x[1]) / (0.41 * 0.41), 0.0);
    };
    problem.boundary_conditions.velocity = {{"left", inflow}, no_slip<2>("bottom"), no_slip<2>("top")};
    problem.boundary_conditions.nitsche = {weak_no_slip<2>(std::string(embedded_interface))};
  }
};

TEST(CutNavierStokes, PicardAndNewtonAgreeAndNewtonConvergesQuadratically) {
  const EmbeddedCylinder scene;
  CutStationaryFlowSolver<2, fem::Cartesian<2>> picard(scene.domain, scene.problem), newton(scene.domain, scene.problem);
  picard.run({.linearisation = Linearisation::picard, .max_iterations = 100});
  newton.run({.linearisation = Linearisation::newton});
  EXPECT_LE(newton.history().relative_updates.size(), 6u);
  EXPECT_GT(picard.history().relative_updates.size(), newton.history().relative_updates.size());
  EXPECT_LT((picard.solution() - newton.solution()).norm(), 1e-8 * newton.solution().norm());

  // q_h = 1 tests the discrete continuity equation: the box sides balance exactly, the Nitsche
  // term takes the weak flux through the interface out of it, as on Nitsche walls of fitted meshes.
  double net = 0.0;
  for (const char* side : {"left", "right", "bottom", "top"}) net += newton.flow_rate(side);
  const double outflow = newton.flow_rate("right");
  EXPECT_LT(std::abs(net), 1e-10 * outflow);
  EXPECT_LT(std::abs(newton.flow_rate(embedded_interface)), 1e-2 * outflow);
  EXPECT_GT(newton.boundary_force(embedded_interface)[0], 0.0);
}

TEST(CutStokes, NitscheForceIsMinusTheVolumeResidualOnTheInterfaceCells) {
  EmbeddedCylinder scene;
  scene.problem.convection = false;
  CutStationaryFlowSolver<2, fem::Cartesian<2>> solver(scene.domain, scene.problem);
  solver.run();
  const auto& space = solver.space();

  FlowProblem<2> without_interface = scene.problem;
  without_interface.boundary_conditions.nitsche.clear();
  const LinearSystem volume =
      solver.assembler().assemble(without_interface, Eigen::VectorXd::Zero(space.layout().n_dofs()));
  const Eigen::VectorXd residual = volume.matrix * solver.solution() - volume.rhs;
  std::vector<Index> interface_dofs;
  space.for_each_boundary_piece(embedded_interface, [&](const auto&, const auto&, const auto& rows) {
    // the rows of velocity component 0 are the scalar dofs themselves
    for (int i = 0; i <= 2; ++i) interface_dofs.push_back(rows[CellUnknowns<2>::index(0, i)]);
  });
  std::ranges::sort(interface_dofs);
  interface_dofs.erase(std::unique(interface_dofs.begin(), interface_dofs.end()), interface_dofs.end());

  const Vector<2> volume_force = reaction_force<2>(residual, space.layout(), interface_dofs);
  const Vector<2> nitsche = solver.boundary_force(embedded_interface);
  EXPECT_LT((volume_force - nitsche).norm(), 1e-9 * nitsche.norm());
}

}  // namespace
}  // namespace wmbp::physics
