#pragma once
/// The structure's part of the Nitsche coupling of fluid and structure on the interface Σ_h
/// (thesis Eq. 3.36 with alpha = 1, the fluid-sided variant): with the structure velocity of the
/// step written as g = c_v d^{n+1} + g0 (structure::StepForm: c_v = velocity_coefficient,
/// g0 = -velocity_offset) and n the normal out of the fluid,
///   - (sigma(u, p) n, v - w) - (u - g, 2 mu D(v) n + q n) + gamma_Sigma mu / h_K (u - g, v - w).
/// The terms in (u, p; v, q) with the known data g0 are the fluid's Nitsche wall
/// (physics::nitsche_dirichlet_system with g = g0); this file adds the rest, the blocks E^ud, E^pd,
/// E^du, E^dp and E^dd of the monolithic matrix (Eq. 3.51) and the structure load of g0:
///   rows v, q, columns d:  c_v [(d, 2 mu D(v) n + q n) - gamma mu / h (d, v)],
///   rows w, columns u, p:  (sigma(u, p) n, w) - gamma mu / h (u, w),
///   rows w, columns d:     c_v gamma mu / h (d, w),
///   load on w:             - gamma mu / h (g0, w).
/// The structure is thereby loaded by the fluid traction sigma n_s = -sigma n (Eq. 3.2f), and the
/// continuity row tested with q = 1 gives the mass balance with the flux of the structure velocity.
/// The basis of the structure is evaluated at the material point of each fluid interface point
/// (StructureSurface::material_point).
#include "fsi/structure_surface.hpp"
#include "physics/cut_flow_space.hpp"
#include "physics/flow_parameters.hpp"
#include "structure/time_integration.hpp"

#include <Eigen/SparseCore>

#include <functional>
#include <vector>

namespace wmbp::fsi {

/// A structure vector field (in structure::displacement_layout) evaluated at material points.
template <int dim>
class StructureTrace {
 public:
  /// `surface` and `dofs` must outlive the trace.
  StructureTrace(const StructureSurface<dim>& surface, const fem::DofMap<dim>& dofs)
      : surface_(&surface), dofs_(&dofs) {}

  /// The basis of the structure at the material point of the fluid point x: its cell, the scalar
  /// dofs of the cell and their basis values there.
  struct Basis {
    Index cell;
    std::span<const Index> dofs;
    Eigen::VectorXd values;
  };
  Basis basis(const Point<dim>& x) const;
  /// field(X) at the material point of x, or at that of a basis.
  Vector<dim> value(const Eigen::VectorXd& field, const Point<dim>& x) const { return value(field, basis(x)); }
  Vector<dim> value(const Eigen::VectorXd& field, const Basis& at) const;
  Index n_scalar_dofs() const { return dofs_->n_dofs(); }

 private:
  const StructureSurface<dim>* surface_;
  const fem::DofMap<dim>* dofs_;
};

/// Whether a point of the fluid interface lies on the structure (and not on another body).
template <int dim>
using OnStructure = std::function<bool(const Point<dim>&)>;

/// The coupling blocks and load in the numbering of the monolithic system: the flow unknowns of
/// `space` first, then the structure's from `structure_offset`.
struct CouplingTerms {
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd rhs;  ///< of the size of the monolithic system
};

template <int dim, fem::CoordinateSystem Coords>
void add_interface_coupling(const physics::CutFlowSpace<dim, Coords>& space, const physics::FlowParameters& parameters,
                            const StructureTrace<dim>& trace, const structure::StepForm& form,
                            const OnStructure<dim>& on_structure, Index structure_offset, CouplingTerms& terms);

extern template class StructureTrace<2>;
extern template class StructureTrace<3>;
#define WMBP_DECLARE(dim, Coords)                                                                                    \
  extern template void add_interface_coupling<dim, Coords>(                                                          \
      const physics::CutFlowSpace<dim, Coords>&, const physics::FlowParameters&, const StructureTrace<dim>&,        \
      const structure::StepForm&, const OnStructure<dim>&, Index, CouplingTerms&);
WMBP_FOR_EACH_FLOW_GEOMETRY(WMBP_DECLARE)
#undef WMBP_DECLARE

}  // namespace wmbp::fsi
