// Exact properties of the flow kernels, on every coordinate system:
//   - rigid motions carry no viscous dissipation, linear solenoidal fields no divergence;
//   - CIP (Eq. 3.32) and ghost penalty (Eq. 3.33) vanish on globally linear fields and are
//     symmetric positive semi-definite;
//   - the Newton kernel is the exact derivative of the convection rho (u . grad) u + rho/2 (div u) u;
//   - the convection with the facet correction of Eq. (3.31) is skew: for fields that jump across a
//     facet, (C(w) v, v) equals the outer boundary flux rho/2 int (w . n) |v|^2.
#include "fem/affine_map.hpp"
#include "fem/sparse_assembly.hpp"
#include "penalty_properties.hpp"
#include "flow_test_support.hpp"
#include "physics/flow_facet_kernels.hpp"
#include "physics/vector_basis.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

namespace wmbp::physics {
namespace {

const FlowParameters parameters{.fluid = {.density = 1050.0, .viscosity = 3.5e-3}};

/// A small box mesh off the axis r = 0 (the properties are local), cells of size 1 cm.
template <int dim>
mesh::SimplexMesh<dim> small_box(int n) {
  Point<dim> lower = Point<dim>::Zero(), upper = Point<dim>::Constant(n * 0.01);
  lower[0] = 0.01;
  upper[0] += 0.01;
  std::array<int, dim> cells;
  cells.fill(n);
  return mesh::structured_simplex_mesh<dim>(lower, upper, cells);
}

/// The nodal coefficients of (u, p) on a cell.
template <int dim>
typename CellUnknowns<dim>::Vector cell_coefficients(const std::array<Point<dim>, dim + 1>& vertices,
                                                     const VectorField<dim>& u, const fem::ScalarField<dim>& p) {
  typename CellUnknowns<dim>::Vector local;
  for (int i = 0; i <= dim; ++i) {
    for (int c = 0; c < dim; ++c) local[CellUnknowns<dim>::index(c, i)] = u(vertices[i])[c];
    local[CellUnknowns<dim>::index(dim, i)] = p(vertices[i]);
  }
  return local;
}

/// The global flow vector of the nodal interpolant of (u, p).
template <int dim, fem::CoordinateSystem Coords>
Eigen::VectorXd global_coefficients(const FittedFlowAssembler<dim, Coords>& assembler, const VectorField<dim>& u,
                                    const fem::ScalarField<dim>& p) {
  Eigen::VectorXd x(assembler.layout().n_dofs());
  const auto coordinates = assembler.space().dofs().dof_coordinates();
  for (Index i = 0; i < assembler.space().dofs().n_dofs(); ++i) {
    for (int c = 0; c < dim; ++c) x[assembler.layout().global(c, i)] = u(coordinates[i])[c];
    x[assembler.layout().global(dim, i)] = p(coordinates[i]);
  }
  return x;
}

/// Rigid motions of each coordinate system: translations and rotations in the plane or space;
/// in axisymmetry only the axial translation (a radial one stretches the hoop direction).
template <class Coords>
std::vector<VectorField<Coords::dimension>> rigid_motions();
template <>
std::vector<VectorField<2>> rigid_motions<fem::Cartesian<2>>() {
  return {[](const Point<2>&) { return Vector<2>(1.0, 0.0); }, [](const Point<2>&) { return Vector<2>(0.0, 1.0); },
          [](const Point<2>& x) { return Vector<2>(-x[1], x[0]); }};
}
template <>
std::vector<VectorField<2>> rigid_motions<fem::Axisymmetric>() {
  return {[](const Point<2>&) { return Vector<2>(0.0, 1.0); }};
}
template <>
std::vector<VectorField<3>> rigid_motions<fem::Cartesian<3>>() {
  std::vector<VectorField<3>> motions;
  for (int k = 0; k < 3; ++k) {
    motions.push_back([k](const Point<3>&) { return Vector<3>(Vector<3>::Unit(k)); });
    motions.push_back([k](const Point<3>& x) { return Vector<3>(Vector<3>::Unit(k).cross(x)); });
  }
  return motions;
}

/// A linear solenoidal field of each coordinate system (axisymmetric: d(r u_r)/dr / r + du_z/dz = 0).
template <class Coords>
VectorField<Coords::dimension> linear_solenoidal_field();
template <>
VectorField<2> linear_solenoidal_field<fem::Cartesian<2>>() {
  return [](const Point<2>& x) { return Vector<2>(x[0] + 2.0 * x[1], -x[1]); };
}
template <>
VectorField<2> linear_solenoidal_field<fem::Axisymmetric>() {
  return [](const Point<2>& x) { return Vector<2>(x[0], -2.0 * x[1] + 0.3); };
}
template <>
VectorField<3> linear_solenoidal_field<fem::Cartesian<3>>() {
  return [](const Point<3>& x) { return Vector<3>(x[0] + x[2], x[1] - x[0], -2.0 * x[2]); };
}

template <class Coords>
class NavierStokesKernels : public ::testing::Test {};
using Geometries = ::testing::Types<fem::Cartesian<2>, fem::Axisymmetric, fem::Cartesian<3>>;
TYPED_TEST_SUITE(NavierStokesKernels, Geometries);

TYPED_TEST(NavierStokesKernels, RigidMotionsDoNotDissipateAndSolenoidalFieldsDoNotDiverge) {
  constexpr int dim = TypeParam::dimension;
  constexpr int n_velocity = dim * (dim + 1);
  const auto mesh = small_box<dim>(2);
  const fem::ScalarField<dim> no_pressure = [](const Point<dim>&) { return 0.0; };
  FlowCellValues<dim, TypeParam> values(3);
  for (Index cell = 0; cell < mesh.n_cells(); ++cell) {
    values.reinit(mesh, cell);
    const auto local = stokes_matrix(values, parameters.fluid);
    const auto viscous = local.template topLeftCorner<n_velocity, n_velocity>();
    EXPECT_LT((viscous - viscous.transpose()).norm(), 1e-14 * viscous.norm());
    for (const auto& motion : rigid_motions<TypeParam>()) {
      const Eigen::Matrix<double, n_velocity, 1> u =
          cell_coefficients<dim>(mesh.cell_points(cell), motion, no_pressure).template head<n_velocity>();
      EXPECT_LT((viscous * u).norm(), 1e-12 * viscous.norm() * u.norm());
    }
    const auto u = cell_coefficients<dim>(mesh.cell_points(cell), linear_solenoidal_field<TypeParam>(), no_pressure);
    EXPECT_LT((local.template bottomRows<dim + 1>() * u).norm(), 1e-12 * local.norm() * u.norm());
    // The coupling is skew: the pressure rows are minus the transpose of the pressure columns.
    const auto coupling = local.template bottomLeftCorner<dim + 1, n_velocity>();
    EXPECT_LT((coupling + local.template topRightCorner<n_velocity, dim + 1>().transpose()).norm(),
              1e-14 * coupling.norm());
    EXPECT_EQ((local.template bottomRightCorner<dim + 1, dim + 1>().norm()), 0.0);
  }
}

using testing::expect_penalty_properties;

TYPED_TEST(NavierStokesKernels, PenaltiesVanishOnLinearFieldsAndArePositiveSemiDefinite) {
  constexpr int dim = TypeParam::dimension;
  const auto mesh = small_box<dim>(dim == 2 ? 3 : 2);
  const FittedFlowAssembler<dim, TypeParam> assembler(mesh, parameters);
  const VectorField<dim> linear = [](const Point<dim>& x) { return Vector<dim>(Vector<dim>::Constant(0.2) + 3.0 * x); };
  const fem::ScalarField<dim> linear_pressure = [](const Point<dim>& x) { return 100.0 - 40.0 * x.sum(); };
  const Eigen::VectorXd x = global_coefficients(assembler, linear, linear_pressure);

  // A fitted mesh has no ghost-penalty facets: the kernel is assembled on every interior facet.
  auto ghost = assembler.zero_system();
  fem::MatrixAssembler ghost_assembler(ghost.matrix);
  assembler.space().for_each_facet(FluidFacetSet::interior_penalty, [&](const auto& values, const auto& rows) {
    const auto local = ghost_penalty_matrix(values, parameters);
    const auto [velocity, pressure] = velocity_and_pressure_rows<dim>(rows);
    ghost_assembler.add(velocity, local.topLeftCorner(velocity.size(), velocity.size()));
    EXPECT_EQ(local.bottomRightCorner(pressure.size(), pressure.size()).norm(), 0.0);
  });
  expect_penalty_properties(ghost.matrix, x);

  // CIP with a stabilisation velocity of Re_F around 1, so that every weight is active.
  const VectorField<dim> stabilisation = [](const Point<dim>& x) {
    return Vector<dim>(3e-4 * (Vector<dim>::Ones() + 10.0 * x));
  };
  auto cip = assembler.zero_system();
  assembler.add_interior_penalty(cip, global_coefficients(assembler, stabilisation, linear_pressure));
  expect_penalty_properties(cip.matrix, x);
}

TYPED_TEST(NavierStokesKernels, NewtonKernelIsTheDerivativeOfTheConvection) {
  constexpr int dim = TypeParam::dimension;
  using Unknowns = CellUnknowns<dim>;
  const auto mesh = small_box<dim>(1);
  FlowCellValues<dim, TypeParam> values(3);
  values.reinit(mesh, 0);
  const auto convection = [&](const typename Unknowns::Vector& u) -> typename Unknowns::Vector {
    return convection_system(values, parameters.fluid, u, Linearisation::picard).matrix * u;
  };
  const typename Unknowns::Vector u_star = Unknowns::Vector::Random(), step = Unknowns::Vector::Random();
  const auto newton = convection_system(values, parameters.fluid, u_star, Linearisation::newton);
  const typename Unknowns::Vector at_u_star = convection(u_star);
  EXPECT_LT((newton.matrix * u_star - newton.rhs - at_u_star).norm(), 1e-12 * at_u_star.norm());
  // The convection is quadratic, so the central difference is its exact derivative.
  const typename Unknowns::Vector derivative = 0.5 * (convection(u_star + step) - convection(u_star - step));
  EXPECT_LT((newton.matrix * step - derivative).norm(), 1e-12 * derivative.norm());
}

/// rho/2 int (w . n) |v|^2 over the facets of `cell` other than `inner_facet`, exactly.
template <int dim, class Coords>
double outer_flux_of_energy(const mesh::SimplexMesh<dim>& mesh, Index cell, Index inner_facet,
                            const typename CellUnknowns<dim>::Vector& w, const typename CellUnknowns<dim>::Vector& v) {
  const auto vertices = mesh.cell_points(cell);
  const fem::AffineMap<dim> map(vertices);
  FlowCellValues<dim, Coords> values(1);
  double flux = 0.0;
  for (int i = 0; i <= dim; ++i) {
    if (mesh.cell_facets(cell)[i] == inner_facet) continue;
    std::array<Point<dim>, dim> facet_vertices;
    for (int k = 0; k < dim; ++k) facet_vertices[k] = vertices[mesh::ReferenceSimplex<dim>::facets[i][k]];
    values.reinit(mesh, cell, fem::map_quadrature(fem::simplex_quadrature<dim - 1>(6), facet_vertices));
    for (int q = 0; q < values.n_points(); ++q) {
      const auto at = [&](const auto& local) {
        return velocity_at<dim, Coords>(local, values.values(q), values.gradients(q), values.point(q)).value;
      };
      flux += 0.5 * parameters.fluid.density * values.JxW(q) * at(w).dot(map.outward_normal(i)) * at(v).squaredNorm();
    }
  }
  return flux;
}

TYPED_TEST(NavierStokesKernels, ConvectionWithJumpCorrectionIsSkewForBrokenFields) {
  constexpr int dim = TypeParam::dimension;
  using Cell = CellUnknowns<dim>;
  using Joint = FacetUnknowns<dim>;
  const auto mesh = small_box<dim>(1);
  Index facet = 0;
  while (mesh.facet(facet).on_boundary()) ++facet;
  FlowFacetValues<dim, TypeParam> facet_values(6);
  facet_values.reinit(mesh, facet);
  FlowCellValues<dim, TypeParam> cell_values(6);

  std::array<typename Cell::Vector, 2> w{Cell::Vector::Random(), Cell::Vector::Random()};
  std::array<typename Cell::Vector, 2> v{Cell::Vector::Random(), Cell::Vector::Random()};
  typename Joint::Vector w_joint, v_joint;
  double cells = 0.0, outer_boundary = 0.0;
  for (int s = 0; s < 2; ++s) {
    const Index cell = facet_values.cell(s);
    cell_values.reinit(mesh, cell);
    cells += v[s].dot(convection_system(cell_values, parameters.fluid, w[s], Linearisation::picard).matrix * v[s]);
    outer_boundary += outer_flux_of_energy<dim, TypeParam>(mesh, cell, facet, w[s], v[s]);
    for (int c = 0; c < Joint::n_components; ++c)
      for (int i = 0; i <= dim; ++i) {
        w_joint[Joint::index(c, s * (dim + 1) + i)] = w[s][Cell::index(c, i)];
        v_joint[Joint::index(c, s * (dim + 1) + i)] = v[s][Cell::index(c, i)];
      }
  }
  const auto correction = convection_jump_matrix(facet_values, parameters.fluid, w_joint, 0.5);
  const double with_correction = cells + v_joint.dot(correction * v_joint);
  EXPECT_NEAR(with_correction, outer_boundary, 1e-12 * (std::abs(cells) + std::abs(outer_boundary)));
  EXPECT_GT(std::abs(cells - outer_boundary), 1e-6 * std::abs(outer_boundary)) << "the test needs a real jump";

  // For fields continuous across the facet the correction vanishes.
  const auto joint_dofs = facet_values.joint_dofs(FittedFlowSpace<dim, TypeParam>(mesh).dofs());
  const auto continuous = [&](const typename Joint::Vector& broken) {
    typename Joint::Vector joint = broken;
    for (int a = 0; a <= dim; ++a)
      for (int b = dim + 1; b < 2 * (dim + 1); ++b)
        if (joint_dofs[a] == joint_dofs[b])
          for (int c = 0; c < Joint::n_components; ++c) joint[Joint::index(c, b)] = joint[Joint::index(c, a)];
    return joint;
  };
  const auto continuous_correction = convection_jump_matrix(facet_values, parameters.fluid, continuous(w_joint), 0.5);
  EXPECT_LT((continuous_correction * continuous(v_joint)).norm(),
            1e-12 * continuous_correction.norm() * v_joint.norm());
}

}  // namespace
}  // namespace wmbp::physics
