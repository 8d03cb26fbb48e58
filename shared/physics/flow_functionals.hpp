#pragma once
/// Output functionals of a flow solution that are consistent with the weak form, on any flow space:
///   - flow rates are boundary integrals of u_h . n: since the constant q_h = 1 is a pressure
///     test function and the CIP pressure term vanishes on it, the discrete continuity equation
///     makes the flow rates of all boundaries sum to zero to solver precision (with Nitsche walls
///     and the embedded interface of a cut mesh, their own weak flux included);
///   - forces are reactions: the residual of the momentum equation tested with v_h = e_k on the
///     boundary (strong conditions), or the Nitsche flux, which is the same residual tested with
///     v_h = e_k on the cells that carry the boundary (weak conditions). Both converge at the rate
///     of the energy error squared for smooth data, unlike tractions from differentiated fields.
///
/// Why the Nitsche flux is the residual. Let w_h = e_k chi_h, with chi_h the P1 function equal to
/// 1 at every dof of the (active) cells that carry the boundary and 0 at the others. On those
/// cells w_h = e_k, so D(w_h) = 0 there and the adjoint term of Eq. (3.36) vanishes: the Nitsche
/// terms tested with w_h are the flux -int (sigma(u_h, p_h) n - gamma mu / h (u_h - g)) . e_k.
/// The discrete equations tested with w_h then give this flux as minus the cell, CIP and
/// ghost-penalty residual tested with w_h, the variational force of FreeFEM-style drag integrals
/// (tests/benchmarks/dfg_2d1.edp) for a weakly imposed boundary. The terms an unsteady step adds
/// (the time derivative on the new domain, the convection around u*, the backflow term) are cell
/// and tagged-boundary terms of the same residual, so on a body moving through the mesh the
/// Nitsche flux is the reaction of the step as well, also on cut cells whose fluid part is tiny or
/// was just uncovered (tests/physics/unsteady_flow_test.cpp; the two are 3e-15 apart on
/// moving-cylinder-smoothness). Since the residual vanishes on every free test function, every
/// discrete chi_h equal to 1 on those cells gives this same force: no discrete reaction differs
/// from the Nitsche flux, and a force history that ripples where cells are covered and uncovered
/// ripples in the solution itself.
///
/// Forces are those the fluid exerts on the boundary, -int sigma n with n out of the fluid [N]
/// (planar: [N/m] per unit depth; axisymmetric: of the full revolution).
#include "physics/flow_assembler.hpp"

#include <string_view>

namespace wmbp::physics {

/// Volume flow rate out of the fluid through a named boundary [m^3/s] (planar: [m^2/s]).
template <FlowSpace Space>
double flow_rate(const Space& space, const Eigen::VectorXd& solution, std::string_view boundary);

/// Volume flux int g . n of the data g of a Nitsche condition through its boundary [m^3/s]
/// (planar: [m^2/s]): the flux through a Nitsche boundary that the discrete continuity equation
/// balances (the adjoint term -(u_h - g, q n) with q = 1).
template <FlowSpace Space>
double nitsche_data_flux(const Space& space, const NitscheCondition<Space::dimension>& condition);

/// Mean pressure over a named boundary, int p / int 1 in the measure of the coordinates [Pa].
template <FlowSpace Space>
double mean_pressure(const Space& space, const Eigen::VectorXd& solution, std::string_view boundary);

/// The force on a boundary with strong velocity conditions: F_k = -R(u_h, p_h; sum_i phi_i e_k)
/// over the boundary's scalar dofs, where `residual` = A x - b is the momentum residual assembled
/// without the strong conditions (no row elimination).
template <int dim>
Vector<dim> reaction_force(const Eigen::VectorXd& residual, const fem::BlockLayout& layout,
                           std::span<const Index> scalar_dofs);

/// The force of one cell's piece of a Nitsche boundary (kernel level): the Nitsche terms of
/// nitsche_dirichlet_system applied to the local solution and tested with v = e_k on the cell,
/// i.e. -int (sigma(u_h, p_h) n - gamma mu / h (u_h - g)) . e_k.
template <int dim, fem::CoordinateSystem Coords>
Vector<dim> nitsche_force(const FlowCellValues<dim, Coords>& values, std::span<const Vector<dim>> normals,
                          double cell_diameter, const FlowParameters& parameters, const VectorField<dim>& velocity,
                          const typename CellUnknowns<dim>::Vector& local,
                          NitscheComponents components = NitscheComponents::all);

/// The force on a whole Nitsche boundary (on a cut mesh also the embedded interface).
template <FlowSpace Space>
Vector<Space::dimension> nitsche_force(const Space& space, const FlowParameters& parameters,
                                       const Eigen::VectorXd& solution,
                                       const NitscheCondition<Space::dimension>& condition);

extern template Vector<2> reaction_force(const Eigen::VectorXd&, const fem::BlockLayout&, std::span<const Index>);
extern template Vector<3> reaction_force(const Eigen::VectorXd&, const fem::BlockLayout&, std::span<const Index>);
#define WMBP_DECLARE(dim, Coords)                                                                                     \
  extern template Vector<dim> nitsche_force<dim, Coords>(const FlowCellValues<dim, Coords>&,                          \
                                                         std::span<const Vector<dim>>, double, const FlowParameters&, \
                                                         const VectorField<dim>&, const CellUnknowns<dim>::Vector&,     \
                                                         NitscheComponents);
WMBP_FOR_EACH_FLOW_GEOMETRY(WMBP_DECLARE)
#undef WMBP_DECLARE
#define WMBP_DECLARE(...)                                                                                    \
  extern template double flow_rate(const __VA_ARGS__&, const Eigen::VectorXd&, std::string_view);                  \
  extern template double mean_pressure(const __VA_ARGS__&, const Eigen::VectorXd&, std::string_view);              \
  extern template double nitsche_data_flux(const __VA_ARGS__&, const NitscheCondition<__VA_ARGS__::dimension>&);   \
  extern template Vector<__VA_ARGS__::dimension> nitsche_force(const __VA_ARGS__&, const FlowParameters&,                \
                                                         const Eigen::VectorXd&,                             \
                                                         const NitscheCondition<__VA_ARGS__::dimension>&);
WMBP_FOR_EACH_FLOW_SPACE(WMBP_DECLARE)
#undef WMBP_DECLARE

}  // namespace wmbp::physics
