#include "fem/direct_solver.hpp"

#include "core/errors.hpp"

#include <Eigen/UmfPackSupport>
#include <fmt/format.h>

#include <algorithm>

namespace wmbp::fem {
namespace {

std::string umfpack_status(int status) {
  switch (status) {
    case UMFPACK_WARNING_singular_matrix: return "singular matrix";
    case UMFPACK_ERROR_out_of_memory: return "out of memory";
    case UMFPACK_ERROR_invalid_matrix: return "invalid matrix";
    case UMFPACK_ERROR_different_pattern: return "pattern changed since the symbolic analysis";
    default: return fmt::format("UMFPACK status {}", status);
  }
}

/// Structural facts that usually explain a singular matrix: empty rows or columns (dofs that no
/// form touches, such as unconstrained hidden dofs of a cut mesh).
template <class Matrix>
std::string describe(const Matrix& matrix) {
  Eigen::VectorXd row_norm = Eigen::VectorXd::Zero(matrix.rows()), column_norm = Eigen::VectorXd::Zero(matrix.cols());
  for (Eigen::Index column = 0; column < matrix.outerSize(); ++column)
    for (typename Matrix::InnerIterator entry(matrix, column); entry; ++entry) {
      row_norm[entry.row()] = std::max(row_norm[entry.row()], std::abs(entry.value()));
      column_norm[column] = std::max(column_norm[column], std::abs(entry.value()));
    }
  const auto empty = [](const Eigen::VectorXd& norms) {
    Eigen::Index count = 0, first = -1;
    for (Eigen::Index k = 0; k < norms.size(); ++k)
      if (norms[k] == 0.0 && count++ == 0) first = k;
    return count == 0 ? std::string("none") : fmt::format("{} (first {})", count, first);
  };
  return fmt::format("{}x{} matrix with {} stored entries, max |a_ij| = {:.3g}; empty rows: {}, empty columns: {}",
                     matrix.rows(), matrix.cols(), matrix.nonZeros(), column_norm.maxCoeff(), empty(row_norm),
                     empty(column_norm));
}

template <class MatrixA, class MatrixB>
bool same_pattern(const MatrixA& a, const MatrixB& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && a.nonZeros() == b.nonZeros() &&
         std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.outerSize() + 1, b.outerIndexPtr()) &&
         std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), b.innerIndexPtr());
}

}  // namespace

struct DirectSolver::Implementation {
  // 64-bit indices select UMFPACK's umfpack_dl_* routines: the int32 ones (umfpack_di_*) report
  // "out of memory" once the LU factors outgrow 32-bit sizes (2D ~600k, 3D ~80k flow unknowns),
  // with memory to spare. UMFPACK's iterative refinement reads the matrix again during solves, so
  // the solver owns a copy.
  using LongIndexMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, SuiteSparse_long>;
  LongIndexMatrix matrix;
  Eigen::UmfPackLU<LongIndexMatrix> lu;
  bool analysed = false;
  bool factorized = false;
  double time_s = 0.0;
};

DirectSolver::DirectSolver() : implementation_(std::make_unique<Implementation>()) {}
DirectSolver::~DirectSolver() = default;
DirectSolver::DirectSolver(DirectSolver&&) noexcept = default;
DirectSolver& DirectSolver::operator=(DirectSolver&&) noexcept = default;

void DirectSolver::factorize(const Eigen::SparseMatrix<double>& matrix, double time_s) {
  auto& self = *implementation_;
  self.time_s = time_s;
  self.factorized = false;
  if (matrix.rows() != matrix.cols() || !matrix.isCompressed())
    throw NumericalFailure(time_s, fmt::format("direct solver needs a square compressed matrix, got {}x{}",
                                               matrix.rows(), matrix.cols()));
  const bool reuse_analysis = self.analysed && same_pattern(self.matrix, matrix);
  if (reuse_analysis) {
    std::copy(matrix.valuePtr(), matrix.valuePtr() + matrix.nonZeros(), self.matrix.valuePtr());
  } else {
    self.matrix = matrix;
    self.lu.analyzePattern(self.matrix);
    self.analysed = self.lu.info() == Eigen::Success;
    if (!self.analysed)
      throw NumericalFailure(time_s, "UMFPACK symbolic analysis failed: " + describe(self.matrix));
  }
  self.lu.factorize(self.matrix);
  if (self.lu.info() != Eigen::Success)
    throw NumericalFailure(time_s, fmt::format("UMFPACK factorisation failed ({}): {}",
                                               umfpack_status(self.lu.umfpackFactorizeReturncode()), describe(self.matrix)));
  self.factorized = true;
}

Eigen::VectorXd DirectSolver::solve(const Eigen::VectorXd& rhs) const {
  const auto& self = *implementation_;
  if (!self.factorized) throw std::logic_error("DirectSolver::solve before a successful factorize");
  Eigen::VectorXd solution = self.lu.solve(rhs);
  if (self.lu.info() != Eigen::Success || !solution.allFinite())
    throw NumericalFailure(self.time_s, "UMFPACK solve gave a non-finite solution: " + describe(self.matrix));
  return solution;
}

bool DirectSolver::factorized() const { return implementation_->factorized; }

}  // namespace wmbp::fem
