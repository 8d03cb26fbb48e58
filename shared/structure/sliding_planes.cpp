#include "structure/sliding_planes.hpp"

#include "fem/facet_values.hpp"
#include "fem/sparse_assembly.hpp"
#include "structure/vector_strain.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace wmbp::structure {

// Over twice the lowest stable gamma measured on any mesh so far (the table in the header).
double sliding_plane_penalty(int degree) { return degree == 1 ? 20.0 : 50.0; }

namespace {

template <int dim, int degree, fem::CoordinateSystem Coords>
void add_nitsche(StructureMatrices& matrices, const fem::DofMap<dim>& dofs, const ElasticMaterial& material,
                 std::span<const std::string> boundaries, double penalty) {
  using Strains = VectorStrain<dim, degree, Coords>;
  constexpr int n = Strains::n_vector_basis;
  const auto& mesh = dofs.mesh();
  const auto layout = displacement_layout(dofs);
  // The facet's cell couples in K already, so a_N fits the pattern of K.
  fem::MatrixAssembler stiffness(matrices.stiffness);
  // Exact for the penalty term (degree 2p) on flat facets, one more for the weight r.
  fem::FacetValues<dim, degree, Coords> values(2 * degree + 1);
  const Eigen::Matrix<double, 6, 6> hooke = hooke_matrix(material);
  Eigen::Matrix<double, n, n> local;
  Eigen::Matrix<double, 1, n> normal_displacement, normal_stress;
  for (const std::string& boundary : boundaries) {
    const std::vector<Index> facets = mesh.facets_with_tag(boundary);
    if (facets.empty()) throw std::invalid_argument(fmt::format("sliding plane '{}': no facet has this tag", boundary));
    for (const Index facet : facets) {
      if (!mesh.facet(facet).on_boundary())
        throw std::invalid_argument(fmt::format("sliding plane '{}': facet {} is inside the mesh", boundary, facet));
      values.reinit(mesh, facet);
      const auto& side = values.side(0);
      const Vector<dim>& normal = values.normal();
      fem::Tensor3 nn = fem::Tensor3::Zero();
      nn.template topLeftCorner<dim, dim>() = normal * normal.transpose();
      // n . sigma n = voigt_strain(n n^T)^T C eps_voigt, voigt_strain doubling the shear entries
      const Eigen::Matrix<double, 1, 6> normal_projection = voigt_strain(nn).transpose() * hooke;
      const double penalty_stiffness =
          penalty * (material.lambda + 2.0 * material.mu) / mesh.cell_diameter(values.cell(0));
      local.setZero();
      for (int q = 0; q < values.n_points(); ++q) {
        for (int c = 0; c < dim; ++c)
          normal_displacement.template segment<Strains::n_basis>(c * Strains::n_basis) =
              normal[c] * side.values(q).transpose();
        normal_stress = normal_projection * Strains::voigt(side.values(q), side.gradients(q), values.point(q));
        // a_N(phi_b, phi_a) of the header: penalty, consistency and its symmetric counterpart
        local.noalias() += values.JxW(q) * (penalty_stiffness * normal_displacement.transpose() * normal_displacement -
                                            normal_displacement.transpose() * normal_stress -
                                            normal_stress.transpose() * normal_displacement);
      }
      stiffness.add(layout.all_components(dofs.cell_dofs(values.cell(0))), local);
    }
  }
}

}  // namespace

template <int dim, fem::CoordinateSystem Coords>
void add_sliding_planes(StructureMatrices& matrices, const fem::DofMap<dim>& dofs, const ElasticMaterial& material,
                        std::span<const std::string> boundaries, double penalty) {
  if (dofs.degree() == 1) add_nitsche<dim, 1, Coords>(matrices, dofs, material, boundaries, penalty);
  else add_nitsche<dim, 2, Coords>(matrices, dofs, material, boundaries, penalty);
}

#define WMBP_INSTANTIATE(dim, Coords)                                                                       \
  template void add_sliding_planes<dim, Coords>(StructureMatrices&, const fem::DofMap<dim>&,                      \
                                                const ElasticMaterial&, std::span<const std::string>, double);
WMBP_STRUCTURE_FOR_EACH_COORDINATES(WMBP_INSTANTIATE)
#undef WMBP_INSTANTIATE

}  // namespace wmbp::structure
