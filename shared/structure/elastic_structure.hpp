#pragma once
/// A linear elastic structure on its own Lagrangian simplex mesh (thesis Eq. 3.2c: the membrane,
/// in the reference configuration), the entry point of shared/structure:
///   setup: the P2 (default) or P1 displacement dofs and the prescribed motion on tagged
///          boundaries (plus u_r = 0 on the axis in axisymmetry);
///   assemble: mass and stiffness (structure_matrices.hpp), with the Nitsche terms of sliding
///          planes on tagged boundaries in the stiffness (sliding_planes.hpp);
///   use: modes (modal_solver.hpp), time stepping with NewmarkScheme or BackwardScheme
///        (time_integration.hpp), von Mises stress (von_mises.hpp).
///
/// Sample use:
///   structure::ElasticStructure<2, fem::Axisymmetric> membrane(mesh, ElasticMaterial::membrane(),
///       {structure::translated<2>("holder", [](double t) { return Vector<2>(0, 0.5e-3 * std::sin(2 * pi * 60 * t)); })});
///   structure::NewmarkScheme<2> newmark(membrane.matrices(), membrane.motion(), 2e-4, membrane.at_rest(0.0));
///   for (int n = 0; n < 100; ++n) newmark.step();
///   const auto stress = membrane.cell_von_mises(newmark.state().displacement);
#include "structure/dirichlet_motion.hpp"
#include "structure/modal_solver.hpp"
#include "structure/sliding_planes.hpp"
#include "structure/structure_matrices.hpp"
#include "structure/time_integration.hpp"
#include "structure/von_mises.hpp"

#include <string>
#include <type_traits>
#include <vector>

namespace wmbp::structure {

template <int dim, fem::CoordinateSystem Coords = fem::Cartesian<dim>>
class ElasticStructure {
 public:
  static constexpr bool axisymmetric = std::is_same_v<Coords, fem::Axisymmetric>;

  /// `mesh` must outlive the structure; `degree` 2 (default) or 1; `sliding_planes` the tags of
  /// the boundaries where d . n = 0 with no tangential traction (thesis Eq. 3.9), any orientation.
  ElasticStructure(const mesh::SimplexMesh<dim>& mesh, const ElasticMaterial& material,
                   std::vector<PrescribedMotion<dim>> motion, int degree = 2,
                   const std::vector<std::string>& sliding_planes = {})
      : material_(material),
        dofs_(mesh, degree),
        motion_(dofs_, std::move(motion), axisymmetric),
        matrices_(assemble_structure_matrices<dim, Coords>(dofs_, material)) {
    add_sliding_planes<dim, Coords>(matrices_, dofs_, material, sliding_planes, sliding_plane_penalty(degree));
  }

  const ElasticMaterial& material() const { return material_; }
  /// Scalar dofs; the displacement has dim components in displacement_layout(dofs()).
  const fem::DofMap<dim>& dofs() const { return dofs_; }
  Index n_dofs() const { return dim * dofs_.n_dofs(); }
  const DirichletMotion<dim>& motion() const { return motion_; }
  const StructureMatrices& matrices() const { return matrices_; }

  /// The `count` lowest modes with the constrained dofs held at zero.
  ModalResult modes(int count, const ModalOptions& options = {}) const {
    return lowest_modes(matrices_.stiffness, matrices_.mass, motion_.dofs(), count, options);
  }

  /// Undeformed and at rest at time t [s].
  StructureState at_rest(double time) const {
    return {time, Eigen::VectorXd::Zero(n_dofs()), Eigen::VectorXd::Zero(n_dofs()), Eigen::VectorXd::Zero(n_dofs())};
  }

  /// sigma_vM at the centroid of every cell [Pa].
  std::vector<double> cell_von_mises(const Eigen::VectorXd& displacement) const {
    return structure::cell_von_mises<dim, Coords>(dofs_, material_, displacement);
  }

 private:
  ElasticMaterial material_;
  fem::DofMap<dim> dofs_;
  DirichletMotion<dim> motion_;
  StructureMatrices matrices_;
};

}  // namespace wmbp::structure
