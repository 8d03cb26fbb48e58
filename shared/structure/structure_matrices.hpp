#pragma once
/// Mass and stiffness matrices of linear elastodynamics on the Lagrangian mesh of a structure
/// (thesis Eq. 3.2c in weak form, the bilinear forms of Eq. 3.34):
///   M_ab = (rho phi_a, phi_b),
///   K_ab = (lambda div phi_a, div phi_b) + (2 mu D(phi_a), D(phi_b)),
/// over the vector basis phi_a = phi_i e_c of a continuous P1 or P2 displacement, in the measure and
/// with the 3x3 symmetric gradient of the coordinate policy: planar 2D is plane strain
/// (eps_zz = 0; ElasticMaterial::plane_stress gives plane stress), axisymmetry adds the hoop
/// strain u_r / r and the weight 2 pi r, 3D is plain. Written as K = sum_q JxW B^T C B with the
/// Voigt strain B = (e_rr, e_zz, e_thth, 2 e_rz, 2 e_rth, 2 e_zth) of each basis vector.
///
/// P2 is the default for the thin, nearly incompressible membrane (nu = 0.49, thesis Table 4.3):
/// P1 triangles lock in bending and near incompressibility (see the cantilever-modes case).
#include "fem/coordinates.hpp"
#include "fem/dof_map.hpp"
#include "structure/elastic_material.hpp"

#include <Eigen/SparseCore>

namespace wmbp::structure {

using mesh::Index;

/// The component-major vector layout of a displacement on a scalar dof map (fem::BlockLayout).
template <int dim>
fem::BlockLayout displacement_layout(const fem::DofMap<dim>& dofs) {
  return {dofs.n_dofs(), dim};
}

struct StructureMatrices {
  Eigen::SparseMatrix<double> mass;       ///< M [kg] (axisymmetric: of the full revolution)
  Eigen::SparseMatrix<double> stiffness;  ///< K [N/m]
  double retardation_time = 0.0;          ///< the damping matrix is C = retardation_time K [s]
};

/// Assembles M and K on the degree-1 or degree-2 dof map `dofs`, in displacement_layout order.
template <int dim, fem::CoordinateSystem Coords>
StructureMatrices assemble_structure_matrices(const fem::DofMap<dim>& dofs, const ElasticMaterial& material);

/// Voigt form of a 3x3 symmetric strain: (e00, e11, e22, 2 e01, 2 e02, 2 e12).
Eigen::Matrix<double, 6, 1> voigt_strain(const fem::Tensor3& strain);
/// The isotropic Hooke matrix in Voigt form: sigma_voigt = C eps_voigt [Pa].
Eigen::Matrix<double, 6, 6> hooke_matrix(const ElasticMaterial& material);

}  // namespace wmbp::structure

/// The coordinate systems the structure is compiled for, MACRO(dim, Coords) inside namespace
/// wmbp::structure: planar (plane strain), axisymmetric and 3D.
#define WMBP_STRUCTURE_FOR_EACH_COORDINATES(MACRO) \
  MACRO(2, fem::Cartesian<2>)                      \
  MACRO(2, fem::Axisymmetric)                      \
  MACRO(3, fem::Cartesian<3>)

namespace wmbp::structure {
#define WMBP_DECLARE(dim, Coords) \
  extern template StructureMatrices assemble_structure_matrices<dim, Coords>(const fem::DofMap<dim>&, const ElasticMaterial&);
WMBP_STRUCTURE_FOR_EACH_COORDINATES(WMBP_DECLARE)
#undef WMBP_DECLARE
}  // namespace wmbp::structure
