#pragma once
/// Boundary conditions of the flow on named boundaries (facet tag names of the mesh, or on a cut
/// mesh the embedded interface, named embedded_interface):
///   VelocityCondition  strong Dirichlet on some or all velocity components (no-slip, inflow profile,
///                      zero tangential velocity at a pressure inlet or outlet);
///   TractionCondition  sigma n = t, e.g. the prescribed pressures of Eq. (3.38), t = -P n;
///   NitscheCondition   u = g imposed weakly, Eq. (3.36), or only its normal part u . n = g . n with
///                      zero tangential traction (a symmetry plane, Eq. 3.8).
/// A boundary with no condition is a do-nothing outlet, sigma n = 0 (the natural condition of the
/// stress form 2 mu (D(u), D(v))). In axisymmetry the axis r = 0 gets u_r = 0 without being listed.
/// On a cut mesh a condition on a tagged boundary acts on the fluid part of its facets.
#include "physics/flow_unknowns.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace wmbp::physics {

/// The name of the embedded interface Σ_h of a cut mesh (the zero level set of the bodies), under
/// which conditions and functionals refer to it like to a tagged boundary. No mesh tag has it.
inline constexpr std::string_view embedded_interface = "embedded interface";

template <int dim>
struct VelocityCondition {
  std::string boundary;
  VectorField<dim> velocity;  ///< boundary velocity [m/s]
  /// The components that are prescribed; the others stay free.
  std::array<bool, dim> components = all_components();

  static constexpr std::array<bool, dim> all_components() {
    std::array<bool, dim> all{};
    all.fill(true);
    return all;
  }
};

template <int dim>
struct TractionCondition {
  std::string boundary;
  TractionField<dim> traction;  ///< sigma n as a function of point and outward normal [Pa]
};

/// Which part of u = g a NitscheCondition imposes.
enum class NitscheComponents {
  all,    ///< u = g
  normal  ///< u . n = g . n; the tangential traction is zero (slip)
};

template <int dim>
struct NitscheCondition {
  std::string boundary;
  VectorField<dim> velocity;  ///< boundary velocity [m/s]
  NitscheComponents components = NitscheComponents::all;
};

template <int dim>
struct FlowBoundaryConditions {
  /// Applied in order: a dof listed by several conditions keeps the value of the last one.
  std::vector<VelocityCondition<dim>> velocity;
  std::vector<TractionCondition<dim>> traction;
  std::vector<NitscheCondition<dim>> nitsche;
};

/// u = 0 on the boundary.
template <int dim>
VelocityCondition<dim> no_slip(std::string boundary) {
  return {std::move(boundary), [](const Point<dim>&) { return Vector<dim>::Zero().eval(); }};
}

/// The velocity components tangential to an axis-aligned boundary with normal along `normal_axis`
/// are zero; the normal one is free. With a prescribed pressure this is the inlet or outlet of a
/// straight channel, where fully developed flow satisfies sigma n = -P n exactly.
template <int dim>
VelocityCondition<dim> zero_tangential_velocity(std::string boundary, int normal_axis) {
  auto condition = no_slip<dim>(std::move(boundary));
  condition.components[normal_axis] = false;
  return condition;
}

/// u = 0 imposed weakly by Nitsche's method, e.g. no-slip on the embedded interface of a cut mesh.
template <int dim>
NitscheCondition<dim> weak_no_slip(std::string boundary) {
  return {std::move(boundary), [](const Point<dim>&) { return Vector<dim>::Zero().eval(); }};
}

/// A symmetry plane or free-slip wall, thesis Eq. (3.8): u . n = 0 and zero tangential traction,
/// imposed weakly so that the plane may have any orientation (a strong VelocityCondition holds
/// whole Cartesian components only) and may be cut by the bodies like any tagged boundary.
template <int dim>
NitscheCondition<dim> weak_slip(std::string boundary) {
  return {std::move(boundary), [](const Point<dim>&) { return Vector<dim>::Zero().eval(); }, NitscheComponents::normal};
}

/// The traction -P n of a boundary held at the pressure P [Pa], thesis Eq. (3.38).
template <int dim>
TractionCondition<dim> prescribed_pressure(std::string boundary, double pressure) {
  return {std::move(boundary),
          [pressure](const Point<dim>&, const Vector<dim>& normal) { return (-pressure * normal).eval(); }};
}

}  // namespace wmbp::physics
