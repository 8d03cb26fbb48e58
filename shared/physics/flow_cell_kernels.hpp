#pragma once
/// Cell kernels of the stationary incompressible flow forms, thesis Eqs. (3.30)-(3.31), for
/// equal-order P1 velocity and pressure:
///   2 mu (D(u), D(v)) - (p, div v) + (q, div u)                      Stokes part
///   rho ((u* . grad) u, v) + rho/2 ((div u*) u, v)                   convection with Temam's term
///   (f, v)                                                            body force
///   rho (u, v)                                                        mass (time derivative)
/// Each kernel takes CellValues already reinitialised, on a whole cell (reinit(mesh, cell)) or on
/// the physical quadrature rule of the fluid part of a cut cell (reinit(mesh, cell, rule)), and
/// returns the local matrix or vector in the CellUnknowns order (flow_unknowns.hpp). D and div
/// come from the coordinate policy, so one kernel serves planar, axisymmetric and 3D flow; the
/// coordinate weight (2 pi r) is in values.JxW.
#include "fem/cell_values.hpp"
#include "physics/flow_parameters.hpp"
#include "physics/flow_unknowns.hpp"

namespace wmbp::physics {

template <int dim, fem::CoordinateSystem Coords>
using FlowCellValues = fem::CellValues<dim, 1, Coords>;

/// How the convection rho (u . grad) u is made linear around a known velocity u*.
enum class Linearisation {
  /// Picard (Oseen) step: u* is the previous iterate or the previous time step (the thesis'
  /// semi-implicit scheme); the convection is linear in the unknown u.
  picard,
  /// Newton step around u* for the next iterate itself: the Jacobian of the convection at u*
  /// plus the right-hand side that makes the step exact for a quadratic form.
  newton,
};

/// Viscous and pressure-divergence terms 2 mu (D(u), D(v)) - (p, div v) + (q, div u). The
/// continuity row keeps the sign of Eq. (3.30), so that the velocity-pressure coupling is
/// skew-symmetric.
template <int dim, fem::CoordinateSystem Coords>
typename CellUnknowns<dim>::Matrix stokes_matrix(const FlowCellValues<dim, Coords>& values,
                                                 const FluidProperties& fluid);

/// Convection rho ((u* . grad) u, v) + rho/2 ((div u*) u, v) with `convective` the local
/// coefficients of u* (the pressure entries are ignored). The second term is the volume part of
/// the skew-symmetric correction of Eq. (3.31): whatever the discrete divergence of u*, it leaves
/// of (C(u*) v, v) only the boundary flux rho/2 int (u* . n) |v|^2, so convection neither creates
/// nor destroys kinetic energy inside; it vanishes on the exact (divergence-free) solution.
/// Newton adds rho ((u . grad) u*, v) + rho/2 ((div u) u*, v) to the matrix and the convection of
/// u* itself, rho ((u* . grad) u* + (div u*) u* / 2, v), to the right-hand side.
template <int dim, fem::CoordinateSystem Coords>
LocalSystem<CellUnknowns<dim>> convection_system(const FlowCellValues<dim, Coords>& values,
                                                 const FluidProperties& fluid,
                                                 const typename CellUnknowns<dim>::Vector& convective,
                                                 Linearisation linearisation);

/// Load (f, v) of a body force density f [N/m^3].
template <int dim, fem::CoordinateSystem Coords>
typename CellUnknowns<dim>::Vector body_force_vector(const FlowCellValues<dim, Coords>& values,
                                                     const VectorField<dim>& force);

/// Mass matrix rho (u, v) of the velocity components, from which the time-stepping schemes build
/// rho d_t u (unsteady_flow_solver.hpp); the pressure rows and columns are zero.
template <int dim, fem::CoordinateSystem Coords>
typename CellUnknowns<dim>::Matrix mass_matrix(const FlowCellValues<dim, Coords>& values, const FluidProperties& fluid);

#define WMBP_DECLARE(dim, Coords)                                                                                   \
  extern template CellUnknowns<dim>::Matrix mass_matrix<dim, Coords>(const FlowCellValues<dim, Coords>&,            \
                                                                     const FluidProperties&);                       \
  extern template CellUnknowns<dim>::Matrix stokes_matrix<dim, Coords>(const FlowCellValues<dim, Coords>&,          \
                                                                       const FluidProperties&);                     \
  extern template LocalSystem<CellUnknowns<dim>> convection_system<dim, Coords>(                                    \
      const FlowCellValues<dim, Coords>&, const FluidProperties&, const CellUnknowns<dim>::Vector&, Linearisation); \
  extern template CellUnknowns<dim>::Vector body_force_vector<dim, Coords>(const FlowCellValues<dim, Coords>&,      \
                                                                           const VectorField<dim>&);
WMBP_FOR_EACH_FLOW_GEOMETRY(WMBP_DECLARE)
#undef WMBP_DECLARE

}  // namespace wmbp::physics
