#include "fem/lagrange.hpp"

#include <stdexcept>

namespace wmbp::fem {
namespace {

template <int dim>
std::array<double, dim + 1> barycentric(const Point<dim>& xi) {
  std::array<double, dim + 1> lambda;
  lambda[0] = 1.0 - xi.sum();
  for (int k = 0; k < dim; ++k) lambda[k + 1] = xi[k];
  return lambda;
}

/// Gradients of the barycentric coordinates in reference coordinates (constant).
template <int dim>
std::array<Vector<dim>, dim + 1> barycentric_gradients() {
  std::array<Vector<dim>, dim + 1> gradients;
  gradients[0] = -Vector<dim>::Ones();
  for (int k = 0; k < dim; ++k) gradients[k + 1] = Vector<dim>::Unit(k);
  return gradients;
}

}  // namespace

template <int dim, int degree>
auto Lagrange<dim, degree>::values(const Point<dim>& xi) -> Values {
  const auto lambda = barycentric(xi);
  Values phi;
  for (int i = 0; i <= dim; ++i) phi[i] = degree == 1 ? lambda[i] : lambda[i] * (2.0 * lambda[i] - 1.0);
  if constexpr (degree == 2)
    for (int e = 0; e < mesh::ReferenceSimplex<dim>::n_edges; ++e) {
      const auto [a, b] = mesh::ReferenceSimplex<dim>::edges[e];
      phi[dim + 1 + e] = 4.0 * lambda[a] * lambda[b];
    }
  return phi;
}

template <int dim, int degree>
auto Lagrange<dim, degree>::gradients(const Point<dim>& xi) -> Gradients {
  const auto lambda = barycentric(xi);
  const auto grad_lambda = barycentric_gradients<dim>();
  Gradients grad;
  for (int i = 0; i <= dim; ++i)
    grad.row(i) = (degree == 1 ? 1.0 : 4.0 * lambda[i] - 1.0) * grad_lambda[i].transpose();
  if constexpr (degree == 2)
    for (int e = 0; e < mesh::ReferenceSimplex<dim>::n_edges; ++e) {
      const auto [a, b] = mesh::ReferenceSimplex<dim>::edges[e];
      grad.row(dim + 1 + e) = 4.0 * (lambda[a] * grad_lambda[b] + lambda[b] * grad_lambda[a]).transpose();
    }
  return grad;
}

template <int dim, int degree>
auto Lagrange<dim, degree>::hessians() -> Hessians {
  Hessians hessian;
  hessian.fill(Hessian::Zero());
  if constexpr (degree == 2) {
    const auto grad_lambda = barycentric_gradients<dim>();
    for (int i = 0; i <= dim; ++i) hessian[i] = 4.0 * grad_lambda[i] * grad_lambda[i].transpose();
    for (int e = 0; e < mesh::ReferenceSimplex<dim>::n_edges; ++e) {
      const auto [a, b] = mesh::ReferenceSimplex<dim>::edges[e];
      const Hessian outer = grad_lambda[a] * grad_lambda[b].transpose();
      hessian[dim + 1 + e] = 4.0 * (outer + outer.transpose());
    }
  }
  return hessian;
}

template <int dim, int degree>
auto Lagrange<dim, degree>::nodes() -> std::array<Point<dim>, n_basis> {
  std::array<Point<dim>, n_basis> node;
  node[0] = Point<dim>::Zero();
  for (int k = 0; k < dim; ++k) node[k + 1] = Point<dim>::Unit(k);
  if constexpr (degree == 2)
    for (int e = 0; e < mesh::ReferenceSimplex<dim>::n_edges; ++e) {
      const auto [a, b] = mesh::ReferenceSimplex<dim>::edges[e];
      node[dim + 1 + e] = 0.5 * (node[a] + node[b]);
    }
  return node;
}

template <int dim>
Eigen::VectorXd lagrange_values(int degree, const Point<dim>& xi) {
  if (degree == 1) return Lagrange<dim, 1>::values(xi);
  if (degree == 2) return Lagrange<dim, 2>::values(xi);
  throw std::invalid_argument("Lagrange elements of degree 1 and 2");
}

template Eigen::VectorXd lagrange_values<2>(int, const Point<2>&);
template Eigen::VectorXd lagrange_values<3>(int, const Point<3>&);
template class Lagrange<2, 1>;
template class Lagrange<2, 2>;
template class Lagrange<3, 1>;
template class Lagrange<3, 2>;

}  // namespace wmbp::fem
