#pragma once
// The algebraic properties every stabilisation matrix (CIP, ghost penalty) must have, shared by
// the fitted kernel tests and the cut-mesh tests.
#include <Eigen/Eigenvalues>
#include <Eigen/SparseCore>
#include <gtest/gtest.h>

namespace wmbp::physics::testing {

/// Expects M x = 0 for linear x, M symmetric and positive semi-definite.
inline void expect_penalty_properties(const Eigen::SparseMatrix<double>& matrix, const Eigen::VectorXd& linear_field) {
  const Eigen::MatrixXd dense(matrix);
  const double scale = dense.norm();
  ASSERT_GT(scale, 0.0);
  EXPECT_LT((dense * linear_field).norm(), 1e-12 * scale * linear_field.norm());
  EXPECT_LT((dense - dense.transpose()).norm(), 1e-14 * scale);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> spectrum(dense);
  EXPECT_GT(spectrum.eigenvalues().minCoeff(), -1e-12 * spectrum.eigenvalues().maxCoeff());
}

}  // namespace wmbp::physics::testing
