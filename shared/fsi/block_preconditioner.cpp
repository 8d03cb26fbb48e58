#include "fsi/block_preconditioner.hpp"

#include <stdexcept>

namespace wmbp::fsi {

BlockGaussSeidelPreconditioner& BlockGaussSeidelPreconditioner::compute(const Eigen::SparseMatrix<double>& matrix) {
  const Eigen::Index n = matrix.rows(), n_structure = n - n_fluid_;
  if (n_fluid_ <= 0 || n_structure <= 0) throw std::logic_error("block Gauss-Seidel: set the fluid size first");
  fluid_.factorize(Eigen::SparseMatrix<double>(matrix.topLeftCorner(n_fluid_, n_fluid_)), time_s_);
  structure_.factorize(Eigen::SparseMatrix<double>(matrix.bottomRightCorner(n_structure, n_structure)), time_s_);
  fluid_to_structure_coupling_ = matrix.topRightCorner(n_fluid_, n_structure);
  return *this;
}

Eigen::VectorXd BlockGaussSeidelPreconditioner::solve(const Eigen::VectorXd& residual) const {
  Eigen::VectorXd x(residual.size());
  const Eigen::Index n_structure = residual.size() - n_fluid_;
  x.tail(n_structure) = structure_.solve(residual.tail(n_structure));
  x.head(n_fluid_) = fluid_.solve(residual.head(n_fluid_) - fluid_to_structure_coupling_ * x.tail(n_structure));
  return x;
}

}  // namespace wmbp::fsi
