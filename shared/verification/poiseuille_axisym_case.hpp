#pragma once
/// Verification of the axisymmetric flow solver on a cut mesh (issue 3, poiseuille-axisym):
/// Hagen-Poiseuille flow in a pipe of radius R whose wall is EMBEDDED: the meridian background mesh
/// extends two cells beyond the wall, which the level set r - R cuts through a column of cells at
/// 0.37 of their width (R / h = n + 0.37 on every level, a generic cut repeated self-similarly so
/// that the observed rate is that of h alone), with Nitsche no-slip on it (thesis Eq. 3.36). Pressures P_in, P_out with u_r = 0 at the fluid parts of the inlet and
/// outlet; the axis carries u_r = 0. Stokes, blood properties. The exact solution
///   u_z = G (R^2 - r^2) / (4 mu),  Q = pi R^4 G / (8 mu),  G = (P_in - P_out) / L,
/// is quadratic, so P1-P1 does not reproduce it: the flow rate must be within 0.5 % on a moderate
/// mesh and the velocity L2 error over Ω_h must converge at rate 2 (within 0.15).
#include "verification/effort.hpp"
#include "verify/verification.hpp"

namespace wmbp::verification {

verify::Report poiseuille_axisym(Effort effort = Effort::full);

}  // namespace wmbp::verification
