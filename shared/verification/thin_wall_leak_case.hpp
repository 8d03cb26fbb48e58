#pragma once
/// Verification of the dof doubling on split cells for the flow (issue 3, thin-wall-leak): a wall
/// thinner than a fifth of the cell size separates two reservoirs held at different pressures.
/// A straight channel (planar, the meridian half-plane of a tube in axisymmetry, and a square duct
/// in 3D) on a structured background mesh with cell legs h; Stokes flow with the pressures
/// P_in, P_out on its two ends (traction -P n, thesis Eq. 3.38, and zero tangential velocity),
/// no-slip on its side walls. Across it stands an embedded slab of thickness h / 6, tilted against
/// the mesh lines and placed off the grid, with Nitsche no-slip on both faces (Eq. 3.36).
///
/// The exact discrete solution. With u_h = 0, p_h = P_in upstream and p_h = P_out downstream every
/// term of the weak form cancels: -(p_h, div v_h) = -P int_{∂Ω_side} v_h . n is met by the traction
/// of the end and by the Nitsche consistency term -int_Σ (sigma n) . v_h = P int_Σ v_h . n on the
/// face of the wall, and the CIP and ghost penalties vanish on constants. It lies in the space only
/// if the two sides of the wall own separate dofs (one copy of each vertex per fluid component of
/// its cells, cut/fluid_domain.hpp): a single copy shared across the wall would force one pressure
/// field through it and let fluid cross. So the check is
///   - the flow rates through both ends, relative to the flow rate Q_open that the same pressure
///     difference drives through the open channel (the same mesh, no wall, fitted solver), are below
///     1e-10;
///   - the pressure jump across the wall, the mean p_h over its upstream face minus that over its
///     downstream face, equals P_in - P_out to 1e-8 (round-off of the direct solve).
#include "verification/effort.hpp"
#include "verify/verification.hpp"

namespace wmbp::verification {

/// thin-wall-leak: planar, axisymmetric and 3D channels; quick: the coarse mesh of each, full: two
/// meshes of each.
verify::Report thin_wall_leak(Effort effort = Effort::full);

}  // namespace wmbp::verification
