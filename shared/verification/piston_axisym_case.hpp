#pragma once
/// Verification of the unsteady solver with a moving body (issue 4, piston-axisym): a rigid piston
/// (the solid half-space below its face, EMBEDDED in the fixed meridian mesh and re-cut every step)
/// oscillates by the stroke law d(t) = Φ/2 sin(2πft) e_z (thesis Eq. 3.4) in a tube of radius R
/// whose wall r = R is fitted (no-slip) and whose top is open (zero pressure, directional
/// do-nothing backflow stabilisation, since fluid enters there during the return stroke). Blood,
/// Navier-Stokes, BDF2 with semi-implicit convection, Nitsche u = ḋ on the piston face.
///
/// Checks, from rest at the bottom dead centre t = −T/4 over one period:
///   - the volume through the open end during the outward stroke equals the swept volume
///     π R² Φ: |V_out − V_swept| / V_swept < 1e-3 (the flux is that of the discrete continuity
///     equation, so only the time quadrature of the flow rate differs, O((ωΔt)²/12));
///   - the same for the volume drawn back in during the return stroke (the backflow);
///   - the mass balance of every step closes to solver precision (net outflow including the
///     consistent flux ∫ g . n of the piston face).
#include "verification/effort.hpp"
#include "verify/verification.hpp"

namespace wmbp::verification {

verify::Report piston_axisym(Effort effort = Effort::full);

}  // namespace wmbp::verification
