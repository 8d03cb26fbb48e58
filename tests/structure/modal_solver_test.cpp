// The modal solver: subspace iteration against a dense generalized eigensolver on a small
// problem, a shifted free structure (rigid modes at zero), and the two equal lowest bending modes
// of a 3D square cantilever against Euler-Bernoulli. The characteristic equation of the annular
// plate reference is checked on the published inner-clamped / outer-free value.
#include "mesh/structured_mesh.hpp"
#include "structure/elastic_structure.hpp"
#include "verification/annular_plate_reference.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace wmbp::structure::testing {
namespace {

const ElasticMaterial material = ElasticMaterial::from_young_poisson(1.0e6, 0.3, 1000.0);

TEST(ModalSolver, MatchesDenseGeneralizedEigensolver) {
  const auto mesh = mesh::structured_simplex_mesh<2>({0.0, 0.0}, {1.0, 0.25}, {8, 2});
  const ElasticStructure<2> beam(mesh, material, {clamped<2>("left")});
  const auto modes = beam.modes(5);
  // dense reference on the free dofs
  std::vector<bool> constrained(beam.n_dofs(), false);
  for (const Index dof : beam.motion().dofs()) constrained[dof] = true;
  std::vector<Index> free;
  for (Index dof = 0; dof < beam.n_dofs(); ++dof)
    if (!constrained[dof]) free.push_back(dof);
  const Eigen::MatrixXd K = Eigen::MatrixXd(beam.matrices().stiffness), M = Eigen::MatrixXd(beam.matrices().mass);
  Eigen::MatrixXd K_ff(free.size(), free.size()), M_ff(free.size(), free.size());
  for (std::size_t i = 0; i < free.size(); ++i)
    for (std::size_t j = 0; j < free.size(); ++j) {
      K_ff(i, j) = K(free[i], free[j]);
      M_ff(i, j) = M(free[i], free[j]);
    }
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> dense(K_ff, M_ff);
  for (int k = 0; k < 5; ++k) {
    EXPECT_NEAR(modes.eigenvalues[k] / dense.eigenvalues()[k], 1.0, 1e-10) << "mode " << k;
    const Eigen::VectorXd shape = modes.shapes.col(k);
    // the residual on the free rows (the constrained rows hold the support reactions)
    Eigen::VectorXd K_shape = beam.matrices().stiffness * shape;
    Eigen::VectorXd residual = K_shape - modes.eigenvalues[k] * (beam.matrices().mass * shape);
    for (const Index dof : beam.motion().dofs()) K_shape[dof] = residual[dof] = 0.0;
    EXPECT_LT(residual.norm() / K_shape.norm(), 1e-6);
    EXPECT_NEAR(modes.shapes.col(k).dot(beam.matrices().mass * modes.shapes.col(k)), 1.0, 1e-10);
  }
  for (const Index dof : beam.motion().dofs()) EXPECT_EQ(modes.shapes(dof, 0), 0.0);
}

TEST(ModalSolver, ShiftFindsTheRigidModesOfAFreeStructure) {
  const auto mesh = mesh::structured_simplex_mesh<2>({0.0, 0.0}, {1.0, 0.25}, {8, 2});
  const ElasticStructure<2> beam(mesh, material, {});
  const auto clamped_beam = ElasticStructure<2>(mesh, material, {clamped<2>("left")});
  const double scale = clamped_beam.modes(1).eigenvalues[0];
  const auto modes = beam.modes(4, {.shift = -scale});
  // two translations and one rotation, then the first free-free bending mode
  for (int k = 0; k < 3; ++k) EXPECT_LT(std::abs(modes.eigenvalues[k]), 1e-8 * scale);
  EXPECT_GT(modes.eigenvalues[3], scale);
}

TEST(ModalSolver, SquareCantileverIn3DHasTwoEqualEulerBernoulliModes) {
  // L / t = 20, 20 x 2 x 2 hexes of 6 tetrahedra, P2; E-B: omega_1 = 1.8751^2 / L^2 sqrt(E t^2 / (12 rho))
  const double length = 1.0, side = 0.05;
  const auto mesh = mesh::structured_simplex_mesh<3>({0.0, 0.0, 0.0}, {length, side, side}, {20, 2, 2});
  const ElasticStructure<3> beam(mesh, material, {clamped<3>("left")});
  const auto modes = beam.modes(2);
  const double beta_L = 1.8751040687;
  const double omega = beta_L * beta_L / (length * length) * std::sqrt(material.young() * side * side / (12.0 * material.density));
  std::printf("3D square cantilever: f1 = %.5f, f2 = %.5f Hz, Euler-Bernoulli %.5f Hz\n", modes.frequency(0),
              modes.frequency(1), omega / (2.0 * std::numbers::pi));
  for (int k = 0; k < 2; ++k) EXPECT_NEAR(modes.frequency(k) / (omega / (2.0 * std::numbers::pi)), 1.0, 0.01);
  // equal up to the small asymmetry of the Kuhn split between y and z
  EXPECT_NEAR(modes.eigenvalues[1] / modes.eigenvalues[0], 1.0, 2e-3);
}

TEST(AnnularPlateReference, InnerClampedOuterFreeMatchesLeissa) {
  // Leissa (1969), Vibration of Plates, Table 2.x: b/a = 0.5, nu = 0.3, n = 0: lambda^2 = 13.0
  const auto eigenvalues = verification::annular_plate_eigenvalues(0.5, 0.3, verification::PlateEdge::clamped,
                                                                   verification::PlateEdge::free, 2);
  std::printf("inner clamped, outer free, b/a = 0.5: lambda^2 = %.4f, %.4f\n", eigenvalues[0], eigenvalues[1]);
  EXPECT_NEAR(eigenvalues[0], 13.0, 0.05);
  EXPECT_GT(eigenvalues[1], eigenvalues[0]);
}

}  // namespace
}  // namespace wmbp::structure::testing
