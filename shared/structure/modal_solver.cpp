#include "structure/modal_solver.hpp"

#include "core/errors.hpp"
#include "fem/direct_solver.hpp"

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace wmbp::structure {
namespace {

/// The rows and columns of `matrix` at the free dofs, renumbered by `free_index` (-1: constrained).
Eigen::SparseMatrix<double> restrict_to_free(const Eigen::SparseMatrix<double>& matrix, const std::vector<Index>& free_index,
                                             Index n_free) {
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(matrix.nonZeros());
  for (Eigen::Index column = 0; column < matrix.outerSize(); ++column)
    for (Eigen::SparseMatrix<double>::InnerIterator entry(matrix, column); entry; ++entry) {
      const Index row = free_index[entry.row()], col = free_index[column];
      if (row >= 0 && col >= 0) entries.emplace_back(row, col, entry.value());
    }
  Eigen::SparseMatrix<double> restricted(n_free, n_free);
  restricted.setFromTriplets(entries.begin(), entries.end());
  return restricted;
}

/// max_j sum_i |a_ij|.
double one_norm(const Eigen::SparseMatrix<double>& matrix) {
  double norm = 0.0;
  for (Eigen::Index column = 0; column < matrix.outerSize(); ++column) {
    double sum = 0.0;
    for (Eigen::SparseMatrix<double>::InnerIterator entry(matrix, column); entry; ++entry) sum += std::abs(entry.value());
    norm = std::max(norm, sum);
  }
  return norm;
}

}  // namespace

double ModalResult::frequency(int k) const { return std::sqrt(std::max(eigenvalues[k], 0.0)) / (2.0 * std::numbers::pi); }

ModalResult lowest_modes(const Eigen::SparseMatrix<double>& stiffness, const Eigen::SparseMatrix<double>& mass,
                         std::span<const Index> constrained, int count, const ModalOptions& options) {
  const Index n = Index(stiffness.rows());
  std::vector<Index> free_index(n, 0);
  for (const Index dof : constrained) free_index[dof] = -1;
  Index n_free = 0;
  for (Index& index : free_index)
    if (index == 0) index = n_free++;
  const Eigen::SparseMatrix<double> K = restrict_to_free(stiffness, free_index, n_free);
  const Eigen::SparseMatrix<double> M = restrict_to_free(mass, free_index, n_free);
  const int p = int(std::min<Index>(n_free, std::max(2 * count, count + 8)));
  if (count < 1 || count > p)
    throw NumericalFailure(0.0, fmt::format("modal solver: {} modes asked of {} free dofs", count, n_free));

  const double stiffness_norm = one_norm(K), mass_norm = one_norm(M);
  fem::DirectSolver shifted;
  shifted.factorize(Eigen::SparseMatrix<double>(K - options.shift * M));

  // A fixed-seed random start: every mode has a component in it with probability one.
  std::mt19937 generator(20261215);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::MatrixXd X = Eigen::MatrixXd::NullaryExpr(n_free, p, [&] { return uniform(generator); });
  Eigen::MatrixXd X_bar(n_free, p);
  Eigen::VectorXd shifted_eigenvalues;
  for (int iteration = 1; iteration <= options.max_iterations; ++iteration) {
    const Eigen::MatrixXd Y = M * X;
    for (int j = 0; j < p; ++j) X_bar.col(j) = shifted.solve(Y.col(j));
    // (K - sigma M) X_bar = Y, so the projected shifted stiffness is X_bar^T Y.
    Eigen::MatrixXd K_r = X_bar.transpose() * Y;
    Eigen::MatrixXd M_r = X_bar.transpose() * (M * X_bar);
    K_r = 0.5 * (K_r + K_r.transpose()).eval();
    M_r = 0.5 * (M_r + M_r.transpose()).eval();
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> ritz(K_r, M_r);
    if (ritz.info() != Eigen::Success)
      throw NumericalFailure(0.0, "modal solver: the projected eigenproblem failed (M_r not positive definite)");
    shifted_eigenvalues = ritz.eigenvalues();
    X = X_bar * ritz.eigenvectors();
    // Converged when every wanted Ritz pair is an eigenpair to the tolerance in backward error:
    // the eigenvalues converge about twice as fast as the vectors, so their change alone would stop
    // too early, and a residual relative to |K phi| stalls at eps cond(K), far above eps for
    // thin structures.
    std::vector<double> residuals;
    for (int k = 0; k < count; ++k) {
      const Eigen::VectorXd shape = X.col(k);
      const double eigenvalue = shifted_eigenvalues[k] + options.shift;
      residuals.push_back((K * shape - eigenvalue * (M * shape)).norm() /
                          ((stiffness_norm + std::abs(eigenvalue) * mass_norm) * shape.norm()));
    }
    if (*std::max_element(residuals.begin(), residuals.end()) > options.tolerance) continue;

    ModalResult result;
    result.iterations = iteration;
    result.residuals = residuals;
    result.shapes = Eigen::MatrixXd::Zero(n, count);
    for (int k = 0; k < count; ++k) {
      result.eigenvalues.push_back(shifted_eigenvalues[k] + options.shift);
      for (Index dof = 0; dof < n; ++dof)
        if (free_index[dof] >= 0) result.shapes(dof, k) = X(free_index[dof], k);
    }
    return result;
  }
  throw NumericalFailure(0.0, fmt::format("modal solver: {} modes not converged to {:.1e} in {} iterations", count,
                                          options.tolerance, options.max_iterations));
}

}  // namespace wmbp::structure
