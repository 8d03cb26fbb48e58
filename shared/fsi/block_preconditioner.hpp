#pragma once
/// The block Gauss-Seidel preconditioner of the monolithic FSI system (thesis Eq. 3.61): with the
/// unknowns ordered fluid (velocity, pressure) then structure,
///   A = [ A_ff  A_fs ]      P_GS = [ A_ff  A_fs ]
///       [ A_sf  A_ss ],            [ 0     A_ss ],
/// i.e. the coupled system with the traction of the fluid on the structure (A_sf: the blocks
/// E^T, H^T of Eq. 3.51) left out. Applying P_GS^-1 solves the structure block first, then the
/// fluid block with the structure's velocity as data:
///   x_s = A_ss^-1 r_s,   x_f = A_ff^-1 (r_f - A_fs x_s).
/// GMRES on P_GS^-1 A then only has to resolve the fluid-to-structure load, which is weak where
/// the structure is stiff, strong where fluid and structure have similar densities (added mass).
/// The inner solves are sparse LU factorisations (UMFPACK), made once per matrix.
///
/// The class has the interface Eigen's iterative solvers expect of a preconditioner (compute,
/// solve, info), for Eigen::GMRES<Eigen::SparseMatrix<double>, BlockGaussSeidelPreconditioner>.
#include "fem/direct_solver.hpp"

#include <Eigen/SparseCore>

namespace wmbp::fsi {

class BlockGaussSeidelPreconditioner {
 public:
  BlockGaussSeidelPreconditioner() = default;

  /// Number of fluid unknowns (the first block) and the simulated time of the step, for the
  /// diagnosis of a singular block [s]; must be set before compute().
  void prepare(Eigen::Index n_fluid, double time_s) {
    n_fluid_ = n_fluid;
    time_s_ = time_s;
  }

  template <class Matrix>
  BlockGaussSeidelPreconditioner& analyzePattern(const Matrix&) {
    return *this;
  }
  template <class Matrix>
  BlockGaussSeidelPreconditioner& factorize(const Matrix& matrix) {
    return compute(matrix);
  }
  /// Extracts and factorises the diagonal blocks of `matrix`. NumericalFailure if one is singular.
  BlockGaussSeidelPreconditioner& compute(const Eigen::SparseMatrix<double>& matrix);

  /// P_GS^-1 r.
  Eigen::VectorXd solve(const Eigen::VectorXd& residual) const;
  Eigen::ComputationInfo info() const { return Eigen::Success; }

 private:
  Eigen::Index n_fluid_ = 0;
  double time_s_ = 0.0;
  Eigen::SparseMatrix<double> fluid_to_structure_coupling_;  ///< A_fs
  fem::DirectSolver fluid_;                                  ///< of A_ff
  fem::DirectSolver structure_;                              ///< of A_ss
};

}  // namespace wmbp::fsi
