#pragma once
/// Verification of the axisymmetric structure solver (issue 5, annular-plate-axisym): the two lowest
/// axisymmetric bending modes of a thin annular plate, b / a = 0.5, a / h = 100, clamped at the
/// outer edge r = a and free at the inner edge r = b, modelled as an axisymmetric solid (meridian
/// section [b, a] x [0, h], hoop strain u_r / r) of the membrane material (thesis Table 4.3,
/// nu = 0.49), against Kirchhoff plate theory:
///   lambda^2 = omega a^2 sqrt(rho h / D),  D = E h^3 / (12 (1 - nu^2)),
/// the roots of the Bessel-function characteristic equation (annular_plate_reference.hpp).
/// P2 must be within 2 % for both modes.
#include "verification/effort.hpp"
#include "verify/verification.hpp"

namespace wmbp::verification {

verify::Report annular_plate_axisym(Effort effort = Effort::full);

}  // namespace wmbp::verification
