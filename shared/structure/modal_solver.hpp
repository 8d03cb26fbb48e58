#pragma once
/// The lowest modes of the generalized symmetric eigenproblem  K phi = omega^2 M phi  of a
/// structure with some dofs constrained (held at zero), by shift-invert subspace iteration with
/// Rayleigh-Ritz (Bathe's subspace iteration):
///   X_bar = (K - sigma M)^{-1} M X,  K_r = X_bar^T (K - sigma M) X_bar,  M_r = X_bar^T M X_bar,
///   K_r Q = M_r Q Lambda (dense, Eigen::GeneralizedSelfAdjointEigenSolver),  X = X_bar Q,
/// on the free dofs, with p = max(2 k, k + 8) vectors for k wanted modes.
///
/// Why this method: one sparse LU (UMFPACK, as everywhere else in the core) serves every
/// iteration; the block of p > k vectors makes clustered or repeated eigenvalues (the two equal
/// bending directions of a square 3D beam) converge without the loss of orthogonality and ghost
/// eigenvalues of a plain Lanczos iteration; each Rayleigh-Ritz step re-orthogonalises in M, and
/// mode k converges like (omega_k^2 - sigma) / (omega_{p+1}^2 - sigma) per iteration. A dense
/// generalized eigensolver on the whole matrices would cost O(n^3) and is only viable for a few
/// thousand dofs.
///
/// Accuracy: the eigenvalues of a thin structure carry a roundoff of about eps cond(K) whatever the
/// iteration does (1e-6 relative for a plane-strain cantilever of L / t = 100 on 200 x 4 P2 cells,
/// where cond(K) ~ 1e10): far below discretisation errors, but no use asking for more.
#include "mesh/simplex_mesh.hpp"

#include <Eigen/SparseCore>

#include <span>
#include <vector>

namespace wmbp::structure {

using mesh::Index;

struct ModalOptions {
  /// sigma [1/s^2]: modes nearest above it converge first. 0 needs a constrained structure
  /// (K_ff invertible); a free structure needs sigma < 0.
  double shift = 0.0;
  /// Converged when the backward error of every wanted mode,
  /// |K phi - omega^2 M phi| / ((|K|_1 + omega^2 |M|_1) |phi|), is at most this.
  double tolerance = 1e-13;
  int max_iterations = 200;
};

struct ModalResult {
  std::vector<double> eigenvalues;  ///< omega^2, ascending [1/s^2]
  /// One column per mode, on all dofs (zero on the constrained ones), M-normalised: phi^T M phi = 1.
  Eigen::MatrixXd shapes;
  /// Backward error of each mode (see ModalOptions::tolerance).
  std::vector<double> residuals;
  int iterations = 0;

  /// f_k = omega_k / (2 pi) [Hz].
  double frequency(int k) const;
};

/// The `count` lowest modes above the shift; NumericalFailure if the iteration does not converge
/// within max_iterations or K - sigma M is singular.
ModalResult lowest_modes(const Eigen::SparseMatrix<double>& stiffness, const Eigen::SparseMatrix<double>& mass,
                         std::span<const Index> constrained, int count, const ModalOptions& options = {});

}  // namespace wmbp::structure
