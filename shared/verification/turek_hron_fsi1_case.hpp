#pragma once
/// Verification of the monolithic FSI step (issue 5, turek-hron-fsi1): the steady benchmark FSI1
/// of Turek & Hron (2006), an elastic beam behind a fixed cylinder in a channel flow at Re = 20,
/// 2D planar. The fluid lives on a gmsh background mesh that fits neither the cylinder nor the
/// beam: both cut it, the cylinder as a fixed level set, the beam as the surface of its own P2
/// Lagrangian mesh (plane strain, linear elasticity: the benchmark's St. Venant-Kirchhoff solid
/// at a tip rotation of 2e-3). The thesis's scheme (BDF1 fluid, backward structure, explicit
/// geometric coupling, Nitsche alpha = 1) marches to the steady state; the tip displacement of
/// point A and the drag and lift on cylinder and beam are checked against the literature bounds
/// of benchmarks.yaml (full: levels 0 to 3, checked on level 3, 28 min and 8.2 GB in all; quick:
/// level 0 with the bounds widened by 10 %). Measured (ux_A with the foreshortening, uy_A, drag,
/// lift): level 1 2.308e-5, 7.62e-4, 14.36, 0.761; level 2 2.285e-5, 8.13e-4, 14.31, 0.759;
/// level 3 2.275e-5, 8.26e-4, 14.30, 0.758.
#include "verification/effort.hpp"
#include "verify/verification.hpp"

namespace wmbp::verification {

struct TurekHronResult {
  int level;
  int cells;            ///< of the background mesh
  long unknowns;        ///< of the monolithic system
  int steps;
  double ux_a;          ///< displacement of A = (0.6, 0.2) [m], mean over the steady window
  /// ½∫(∂u_y/∂x)² dx along the centreline at the last step [m]: the axial displacement of A that
  /// the benchmark's nonlinear solid adds (minus) to the linear one's
  double foreshortening;
  double uy_a;          ///< of A, as ux_a
  double drag, lift;    ///< on cylinder and beam [N/m], mean over the steady window
  double drift;         ///< relative difference of the means of uy_A over the window's halves
  double range_uy;      ///< relative range of uy_A over the window (the limit cycle of the cut)
  double seconds;
};

/// The steady state on refinement level `level` (h = 0.01 / 2^level near the bodies).
TurekHronResult solve_turek_hron_fsi1(int level);

verify::Report turek_hron_fsi1(Effort effort = Effort::full);

}  // namespace wmbp::verification
