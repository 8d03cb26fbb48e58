// Mass and stiffness of the structure for planar, axisymmetric and 3D, P1 and P2: total mass,
// rigid motions in the kernel of K, the patch test (a homogeneous linear field is reproduced
// exactly from its boundary values) and the von Mises stress of that field.
#include "mesh/structured_mesh.hpp"
#include "structure/constrained_solver.hpp"
#include "structure/dirichlet_motion.hpp"
#include "structure/structure_matrices.hpp"
#include "structure/von_mises.hpp"
#include "support.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace wmbp::structure::testing {
namespace {

const ElasticMaterial material = ElasticMaterial::from_young_poisson(2.0e6, 0.45, 1100.0);

TEST(ElasticMaterial, LameParametersOfTheMembraneGiveTableValues) {
  const auto membrane = ElasticMaterial::membrane();
  EXPECT_NEAR(membrane.poisson(), 0.49, 5e-4);
  EXPECT_NEAR(membrane.young(), 168.7e6, 0.1e6);
  const auto back = ElasticMaterial::from_young_poisson(membrane.young(), membrane.poisson(), membrane.density);
  EXPECT_NEAR(back.lambda / membrane.lambda, 1.0, 1e-12);
  EXPECT_NEAR(back.mu / membrane.mu, 1.0, 1e-12);
}

/// Total mass of component 0: 1^T M_00 1 = rho |Omega| (axisymmetric: of the solid of revolution).
template <int dim, class Coords>
double component_mass(const mesh::SimplexMesh<dim>& mesh, int degree) {
  const fem::DofMap<dim> dofs(mesh, degree);
  const auto matrices = assemble_structure_matrices<dim, Coords>(dofs, material);
  const auto layout = displacement_layout(dofs);
  Eigen::VectorXd ones = Eigen::VectorXd::Zero(layout.n_dofs());
  ones.head(dofs.n_dofs()).setOnes();
  return ones.dot(matrices.mass * ones);
}

TEST(StructureMatrices, MassIsDensityTimesVolume) {
  const auto square = mesh::structured_simplex_mesh<2>({1.0, 0.0}, {3.0, 0.5}, {6, 3});
  const auto cube = mesh::structured_simplex_mesh<3>({0.0, 0.0, 0.0}, {2.0, 1.0, 0.5}, {4, 2, 2});
  for (const int degree : {1, 2}) {
    EXPECT_NEAR((component_mass<2, fem::Cartesian<2>>(square, degree)), material.density * 1.0, 1e-9);
    // ring of revolution r in [1, 3], z in [0, 0.5]: pi (3^2 - 1^2) 0.5
    EXPECT_NEAR((component_mass<2, fem::Axisymmetric>(square, degree)), material.density * std::numbers::pi * 4.0, 1e-8);
    EXPECT_NEAR((component_mass<3, fem::Cartesian<3>>(cube, degree)), material.density * 1.0, 1e-9);
  }
}

template <int dim, class Coords>
double rigid_motion_energy(const mesh::SimplexMesh<dim>& mesh, int degree,
                           const std::function<Vector<dim>(const Point<dim>&)>& motion) {
  const fem::DofMap<dim> dofs(mesh, degree);
  const auto matrices = assemble_structure_matrices<dim, Coords>(dofs, material);
  const Eigen::VectorXd u = interpolate_displacement(dofs, motion);
  return (matrices.stiffness * u).norm() / (matrices.stiffness.norm() * u.norm());
}

TEST(StructureMatrices, RigidMotionsAreStressFree) {
  const auto square = mesh::structured_simplex_mesh<2>({0.5, 0.0}, {1.5, 1.0}, {4, 4});
  const auto cube = mesh::unit_box_mesh<3>(2);
  for (const int degree : {1, 2}) {
    EXPECT_LT((rigid_motion_energy<2, fem::Cartesian<2>>(square, degree, [](const Point<2>& x) {
                return Vector<2>(0.3 - 0.2 * x[1], 0.7 + 0.2 * x[0]);
              })),
              1e-13);
    // in axisymmetry only the axial translation is rigid: u_r = const stretches the hoops
    EXPECT_LT((rigid_motion_energy<2, fem::Axisymmetric>(square, degree, [](const Point<2>&) { return Vector<2>(0.0, 1.0); })),
              1e-13);
    EXPECT_GT((rigid_motion_energy<2, fem::Axisymmetric>(square, degree, [](const Point<2>&) { return Vector<2>(1.0, 0.0); })),
              1e-3);
    EXPECT_LT((rigid_motion_energy<3, fem::Cartesian<3>>(cube, degree, [](const Point<3>& x) {
                const Vector<3> rotation(0.1, -0.3, 0.2), translation(1.0, 2.0, -1.0);
                return Vector<3>(translation + rotation.cross(x));
              })),
              1e-13);
  }
}

/// Imposes `field` on the whole boundary, solves K u = 0 and returns max |u_h - field| at the dofs
/// (relative), and checks the centroid von Mises stress against `von_mises_exact`.
template <int dim, class Coords>
double patch_test(const mesh::SimplexMesh<dim>& mesh, int degree, const std::function<Vector<dim>(const Point<dim>&)>& field,
                  double von_mises_exact) {
  const fem::DofMap<dim> dofs(mesh, degree);
  const auto matrices = assemble_structure_matrices<dim, Coords>(dofs, material);
  std::vector<PrescribedMotion<dim>> whole_boundary;
  for (int side = 0; side < 2 * dim; ++side) {
    PrescribedMotion<dim> motion{std::string(mesh::box_side_names[side]), {}, [&](const Point<dim>& x, double) { return field(x); }};
    motion.components.fill(true);
    whole_boundary.push_back(motion);
  }
  const DirichletMotion<dim> motion(dofs, whole_boundary);
  const ConstrainedSolver solver(matrices.stiffness, motion.dofs());
  const Eigen::VectorXd u = solver.solve(Eigen::VectorXd::Zero(matrices.stiffness.rows()), motion.values(0.0));
  const Eigen::VectorXd exact = interpolate_displacement(dofs, field);
  for (const double stress : cell_von_mises<dim, Coords>(dofs, material, u))
    EXPECT_NEAR(stress / von_mises_exact, 1.0, 1e-10);
  return (u - exact).lpNorm<Eigen::Infinity>() / exact.lpNorm<Eigen::Infinity>();
}

TEST(StructureMatrices, PatchTestAndVonMisesStress) {
  const double mu = material.mu;
  // planar: pure shear eps_xy = g / 2, plane strain: sigma_xy = mu g, von Mises sqrt(3) mu g
  const double g = 1e-3;
  const auto square = mesh::structured_triangle_mesh({0.0, 0.0}, {1.0, 1.0}, {3, 3}, mesh::TriangleSplit::crisscross);
  for (const int degree : {1, 2})
    EXPECT_LT((patch_test<2, fem::Cartesian<2>>(square, degree, [&](const Point<2>& x) { return Vector<2>(g * x[1], 0.0); },
                                               std::sqrt(3.0) * mu * g)),
              1e-10);
  // axisymmetric: u_r = a r, u_z = 0: eps_rr = eps_thth = a, sigma_rr = sigma_thth = 2 (lambda + mu) a,
  // sigma_zz = 2 lambda a; von Mises = |sigma_rr - sigma_zz| = 2 mu a
  const double a = 1e-3;
  const auto meridian = mesh::structured_simplex_mesh<2>({0.0, 0.0}, {1.0, 2.0}, {3, 4});
  for (const int degree : {1, 2})
    EXPECT_LT((patch_test<2, fem::Axisymmetric>(meridian, degree, [&](const Point<2>& x) { return Vector<2>(a * x[0], 0.0); },
                                               2.0 * mu * a)),
              1e-10);
  // 3D: uniaxial strain eps_xx = e: sigma_xx = (lambda + 2 mu) e, sigma_yy = sigma_zz = lambda e, von Mises 2 mu e
  const double e = 1e-3;
  const auto cube = mesh::unit_box_mesh<3>(2);
  for (const int degree : {1, 2})
    EXPECT_LT((patch_test<3, fem::Cartesian<3>>(cube, degree, [&](const Point<3>& x) { return Vector<3>(e * x[0], 0.0, 0.0); },
                                               2.0 * mu * e)),
              1e-10);
}

}  // namespace
}  // namespace wmbp::structure::testing
