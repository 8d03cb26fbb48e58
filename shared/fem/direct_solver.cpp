#include "fem/direct_solver.hpp"

#include "core/errors.hpp"

#include <Eigen/UmfPackSupport>
#include <fmt/format.h>

#include <dlfcn.h>
#include <malloc.h>

#include <algorithm>
#include <cstdlib>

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

/// Process-wide settings that decide the speed of UMFPACK's numeric factorisation, applied once.
/// - Each factorisation allocates its LU factors afresh (2D: 30 MB at 10k, 150 MB at 40k unknowns)
///   and frees them at the next one. glibc returns such blocks to the system (mmap above 32 MB,
///   heap trimming below), so every step paid a page fault per 4 kB on first touch: on a virtual
///   machine two thirds of the factorisation time. Freed memory therefore stays in the heap for the
///   next factorisation, at the price of a higher resident peak (2D, 40k unknowns: 550 MB instead
///   of 410 MB).
/// - UMFPACK's dense kernels work on fronts of a few hundred rows at most in 2D, too small for
///   BLAS threads, whose spinning took 40 % of a step on two cores: one thread unless the user
///   asks otherwise through OPENBLAS_NUM_THREADS. Looked up at run time, so that any BLAS works.
void tune_process_for_factorisations() {
  static const bool tuned = [] {
#ifdef __GLIBC__
    mallopt(M_MMAP_MAX, 0);
    mallopt(M_TRIM_THRESHOLD, -1);
#endif
    using SetThreads = void (*)(int);
    if (const auto set_threads = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
        set_threads != nullptr && std::getenv("OPENBLAS_NUM_THREADS") == nullptr)
      set_threads(1);
    return true;
  }();
  (void)tuned;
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

  Implementation() {
    tune_process_for_factorisations();
    // No row scaling. The systems are symmetric or nearly so in pattern and values, and UMFPACK
    // then takes diagonal pivots (its symmetric strategy) while |a_jj| is not too small (below).
    // Dividing each row by its sum breaks that symmetry where row scales differ by 1e15
    // (pressure 1e-5, structure 1e10 in the FSI system): off-diagonal pivots were forced, with
    // 1.2x the fill and 1.6x the flops (2D FSI, 10k unknowns), for the same residual after
    // UMFPACK's iterative refinement.
    lu.umfpackControl()(UMFPACK_SCALE) = UMFPACK_SCALE_NONE;
    // Diagonal pivots down to |a_jj| >= 1e-4 max_i |a_ij| (UMFPACK's default 1e-3). On the flat
    // pump's monolithic systems (25k unknowns) the default rejected 2676 diagonal pivots (a
    // pressure row's diagonal, its stabilisation, is small against the divergence entries of its
    // column), and the off-diagonal pivots left AMD's ordering behind: 2.7e9 flops, 4.4 times its
    // estimate, and twice its fill. At 1e-4, 155 remain and 6.3e8 flops (1e-8: none, 5.9e8); the
    // solve of 3 pump periods takes 42.0 s instead of 58.0 and the flow rate changes by 1e-13
    // relative (the first solve of a step refines iteratively, the Newton corrections refine the
    // iterate).
    lu.umfpackControl()(UMFPACK_SYM_PIVOT_TOLERANCE) = 1e-4;
    // CHOLMOD's choice of fill-reducing ordering: AMD, and METIS's nested dissection where AMD's
    // fill is large, whichever fills less. On the flat pump's monolithic systems (25k unknowns) it
    // cut the solve time by 16 % against AMD alone, with the analysis done anew at every new cut.
    lu.umfpackControl()(UMFPACK_ORDERING) = UMFPACK_ORDERING_CHOLMOD;
  }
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
  // Entries that are stored but zero, mostly the rows and columns of Dirichlet dofs that
  // fem::apply_dirichlet zeroes but keeps so that assembly reuses its pattern, would still couple
  // those dofs in the ordering (2D FSI: 14 % of the entries, a third more flops).
  Implementation::LongIndexMatrix nonzeros = matrix;
  nonzeros.prune([](Eigen::Index, Eigen::Index, double value) { return value != 0.0; });
  const bool reuse_analysis = self.analysed && same_pattern(self.matrix, nonzeros);
  self.matrix = std::move(nonzeros);
  if (!reuse_analysis) {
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

Eigen::VectorXd DirectSolver::solve(const Eigen::VectorXd& rhs, Refinement refinement) const {
  auto& self = *implementation_;
  if (!self.factorized) throw std::logic_error("DirectSolver::solve before a successful factorize");
  auto& control = self.lu.umfpackControl();
  const double refinement_steps = control(UMFPACK_IRSTEP);
  if (refinement == Refinement::none) control(UMFPACK_IRSTEP) = 0;
  Eigen::VectorXd solution = self.lu.solve(rhs);
  control(UMFPACK_IRSTEP) = refinement_steps;
  if (self.lu.info() != Eigen::Success || !solution.allFinite())
    throw NumericalFailure(self.time_s, "UMFPACK solve gave a non-finite solution: " + describe(self.matrix));
  return solution;
}

bool DirectSolver::factorized() const { return implementation_->factorized; }

}  // namespace wmbp::fem
