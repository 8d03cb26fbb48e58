#pragma once
/// Verification of the structure solver (issue 5, cantilever-modes): the three lowest bending
/// frequencies of a thin cantilever in vacuum, L / t = 100, clamped at x = 0, of the nearly
/// incompressible membrane material (thesis Table 4.3, nu = 0.49), in plane strain (Cartesian<2>),
/// against Euler-Bernoulli theory with the plane-strain modulus E' = E / (1 - nu^2):
///   f_n = (beta_n L)^2 / (2 pi L^2) sqrt(E' I / (rho A)),  I / A = t^2 / 12,
///   beta_n L = 1.87510, 4.69409, 7.85476.
/// Shear deformation and rotary inertia (Timoshenko) lower f_3 by about 0.15 % at this slenderness,
/// inside the 1 % tolerance. P2 must be within 1 % on 100 x 2 cells; P1 on the same mesh locks
/// (shear and volumetric locking) and its error is reported, not asserted.
#include "verification/effort.hpp"
#include "verify/verification.hpp"

namespace wmbp::verification {

verify::Report cantilever_modes(Effort effort = Effort::full);

}  // namespace wmbp::verification
