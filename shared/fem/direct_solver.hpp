#pragma once
/// Sparse LU by UMFPACK (through Eigen's UmfPackLU) for the 2D systems. One factorisation serves
/// any number of right-hand sides; refactorising a matrix with the same pattern of nonzeros reuses
/// the symbolic analysis (the fill-reducing ordering, AMD or METIS as CHOLMOD chooses). Stored
/// zeros are dropped before the analysis. The first solver keeps freed memory in the process and
/// BLAS on one thread (see direct_solver.cpp). UMFPACK's headers stay inside direct_solver.cpp.
#include <Eigen/SparseCore>

#include <memory>

namespace wmbp::fem {

/// Whether a solve runs UMFPACK's iterative refinement (up to two steps of residual and triangular
/// solves, which recover the accuracy the unscaled pivoting loses) or is a bare pair of triangular
/// solves, for iterations that refine by themselves (corrections of a kept factorisation).
enum class Refinement { iterative, none };

class DirectSolver {
 public:
  DirectSolver();
  ~DirectSolver();
  DirectSolver(DirectSolver&&) noexcept;
  DirectSolver& operator=(DirectSolver&&) noexcept;

  /// Factorises a copy of `matrix` (square, compressed, column-major). `time_s` is the simulated
  /// time reported if this or a later solve fails [s]. Throws NumericalFailure with UMFPACK's
  /// status and a diagnosis of the matrix (size, empty rows/columns) if the matrix is singular or
  /// the factorisation fails.
  void factorize(const Eigen::SparseMatrix<double>& matrix, double time_s = 0.0);

  /// Solves A x = rhs with the last factorisation; NumericalFailure if the result is not finite.
  /// Not for concurrent calls on one solver: a solve without refinement switches UMFPACK's
  /// refinement off for its duration.
  Eigen::VectorXd solve(const Eigen::VectorXd& rhs, Refinement refinement = Refinement::iterative) const;

  /// Whether factorize succeeded at least once.
  bool factorized() const;

 private:
  struct Implementation;
  std::unique_ptr<Implementation> implementation_;
};

}  // namespace wmbp::fem
