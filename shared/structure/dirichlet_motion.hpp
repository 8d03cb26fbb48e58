#pragma once
/// Prescribed motion of a structure on tagged boundaries (thesis Eq. 3.29: the displacement equals
/// psi on the Dirichlet boundary, e.g. the membrane holder moving as phi(t) of Eq. 3.4), imposed
/// strongly on the nodal displacement dofs. Each condition prescribes some components on the
/// facets of one tag; in axisymmetry the radial displacement on the axis r = 0 is held at zero.
/// A dof constrained by several conditions takes the value of the first one.
#include "fem/dof_map.hpp"

#include <array>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace wmbp::structure {

using mesh::Index;

/// Displacement d(x, t) [m] at the reference position x [m] and time t [s].
template <int dim>
using DisplacementHistory = std::function<Vector<dim>(const Point<dim>& x, double t)>;

template <int dim>
struct PrescribedMotion {
  std::string boundary;                ///< facet tag name
  std::array<bool, dim> components{};  ///< which displacement components are prescribed
  DisplacementHistory<dim> displacement;
};

/// All components held at zero on `boundary`.
template <int dim>
PrescribedMotion<dim> clamped(std::string boundary) {
  PrescribedMotion<dim> motion{std::move(boundary), {}, [](const Point<dim>&, double) { return Vector<dim>::Zero(); }};
  motion.components.fill(true);
  return motion;
}

/// The listed components held at zero on `boundary` (a sliding support or symmetry plane).
template <int dim>
PrescribedMotion<dim> held(std::string boundary, std::array<bool, dim> components) {
  return {std::move(boundary), components, [](const Point<dim>&, double) { return Vector<dim>::Zero(); }};
}

/// All components moving rigidly as displacement(t) on `boundary` (the holder, thesis Eq. 3.4).
template <int dim>
PrescribedMotion<dim> translated(std::string boundary, std::function<Vector<dim>(double)> displacement) {
  PrescribedMotion<dim> motion{std::move(boundary), {},
                               [displacement = std::move(displacement)](const Point<dim>&, double t) { return displacement(t); }};
  motion.components.fill(true);
  return motion;
}

template <int dim>
class DirichletMotion {
 public:
  /// The constrained dofs of `conditions` in the displacement_layout of `dofs` (which must outlive
  /// this object); with `hold_axis`, also the radial component on r = 0 (axisymmetric meshes).
  /// std::out_of_range for an unknown boundary name.
  DirichletMotion(const fem::DofMap<dim>& dofs, std::vector<PrescribedMotion<dim>> conditions, bool hold_axis = false);

  /// Constrained vector dofs, ascending.
  std::span<const Index> dofs() const { return constrained_; }
  /// Their prescribed displacements at time t [m], in the order of dofs().
  std::vector<double> values(double t) const;
  /// Their prescribed accelerations at time t by the second central difference of the history
  /// with step dt [m/s^2] (used once, for the initial acceleration of Newmark's scheme).
  std::vector<double> accelerations(double t, double dt) const;

 private:
  struct Constraint {
    Index dof;       ///< vector dof
    int condition;   ///< index into conditions_, or -1 for the axis
    int component;
    Point<dim> position;
  };

  std::vector<PrescribedMotion<dim>> conditions_;
  std::vector<Constraint> constraints_;  // sorted by dof
  std::vector<Index> constrained_;
};

extern template class DirichletMotion<2>;
extern template class DirichletMotion<3>;

}  // namespace wmbp::structure
