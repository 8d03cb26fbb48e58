#pragma once
/// Continuous Lagrange elements of degree 1 and 2 on the reference simplex, written in barycentric
/// coordinates lambda_0 = 1 - sum_k xi_k, lambda_k = xi_k:
///   P1: phi_i = lambda_i;
///   P2: phi_i = lambda_i (2 lambda_i - 1) at the vertices, phi_e = 4 lambda_a lambda_b at the
///       midpoint of edge e = (a, b).
/// Basis order: the vertices, then (P2) the edges in the order of mesh::ReferenceSimplex<dim>::edges.
#include "core/point.hpp"
#include "mesh/reference_simplex.hpp"

#include <array>

namespace wmbp::fem {

template <int dim, int degree>
class Lagrange {
  static_assert(degree == 1 || degree == 2, "Lagrange elements of degree 1 and 2");

 public:
  static constexpr int polynomial_degree = degree;
  static constexpr int n_basis = degree == 1 ? dim + 1 : (dim + 1) * (dim + 2) / 2;
  using Values = Eigen::Matrix<double, n_basis, 1>;
  /// Row i is the gradient of basis function i.
  using Gradients = Eigen::Matrix<double, n_basis, dim>;
  using Hessian = Eigen::Matrix<double, dim, dim>;
  /// Hessians of all basis functions; constant on the simplex since degree <= 2.
  using Hessians = std::array<Hessian, n_basis>;

  static Values values(const Point<dim>& xi);
  static Gradients gradients(const Point<dim>& xi);
  static Hessians hessians();
  /// Reference coordinates of the nodes (where basis function i is 1 and the others 0).
  static std::array<Point<dim>, n_basis> nodes();
};

/// The basis values of the element of degree 1 or 2 chosen at run time (that of a dof map) at the
/// reference point xi, in basis order.
template <int dim>
Eigen::VectorXd lagrange_values(int degree, const Point<dim>& xi);

extern template Eigen::VectorXd lagrange_values<2>(int, const Point<2>&);
extern template Eigen::VectorXd lagrange_values<3>(int, const Point<3>&);
extern template class Lagrange<2, 1>;
extern template class Lagrange<2, 2>;
extern template class Lagrange<3, 1>;
extern template class Lagrange<3, 2>;

}  // namespace wmbp::fem
