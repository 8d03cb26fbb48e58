// Sparsity patterns, assembly into a fixed pattern, Dirichlet elimination and the UMFPACK solver.
#include "core/errors.hpp"
#include "fem/cell_values.hpp"
#include "fem/direct_solver.hpp"
#include "fem/interpolation.hpp"
#include "fem/sparse_assembly.hpp"
#include "mesh/structured_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numeric>
#include <span>

namespace wmbp::fem {
namespace {

/// The pattern Eigen builds from one triplet per coupled pair, for comparison.
Eigen::SparseMatrix<double> triplet_pattern(Index n, const std::vector<std::vector<Index>>& groups) {
  std::vector<Eigen::Triplet<double>> triplets;
  for (const auto& group : groups)
    for (const Index i : group)
      for (const Index j : group) triplets.emplace_back(i, j, 1.0);
  Eigen::SparseMatrix<double> pattern(n, n);
  pattern.setFromTriplets(triplets.begin(), triplets.end());
  return pattern;
}

bool same_structure(const Eigen::SparseMatrix<double>& a, const Eigen::SparseMatrix<double>& b) {
  if (a.nonZeros() != b.nonZeros()) return false;
  return std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.outerSize() + 1, b.outerIndexPtr()) &&
         std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), b.innerIndexPtr());
}

TEST(FemAssembly, PatternMatchesTripletAssemblyForCellsAndFacetNeighbours) {
  const auto mesh = mesh::structured_simplex_mesh<3>({0.0, 0.0, 0.0}, {1.0, 1.0, 1.0}, {3, 2, 2});
  const DofMap<3> dofs(mesh, 2);
  const BlockLayout layout{dofs.n_dofs(), 2};
  SparsityBuilder builder(layout.n_dofs());
  couple_cells(builder, dofs, layout);
  std::vector<std::vector<Index>> groups;
  for (Index c = 0; c < mesh.n_cells(); ++c) groups.push_back(layout.all_components(dofs.cell_dofs(c)));
  EXPECT_TRUE(same_structure(builder.build(), triplet_pattern(layout.n_dofs(), groups)));

  std::vector<Index> all_facets(mesh.n_facets());
  std::iota(all_facets.begin(), all_facets.end(), 0);
  couple_facet_neighbours(builder, dofs, all_facets, layout);
  for (const auto& facet : mesh.facets()) {
    if (facet.on_boundary()) continue;
    std::vector<Index> joint;
    for (const Index c : facet.cells) joint.insert(joint.end(), dofs.cell_dofs(c).begin(), dofs.cell_dofs(c).end());
    groups.push_back(layout.all_components(joint));
  }
  EXPECT_TRUE(same_structure(builder.build(), triplet_pattern(layout.n_dofs(), groups)));
}

/// The P1 mass and stiffness matrices of the unit square, assembled into their pattern.
struct LinearSystem {
  mesh::SimplexMesh<2> mesh = mesh::structured_simplex_mesh<2>({0.0, 0.0}, {1.0, 1.0}, {6, 5});
  DofMap<2> dofs{mesh, 1};
  Eigen::SparseMatrix<double> mass, stiffness;

  LinearSystem() {
    SparsityBuilder builder(dofs.n_dofs());
    couple_cells(builder, dofs, {dofs.n_dofs(), 1});
    mass = stiffness = builder.build();
    assemble();
  }

  void assemble() {
    mass.coeffs().setZero();
    stiffness.coeffs().setZero();
    MatrixAssembler mass_assembler(mass), stiffness_assembler(stiffness);
    CellValues<2, 1> values(2);
    for (Index c = 0; c < mesh.n_cells(); ++c) {
      values.reinit(mesh, c);
      Eigen::Matrix3d local_mass = Eigen::Matrix3d::Zero(), local_stiffness = Eigen::Matrix3d::Zero();
      for (int q = 0; q < values.n_points(); ++q) {
        local_mass += values.JxW(q) * values.values(q) * values.values(q).transpose();
        local_stiffness += values.JxW(q) * values.gradients(q) * values.gradients(q).transpose();
      }
      mass_assembler.add(dofs.cell_dofs(c), local_mass);
      stiffness_assembler.add(dofs.cell_dofs(c), local_stiffness);
    }
  }
};

TEST(FemAssembly, MassSumsToTheAreaAndRefillingGivesTheSameMatrix) {
  LinearSystem system;
  EXPECT_NEAR(Eigen::VectorXd::Ones(system.dofs.n_dofs()).dot(system.mass * Eigen::VectorXd::Ones(system.dofs.n_dofs())),
              1.0, 1e-14);
  EXPECT_NEAR((system.stiffness * Eigen::VectorXd::Ones(system.dofs.n_dofs())).norm(), 0.0, 1e-13);
  const Eigen::SparseMatrix<double> first = system.stiffness;
  system.assemble();
  EXPECT_NEAR((system.stiffness - first).norm(), 0.0, 0.0);
  EXPECT_EQ(system.stiffness.nonZeros(), first.nonZeros());
}

TEST(FemAssembly, AddingOutsideThePatternIsRefused) {
  LinearSystem system;
  MatrixAssembler assembler(system.mass);
  const std::array<Index, 2> far_apart = {0, system.dofs.n_dofs() - 1};
  EXPECT_THROW(assembler.add(far_apart, Eigen::Matrix2d::Ones()), std::logic_error);
}

TEST(FemAssembly, KeptPositionsAddWhereTheSearchAdds) {
  // non-square local blocks with a repeated row, as a joint facet basis has
  LinearSystem system;
  Eigen::SparseMatrix<double> searched = system.mass, kept = system.mass;
  const std::array<Index, 3> rows = {8, 1, 8};
  const std::array<Index, 2> cols = {8, 1};
  Eigen::Matrix<double, 3, 2> local;
  local << 1.0, 2.0, 3.0, 4.0, 5.0, 6.0;
  MatrixAssembler by_search(searched), by_position(kept);
  by_search.add(rows, cols, local);
  std::vector<Index> positions = {42};  // appended after what is there
  by_position.append_positions(rows, cols, positions);
  ASSERT_EQ(positions.size(), 7u);
  by_position.add_at(std::span<const Index>(positions).subspan(1), local);
  EXPECT_EQ((Eigen::SparseMatrix<double>(kept - searched)).norm(), 0.0);
  EXPECT_DOUBLE_EQ(kept.coeff(8, 8) - system.mass.coeff(8, 8), 1.0 + 5.0);
  EXPECT_THROW(by_position.add_at(positions, local), std::logic_error);  // 7 positions for 6 entries
}

TEST(FemAssembly, DirichletEliminationKeepsSymmetryAndReproducesALinearHarmonicFunction) {
  LinearSystem system;
  const ScalarField<2> linear = [](const Point<2>& x) { return 1.0 + 2.0 * x[0] - x[1]; };
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(system.dofs.n_dofs());
  const auto boundary = system.dofs.boundary_dofs();
  apply_dirichlet(system.stiffness, rhs, boundary, values_at_dofs(system.dofs, boundary, linear));
  EXPECT_NEAR((Eigen::SparseMatrix<double>(system.stiffness.transpose()) - system.stiffness).norm(), 0.0, 1e-15);
  DirectSolver solver;
  solver.factorize(system.stiffness);
  EXPECT_NEAR((solver.solve(rhs) - interpolate(system.dofs, linear)).lpNorm<Eigen::Infinity>(), 0.0, 1e-13);
}

TEST(FemDirectSolver, ReusesTheFactorisationAndTheSymbolicAnalysis) {
  LinearSystem system;
  Eigen::SparseMatrix<double> matrix = system.stiffness + system.mass;
  DirectSolver solver;
  solver.factorize(matrix);
  const Eigen::VectorXd x1 = Eigen::VectorXd::LinSpaced(matrix.rows(), 0.0, 1.0), x2 = Eigen::VectorXd::Ones(matrix.rows());
  EXPECT_NEAR((solver.solve(matrix * x1) - x1).norm(), 0.0, 1e-12);
  EXPECT_NEAR((solver.solve(matrix * x2) - x2).norm(), 0.0, 1e-12);
  const Eigen::VectorXd b = matrix * x1;
  matrix *= 2.0;  // same pattern, new values
  solver.factorize(matrix);
  EXPECT_NEAR((solver.solve(b) - 0.5 * x1).norm(), 0.0, 1e-12);
}

TEST(FemDirectSolver, RefinementCanBeSkippedPerSolve) {
  LinearSystem system;
  // rows scaled over 12 orders of magnitude, as the fluid and structure rows of an FSI system are:
  // the unscaled pivoting then leaves an error that UMFPACK's refinement removes
  Eigen::VectorXd row_scale(system.stiffness.rows());
  for (Index i = 0; i < row_scale.size(); ++i) row_scale[i] = std::pow(10.0, 3.0 * (i % 5));
  const Eigen::SparseMatrix<double> matrix = row_scale.asDiagonal() * (system.stiffness + system.mass);
  DirectSolver solver;
  solver.factorize(matrix);
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(matrix.rows(), -1.0, 2.0);
  const Eigen::VectorXd b = matrix * x;
  const Eigen::VectorXd refined = solver.solve(b);
  const Eigen::VectorXd bare = solver.solve(b, Refinement::none);
  std::printf("error refined %.3e, without refinement %.3e\n", (refined - x).norm() / x.norm(), (bare - x).norm() / x.norm());
  EXPECT_LT((refined - x).norm(), 1e-12 * x.norm());
  EXPECT_LT((bare - x).norm(), 1e-9 * x.norm());
  EXPECT_NE((bare - refined).norm(), 0.0);
  // the next solve refines again
  EXPECT_EQ((solver.solve(b) - refined).norm(), 0.0);
}

TEST(FemDirectSolver, SingularMatrixIsANumericalFailureWithADiagnosis) {
  LinearSystem system;
  Eigen::SparseMatrix<double> matrix = system.mass;
  matrix.coeffs().setZero();
  for (Index i = 1; i < matrix.rows(); ++i) matrix.coeffRef(i, i) = 1.0;  // dof 0 untouched by any form
  DirectSolver solver;
  try {
    solver.factorize(matrix, 0.25);
    FAIL() << "singular matrix factorised";
  } catch (const NumericalFailure& failure) {
    const std::string message = failure.what();
    EXPECT_DOUBLE_EQ(failure.time(), 0.25);
    EXPECT_NE(message.find("singular"), std::string::npos) << message;
    EXPECT_NE(message.find("empty rows: 1 (first 0)"), std::string::npos) << message;
  }
  EXPECT_FALSE(solver.factorized());
  EXPECT_THROW(solver.solve(Eigen::VectorXd::Ones(matrix.rows())), std::logic_error);
}

}  // namespace
}  // namespace wmbp::fem
