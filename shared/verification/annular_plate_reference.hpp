#pragma once
/// Axisymmetric free vibration of a thin annular Kirchhoff plate, inner radius b, outer radius a:
///   D nabla^4 w + rho h w_tt = 0,  D = E h^3 / (12 (1 - nu^2)),
/// with w = W(r) cos(omega t) and k^4 = rho h omega^2 / D:
///   W = A J0(k r) + B Y0(k r) + C I0(k r) + E K0(k r).
/// Edge conditions at r = b and r = a (two each):
///   clamped: W = 0, W' = 0;
///   free:    M_r = -D (W'' + nu W' / r) = 0,  V_r = -D d/dr (W'' + W' / r) = 0,
/// give a 4x4 linear system whose determinant vanishes at the eigenvalues
///   lambda^2 = (k a)^2 = omega a^2 sqrt(rho h / D)
/// (Leissa, Vibration of Plates, NASA SP-160, 1969, §2.2). The roots are bracketed by a scan in
/// k a and refined by bisection.
#include <vector>

namespace wmbp::verification {

enum class PlateEdge { clamped, free };

/// The `count` lowest axisymmetric eigenvalues lambda^2 = omega a^2 sqrt(rho h / D), ascending,
/// for b / a = `radius_ratio` in (0, 1) and Poisson's ratio nu.
std::vector<double> annular_plate_eigenvalues(double radius_ratio, double poisson, PlateEdge inner, PlateEdge outer,
                                              int count);

}  // namespace wmbp::verification
