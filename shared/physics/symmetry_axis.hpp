#pragma once
/// Velocity constraints that a coordinate system imposes by itself, as a trait: none in Cartesian
/// coordinates; u_r = 0 on the axis r = 0 in axisymmetry, where the hoop strain u_r / r must stay
/// bounded (fem::Axisymmetric::radial_component). The trait sees only dof locations, so it holds
/// every dof on the axis, also each XFEM copy of a vertex of a cut mesh.
#include "fem/coordinates.hpp"
#include "physics/flow_space.hpp"

#include <cmath>
#include <span>

namespace wmbp::physics {

template <fem::CoordinateSystem Coords>
struct SymmetryAxis {
  /// Adds the constraints of the axis for the scalar dofs located at `dof_points` [m] of a mesh of
  /// size `length_scale` [m] (its bounding-box diagonal).
  template <int dim>
  static void constrain(ConstraintBuilder&, const fem::BlockLayout&, std::span<const Point<dim>>, double) {}
};

template <>
struct SymmetryAxis<fem::Axisymmetric> {
  static void constrain(ConstraintBuilder& constraints, const fem::BlockLayout& layout,
                        std::span<const Point<2>> dof_points, double length_scale) {
    // the tolerance of fem::dofs_on_axis: vertices placed on r = 0 by a mesher, up to round-off
    const double tolerance = 1e-12 * length_scale;
    for (std::size_t i = 0; i < dof_points.size(); ++i)
      if (std::abs(dof_points[i][0]) <= tolerance)
        constraints.prescribe(layout.global(fem::Axisymmetric::radial_component, Index(i)), 0.0);
  }
};

}  // namespace wmbp::physics
