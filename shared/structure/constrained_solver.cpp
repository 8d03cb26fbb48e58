#include "structure/constrained_solver.hpp"

#include "fem/sparse_assembly.hpp"

namespace wmbp::structure {

ConstrainedSolver::ConstrainedSolver(const Eigen::SparseMatrix<double>& matrix, std::span<const Index> constrained)
    : matrix_(matrix), constrained_(constrained.begin(), constrained.end()) {
  Eigen::SparseMatrix<double> eliminated = matrix;
  Eigen::VectorXd unused = Eigen::VectorXd::Zero(matrix.rows());
  const std::vector<double> zeros(constrained_.size(), 0.0);
  fem::apply_dirichlet(eliminated, unused, constrained_, zeros);
  for (const Index dof : constrained_) eliminated_diagonal_.push_back(eliminated.coeff(dof, dof));
  solver_.factorize(eliminated);
}

Eigen::VectorXd ConstrainedSolver::solve(const Eigen::VectorXd& rhs, std::span<const double> values) const {
  Eigen::VectorXd known = Eigen::VectorXd::Zero(rhs.size());
  for (std::size_t k = 0; k < constrained_.size(); ++k) known[constrained_[k]] = values[k];
  Eigen::VectorXd reduced = rhs - matrix_ * known;
  for (std::size_t k = 0; k < constrained_.size(); ++k)
    reduced[constrained_[k]] = eliminated_diagonal_[k] * values[k];
  return solver_.solve(reduced);
}

}  // namespace wmbp::structure
