#pragma once
/// A sparse symmetric system A x = b with some entries of x prescribed, factorised once by UMFPACK
/// and solved for any right-hand side and prescribed values (a time step with moving Dirichlet
/// data reuses the factorisation). The constrained rows and columns are eliminated
/// (fem::apply_dirichlet): for the free dofs f and constrained dofs c,
///   A_ff x_f = b_f - A_fc x_c.
#include "fem/direct_solver.hpp"
#include "mesh/simplex_mesh.hpp"

#include <Eigen/SparseCore>

#include <span>
#include <vector>

namespace wmbp::structure {

using mesh::Index;

class ConstrainedSolver {
 public:
  /// Factorises `matrix` (square, with a structurally symmetric pattern) with the `constrained`
  /// dofs (ascending) eliminated. NumericalFailure if it is singular.
  ConstrainedSolver(const Eigen::SparseMatrix<double>& matrix, std::span<const Index> constrained);

  /// x with x(constrained[k]) = values[k] and the free rows of A x = rhs satisfied.
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs, std::span<const double> values) const;

 private:
  Eigen::SparseMatrix<double> matrix_;
  std::vector<Index> constrained_;
  std::vector<double> eliminated_diagonal_;
  fem::DirectSolver solver_;
};

}  // namespace wmbp::structure
