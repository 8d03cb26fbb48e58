#include "structure/structure_matrices.hpp"

#include "fem/cell_values.hpp"
#include "fem/sparse_assembly.hpp"
#include "structure/vector_strain.hpp"

namespace wmbp::structure {

Eigen::Matrix<double, 6, 1> voigt_strain(const fem::Tensor3& strain) {
  Eigen::Matrix<double, 6, 1> voigt;
  voigt << strain(0, 0), strain(1, 1), strain(2, 2), 2.0 * strain(0, 1), 2.0 * strain(0, 2), 2.0 * strain(1, 2);
  return voigt;
}

Eigen::Matrix<double, 6, 6> hooke_matrix(const ElasticMaterial& material) {
  Eigen::Matrix<double, 6, 6> hooke = Eigen::Matrix<double, 6, 6>::Zero();
  hooke.topLeftCorner<3, 3>().setConstant(material.lambda);
  hooke.diagonal() << Eigen::Vector3d::Constant(material.lambda + 2.0 * material.mu), Eigen::Vector3d::Constant(material.mu);
  return hooke;
}

namespace {

template <int dim, int degree, fem::CoordinateSystem Coords>
StructureMatrices assemble(const fem::DofMap<dim>& dofs, const ElasticMaterial& material) {
  using Strains = VectorStrain<dim, degree, Coords>;
  constexpr int n = Strains::n_vector_basis;
  const auto layout = displacement_layout(dofs);
  fem::SparsityBuilder pattern(layout.n_dofs());
  fem::couple_cells(pattern, dofs, layout);
  StructureMatrices matrices{pattern.build(), pattern.build(), material.retardation_time};
  fem::MatrixAssembler mass(matrices.mass), stiffness(matrices.stiffness);

  // Exact for the mass (degree 2p) and the planar stiffness; one more for the weight r.
  fem::CellValues<dim, degree, Coords> values(2 * degree + 1);
  const Eigen::Matrix<double, 6, 6> hooke = hooke_matrix(material);
  Eigen::Matrix<double, n, n> local_mass, local_stiffness;
  Eigen::Matrix<double, 6, n> strain;
  for (Index cell = 0; cell < dofs.mesh().n_cells(); ++cell) {
    values.reinit(dofs.mesh(), cell);
    local_mass.setZero();
    local_stiffness.setZero();
    for (int q = 0; q < values.n_points(); ++q) {
      strain = Strains::voigt(values.values(q), values.gradients(q), values.point(q));
      local_stiffness.noalias() += values.JxW(q) * strain.transpose() * hooke * strain;
      const auto& phi = values.values(q);
      const auto scalar_mass = (material.density * values.JxW(q) * phi * phi.transpose()).eval();
      for (int c = 0; c < dim; ++c)
        local_mass.template block<Strains::n_basis, Strains::n_basis>(c * Strains::n_basis, c * Strains::n_basis) +=
            scalar_mass;
    }
    const auto cell_dofs = layout.all_components(dofs.cell_dofs(cell));
    mass.add(cell_dofs, local_mass);
    stiffness.add(cell_dofs, local_stiffness);
  }
  return matrices;
}

}  // namespace

template <int dim, fem::CoordinateSystem Coords>
StructureMatrices assemble_structure_matrices(const fem::DofMap<dim>& dofs, const ElasticMaterial& material) {
  return dofs.degree() == 1 ? assemble<dim, 1, Coords>(dofs, material) : assemble<dim, 2, Coords>(dofs, material);
}

#define WMBP_INSTANTIATE(dim, Coords) \
  template StructureMatrices assemble_structure_matrices<dim, Coords>(const fem::DofMap<dim>&, const ElasticMaterial&);
WMBP_STRUCTURE_FOR_EACH_COORDINATES(WMBP_INSTANTIATE)
#undef WMBP_INSTANTIATE

}  // namespace wmbp::structure
