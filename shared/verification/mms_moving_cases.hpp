#pragma once
/// Verification of the unsteady solver in space and time together (issue 4, mms-moving-2d and
/// mms-moving-axisym): manufactured solutions on a domain bounded by a moving body, a disc
/// (2D) or a sphere on the axis (axisymmetric) translating by 0.15 sin(2πt) through the fixed
/// background mesh of the unit square, re-cut every step, with Nitsche u = u_exact on its surface,
/// strong u = u_exact on three sides of the box and the exact traction σ(u, p) n on the fourth (so
/// that the pressure is determined). The body force is that of the exact fields (Navier-Stokes,
/// rho = 1, mu = 0.1):
///   2D        u = g(t) (sin πx cos πy, −cos πx sin πy),  p = g(t) cos πx cos πy,
///   axisym    u = g(t) (−r cos πz, (2/π) sin πz),        p = g(t) cos πr cos πz,
/// with g(t) = 1 + sin(2πt) / 2, both divergence free (the axisymmetric one with the hoop term).
/// h and Δt = h/4 are refined together up to t = 0.5; the L2 velocity error over Ω_h(t = 0.5) must
/// decrease at rate >= 1.8 with BDF2 and >= 0.9 with BDF1 (semi-implicit convection).
#include "verification/effort.hpp"
#include "verify/verification.hpp"

namespace wmbp::verification {

verify::Report mms_moving_2d(Effort effort = Effort::full);
verify::Report mms_moving_axisym(Effort effort = Effort::full);

}  // namespace wmbp::verification
