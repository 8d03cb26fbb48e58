#pragma once
/// Verification of the drag on an embedded body (issue 3, stokes-sphere-axisym): Stokes flow past a
/// rigid sphere of radius a on the axis of a long circular tube of radius R, in the axisymmetric
/// solver with the sphere EMBEDDED (the level set |x| - a cuts a gmsh meridian mesh refined around
/// the sphere but not fitted to it; Nitsche no-slip on it, thesis Eq. 3.36). The reference is a sphere translating at U along the axis of
/// a tube filled with fluid at rest, whose drag is Stokes' drag times the wall-correction factor of
/// Haberman & Sayre (1958, David Taylor Model Basin Report 1143, rigid sphere on the axis):
///   F = 6 pi mu a U K(lambda),  lambda = a / R,
///   K = (1 - 0.75857 lambda^5) / (1 - 2.1050 lambda + 2.0865 lambda^3 - 1.7068 lambda^5
///                                 + 0.72603 lambda^6).
/// At lambda = 1/4 it agrees with Bohlin's (1960) series to 2e-4, far inside the 1 % tolerance.
/// Frame: the sphere at rest, the tube wall and the fluid far away moving at -U e_z, which is the
/// reference problem seen from the sphere (the Stokes equations are Galilean invariant with
/// convection off): u = -U e_z strongly on the wall r = R and on the upstream end z = +Z, do-nothing
/// on the downstream end z = -Z, where the disturbance of the sphere has decayed like
/// exp(-4.47 |z| / R) (the slowest Stokes eigenmode of a tube) to below 1e-8 at Z = 4 R.
/// The drag is the Nitsche flux on the interface (flow_functionals.hpp), of the full revolution.
#include "verification/effort.hpp"
#include "verify/verification.hpp"

namespace wmbp::verification {

/// K(lambda) of Haberman & Sayre (1958) for a rigid sphere on the axis of a cylinder [-].
double haberman_sayre_wall_factor(double radius_ratio);

verify::Report stokes_sphere_axisym(Effort effort = Effort::full);

}  // namespace wmbp::verification
