#pragma once
/// Verification of the unfitted Poisson problem (issue 3, poisson-unfitted-{2d,axisym,3d}): the
/// fluid is the inside of a circle or sphere that the structured background mesh does not fit,
/// with Nitsche Dirichlet data and ghost penalty (unfitted_poisson.hpp); in poisson-unfitted-sector
/// (issue 7) a 120-degree sector of a cylinder with its symmetry planes, less an embedded ball that
/// crosses one of them. In each, a smooth manufactured solution; a refinement sequence whose L2 and
/// H1 errors over Ω_h must converge at the rates of P1, 2 and 1 (asserted within 0.15 on the finest
/// pair of meshes). The errors are measured on the discrete domain Ω_h against the exact solution,
/// with the exact solution as interface (and boundary) data, so that the geometric error of Ω_h does
/// not enter.
#include "verification/effort.hpp"
#include "verify/verification.hpp"

namespace wmbp::verification {

/// The penalties of the cases [-].
inline constexpr double poisson_nitsche_penalty = 20.0;
inline constexpr double poisson_ghost_penalty = 0.1;

/// poisson-unfitted-2d: disc of radius 0.77 in [-1, 1]^2, u = sin(2x + 0.5) cos(1.5y - 0.2).
verify::Report poisson_unfitted_2d(Effort effort = Effort::full);
/// poisson-unfitted-axisym: ball of radius 0.77 centred on the axis, meridian mesh [0, 1] x [-1, 1],
/// the axis a natural boundary; u = cos(2r) sin(1.5z + 0.3), smooth in 3D (even in r).
verify::Report poisson_unfitted_axisym(Effort effort = Effort::full);
/// poisson-unfitted-3d: ball of radius 0.77 in [-1, 1]^3, u = sin(2x + 0.5) cos(1.5y - 0.2) e^(z/2).
verify::Report poisson_unfitted_3d(Effort effort = Effort::full);
/// poisson-unfitted-sector: the sector 0 <= θ <= 2π/3, r <= 1, |z| <= 1/2 of a cylinder, meshed
/// by gmsh (unstructured tetrahedra), its planes symmetry planes (∂u/∂n = 0, natural), less a ball
/// of radius 0.3 centred on the plane θ = 0; Nitsche data on the ball and on wall, bottom and top;
/// u = cos(2r) sin(1.5z + 0.3) + (x^3 - 3xy^2) e^(z/2), whose normal derivative vanishes on both planes.
verify::Report poisson_unfitted_sector(Effort effort = Effort::full);

}  // namespace wmbp::verification
