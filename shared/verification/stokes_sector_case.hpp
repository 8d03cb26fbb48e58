#pragma once
/// Verification of the cut planes of the 120-degree sector (issue 7, stokes-sector-vs-axisym):
/// axisymmetric Stokes flow computed in the 3D sector equals the axisymmetric solution within the
/// discretisation error. The flow is driven by a pressure drop dp through a circular pipe of
/// radius R and length L = 3 R past a sphere of radius a = R / 2 on the axis at mid-length, so that
/// it depends on r and z. The sphere is EMBEDDED in both solvers (the level set |x - x_c| - a cuts
/// meshes that do not fit it; Nitsche no-slip on it, thesis Eq. 3.36), and in the sector the cut
/// cells of the sphere touch both cut planes. Both solve the same continuous Stokes problem (blood
/// viscosity):
///   inlet z = 0:   p = dp (traction -dp n), zero tangential velocity,
///   outlet z = L:  p = 0, zero tangential velocity,
///   wall r = R:    no-slip, strong (fitted),
///   sphere:        no-slip, Nitsche,
/// and in the sector 0 <= theta <= 2 pi / 3 the cut planes are symmetry planes, thesis Eq. (3.8):
/// u . n = 0 and zero tangential traction, by Nitsche (physics::weak_slip). The flow rate and the
/// drag are outputs of dp, so that they test the solution.
///
/// Reference: the axisymmetric cut-FEM solution (fem::Axisymmetric) on a structured meridian grid
/// of R / 48 (quick) or R / 128 (full), whose own error (flow rate -0.3 % and -0.04 % by
/// Richardson) is a few percent of the sector's on its finest mesh. Sector: fem::Cartesian<3> on
/// unstructured gmsh tetrahedra of size R / n of the wedge revolved from the meridian by
/// OpenCASCADE (tags inlet, outlet, wall, cut_plane_start, cut_plane_end). Compared against the
/// reference's velocity rotated into 3D, u = u_r (cos theta, sin theta, 0) + u_z e_z, read at
/// (r, z) = (|x_1, x_2|, x_3) in the meridian mesh (physics::sample_flow; zero, the velocity of the
/// sphere and the wall, where (r, z) lies outside the meridian's discrete fluid):
///   - ||u_sector - u_axisym||_L2 / ||u_axisym||_L2 over the sector's fluid converges at the P1
///     rate 2 (within 0.4 on the finest pair; rates in h = (|Omega_bg| / cells)^(1/3) scatter on the
///     non-nested meshes: 1.73, 1.77, 1.56, 1.95 for n = 6, 8, 12, 16, 24);
///   - 3 x the sector's drag on the sphere and 3 x its flow rate against the axisymmetric ones,
///     within twice their measured error constants (stokes_sector_case.cpp);
///   - ||u . n||_L2 / ||u||_L2 on the cut planes (zero exactly) is below 1 (R / h)^-2 (measured
///     0.45 (R / h)^-2, 8e-4 at n = 24);
///   - the whole pipe (360 degrees, no cut planes) meshed with the same size R / n is no closer to
///     the axisymmetric solution: the sector's difference is at most 1.2 times the whole pipe's
///     (measured 0.95, 0.92, 0.97 at n = 8, 12, 16, in the drag and flow rate alike), so the
///     sector's error is the 3D discretisation error and the cut planes add none of their own.
/// Quick: n = 6, 8, 12 and the whole pipe at n = 8, 7 s. Full: n = 6 to 24 (147k unknowns) and the
/// whole pipe at n = 12, 80 s and 5 GB (UMFPACK on the 3D systems).
#include "verification/effort.hpp"
#include "verify/verification.hpp"

namespace wmbp::verification {

verify::Report stokes_sector_vs_axisym(Effort effort = Effort::full);

}  // namespace wmbp::verification
