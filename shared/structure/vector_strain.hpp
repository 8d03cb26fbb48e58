#pragma once
/// The strains of the vector basis phi_i e_c of one Lagrange cell at one point, seen through the
/// coordinate policy (the hoop strain u_r / r in axisymmetry), in Voigt form: column
/// a = c * n_basis + i (the local order of fem::BlockLayout) is voigt_strain(D(phi_i e_c)).
/// Used by the stiffness (structure_matrices.cpp) and by stress recovery (von_mises.cpp).
#include "fem/coordinates.hpp"
#include "fem/lagrange.hpp"
#include "structure/structure_matrices.hpp"

namespace wmbp::structure {

template <int dim, int degree, fem::CoordinateSystem Coords>
struct VectorStrain {
  using Element = fem::Lagrange<dim, degree>;
  static constexpr int n_basis = Element::n_basis;
  static constexpr int n_vector_basis = dim * n_basis;

  static Eigen::Matrix<double, 6, n_vector_basis> voigt(const typename Element::Values& values,
                                                        const typename Element::Gradients& gradients,
                                                        const Point<dim>& x) {
    Eigen::Matrix<double, 6, n_vector_basis> strains;
    for (int c = 0; c < dim; ++c)
      for (int i = 0; i < n_basis; ++i) {
        const Vector<dim> value = values[i] * Vector<dim>::Unit(c);
        fem::Gradient<dim> gradient = fem::Gradient<dim>::Zero();
        gradient.row(c) = gradients.row(i);
        strains.col(c * n_basis + i) = voigt_strain(Coords::symmetric_gradient(value, gradient, x));
      }
    return strains;
  }
};

}  // namespace wmbp::structure
