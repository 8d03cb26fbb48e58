#include "structure/von_mises.hpp"

#include "fem/cell_values.hpp"
#include "structure/structure_matrices.hpp"

#include <cmath>

namespace wmbp::structure {

fem::Tensor3 cauchy_stress(const ElasticMaterial& material, const fem::Tensor3& strain) {
  return material.lambda * strain.trace() * fem::Tensor3::Identity() + 2.0 * material.mu * strain;
}

double von_mises(const fem::Tensor3& stress) {
  const fem::Tensor3 deviator = stress - stress.trace() / 3.0 * fem::Tensor3::Identity();
  return std::sqrt(1.5 * deviator.squaredNorm());
}

namespace {

template <int dim, int degree, fem::CoordinateSystem Coords>
std::vector<fem::Tensor3> strains_at_centroids(const fem::DofMap<dim>& dofs, const Eigen::VectorXd& displacement) {
  using Element = fem::Lagrange<dim, degree>;
  const auto layout = displacement_layout(dofs);
  const Point<dim> centroid = Point<dim>::Constant(1.0 / (dim + 1));
  const auto values = Element::values(centroid);
  const auto reference_gradients = Element::gradients(centroid);
  std::vector<fem::Tensor3> strains;
  strains.reserve(dofs.mesh().n_cells());
  Eigen::Matrix<double, Element::n_basis, dim> nodal;
  for (Index cell = 0; cell < dofs.mesh().n_cells(); ++cell) {
    const fem::AffineMap<dim> map(dofs.mesh().cell_points(cell));
    const auto cell_dofs = dofs.cell_dofs(cell);
    for (int i = 0; i < Element::n_basis; ++i)
      for (int c = 0; c < dim; ++c) nodal(i, c) = displacement[layout.global(c, cell_dofs[i])];
    const typename Element::Gradients gradients = reference_gradients * map.inverse_jacobian();
    const Vector<dim> u = nodal.transpose() * values;
    const fem::Gradient<dim> G = nodal.transpose() * gradients;
    strains.push_back(Coords::symmetric_gradient(u, G, map.to_physical(centroid)));
  }
  return strains;
}

}  // namespace

template <int dim, fem::CoordinateSystem Coords>
std::vector<fem::Tensor3> cell_strains(const fem::DofMap<dim>& dofs, const Eigen::VectorXd& displacement) {
  return dofs.degree() == 1 ? strains_at_centroids<dim, 1, Coords>(dofs, displacement)
                            : strains_at_centroids<dim, 2, Coords>(dofs, displacement);
}

template <int dim, fem::CoordinateSystem Coords>
std::vector<double> cell_von_mises(const fem::DofMap<dim>& dofs, const ElasticMaterial& material,
                                   const Eigen::VectorXd& displacement) {
  std::vector<double> stresses;
  for (const auto& strain : cell_strains<dim, Coords>(dofs, displacement))
    stresses.push_back(von_mises(cauchy_stress(material, strain)));
  return stresses;
}

#define WMBP_INSTANTIATE(dim, Coords)                                                                        \
  template std::vector<fem::Tensor3> cell_strains<dim, Coords>(const fem::DofMap<dim>&, const Eigen::VectorXd&); \
  template std::vector<double> cell_von_mises<dim, Coords>(const fem::DofMap<dim>&, const ElasticMaterial&,     \
                                                           const Eigen::VectorXd&);
WMBP_STRUCTURE_FOR_EACH_COORDINATES(WMBP_INSTANTIATE)
#undef WMBP_INSTANTIATE

}  // namespace wmbp::structure
