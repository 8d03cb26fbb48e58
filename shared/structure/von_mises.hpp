#pragma once
/// Stress output of the structure: the Cauchy stress of linear elasticity
///   sigma = lambda tr(eps) I + 2 mu eps
/// (3x3, so that plane strain has sigma_zz = lambda tr(eps) and axisymmetry the hoop stress) and its
/// von Mises equivalent
///   sigma_vM = sqrt(3/2 s : s),  s = sigma - tr(sigma) I / 3,
/// the scalar the membrane's fatigue is judged by. Per cell at its centroid: for P2 the stress is
/// linear on the cell and the centroid value is its mean (planar, 3D).
#include "fem/coordinates.hpp"
#include "fem/dof_map.hpp"
#include "structure/elastic_material.hpp"
#include "structure/structure_matrices.hpp"

#include <Eigen/Core>

#include <vector>

namespace wmbp::structure {

/// sigma(eps) [Pa] for a 3x3 strain eps.
fem::Tensor3 cauchy_stress(const ElasticMaterial& material, const fem::Tensor3& strain);
/// sigma_vM [Pa].
double von_mises(const fem::Tensor3& stress);

/// The strain of the displacement `displacement` (displacement_layout of `dofs`) at the centroid
/// of every cell.
template <int dim, fem::CoordinateSystem Coords>
std::vector<fem::Tensor3> cell_strains(const fem::DofMap<dim>& dofs, const Eigen::VectorXd& displacement);

/// sigma_vM at the centroid of every cell [Pa].
template <int dim, fem::CoordinateSystem Coords>
std::vector<double> cell_von_mises(const fem::DofMap<dim>& dofs, const ElasticMaterial& material,
                                   const Eigen::VectorXd& displacement);

#define WMBP_DECLARE(dim, Coords)                                                                                \
  extern template std::vector<fem::Tensor3> cell_strains<dim, Coords>(const fem::DofMap<dim>&, const Eigen::VectorXd&); \
  extern template std::vector<double> cell_von_mises<dim, Coords>(const fem::DofMap<dim>&, const ElasticMaterial&,     \
                                                                  const Eigen::VectorXd&);
WMBP_STRUCTURE_FOR_EACH_COORDINATES(WMBP_DECLARE)
#undef WMBP_DECLARE

}  // namespace wmbp::structure
