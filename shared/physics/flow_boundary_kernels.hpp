#pragma once
/// Boundary and interface kernels of the flow forms on BoundaryPoints of one cell. Each takes
/// the cell's CellValues reinitialised on the points, values.reinit(mesh, points.cell, points.rule),
/// and the normals of the points (out of the fluid), and returns local matrices or vectors in the
/// CellUnknowns order. The same kernels serve the facets of a fitted mesh and the interface pieces
/// of a cut cell.
#include "physics/boundary_points.hpp"
#include "physics/flow_boundary_conditions.hpp"
#include "physics/flow_cell_kernels.hpp"

#include <span>

namespace wmbp::physics {

/// Load (t, v) of a prescribed traction sigma n = t [Pa], e.g. t = -P n for the pressure
/// boundaries of Eq. (3.38). A zero traction is the do-nothing condition and needs no kernel.
template <int dim, fem::CoordinateSystem Coords>
typename CellUnknowns<dim>::Vector traction_vector(const FlowCellValues<dim, Coords>& values,
                                                   std::span<const Vector<dim>> normals,
                                                   const TractionField<dim>& traction);

/// Nitsche's method for u = g on the points, the fluid side (alpha = 1) of Eq. (3.36) with a fixed
/// boundary velocity g [m/s] in place of the structure velocity d / dt:
///   - (sigma(u, p) n, v) - (u - g, 2 mu D(v) n + q n) + gamma_Sigma mu / h_K (u - g, v),
/// with sigma(u, p) = 2 mu D(u) - p I. The matrix holds the terms in (u, p), the right-hand side
/// those in g. The pressure enters the adjoint term with the sign that keeps the velocity-pressure
/// coupling skew-symmetric, as in the Stokes cell kernel and the DG term of Eq. (3.37); the
/// viscous part is symmetric. `cell_diameter` is h_K of the (background) cell [m].
/// With `components` = normal the velocities u, g and the test function v of the viscous and
/// penalty terms are projected on the normal, (u . n) n (slip: Freund & Stenberg 1995, Urquiza et
/// al. 2014); the pressure terms hold only u . n anyway. The tangential traction is then zero.
template <int dim, fem::CoordinateSystem Coords>
LocalSystem<CellUnknowns<dim>> nitsche_dirichlet_system(const FlowCellValues<dim, Coords>& values,
                                                        std::span<const Vector<dim>> normals, double cell_diameter,
                                                        const FlowParameters& parameters,
                                                        const VectorField<dim>& velocity,
                                                        NitscheComponents components = NitscheComponents::all);

/// Volume flux int u . n through the points of the local flow coefficients `local` [m^3/s]
/// (planar: [m^2/s] per unit depth). Axisymmetric fluxes are those of the full revolution.
template <int dim, fem::CoordinateSystem Coords>
double normal_flux(const FlowCellValues<dim, Coords>& values, std::span<const Vector<dim>> normals,
                   const typename CellUnknowns<dim>::Vector& local);

/// Directional do-nothing backflow stabilisation of a pressure boundary (Braack & Mucha 2014,
/// Moghadam et al. 2011): B(u) = -beta rho/2 int (u . n)_- (u, v), (a)_- = min(a, 0), linearised
/// around u* (`convective`, its local coefficients). It cancels, where fluid enters, the boundary
/// flux rho/2 int (u . n) |u|^2 of the skew-symmetric convection (flow_cell_kernels.hpp), which
/// would otherwise feed kinetic energy into the flow; at outflow it vanishes, so the condition
/// stays sigma n = t there. Picard: the matrix of -beta rho/2 int (u* . n)_- (u, v). Newton adds
/// the derivative of the inflow rate, -beta rho/2 int_{u* . n < 0} (u . n)(u*, v), and the
/// right-hand side B(u*) that makes the solution the next iterate (as the Newton convection).
template <int dim, fem::CoordinateSystem Coords>
LocalSystem<CellUnknowns<dim>> backflow_system(const FlowCellValues<dim, Coords>& values,
                                               std::span<const Vector<dim>> normals, const FluidProperties& fluid,
                                               const typename CellUnknowns<dim>::Vector& convective, double beta,
                                               Linearisation linearisation);

/// Volume flux int g . n of a boundary velocity g through the points [m^3/s] (planar: [m^2/s]).
template <int dim, fem::CoordinateSystem Coords>
double data_flux(const FlowCellValues<dim, Coords>& values, std::span<const Vector<dim>> normals,
                 const VectorField<dim>& velocity);

#define WMBP_DECLARE(dim, Coords)                                                                                   \
  extern template LocalSystem<CellUnknowns<dim>> backflow_system<dim, Coords>(                                     \
      const FlowCellValues<dim, Coords>&, std::span<const Vector<dim>>, const FluidProperties&,                    \
      const CellUnknowns<dim>::Vector&, double, Linearisation);                                                     \
  extern template double data_flux<dim, Coords>(const FlowCellValues<dim, Coords>&, std::span<const Vector<dim>>,   \
                                                const VectorField<dim>&);                                           \
  extern template CellUnknowns<dim>::Vector traction_vector<dim, Coords>(                                           \
      const FlowCellValues<dim, Coords>&, std::span<const Vector<dim>>, const TractionField<dim>&);                 \
  extern template LocalSystem<CellUnknowns<dim>> nitsche_dirichlet_system<dim, Coords>(                             \
      const FlowCellValues<dim, Coords>&, std::span<const Vector<dim>>, double, const FlowParameters&,              \
      const VectorField<dim>&, NitscheComponents);                                                                  \
  extern template double normal_flux<dim, Coords>(const FlowCellValues<dim, Coords>&, std::span<const Vector<dim>>, \
                                                  const CellUnknowns<dim>::Vector&);
WMBP_FOR_EACH_FLOW_GEOMETRY(WMBP_DECLARE)
#undef WMBP_DECLARE

}  // namespace wmbp::physics
