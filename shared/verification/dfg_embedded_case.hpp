#pragma once
/// Verification of Navier-Stokes on a cut mesh against a published benchmark (issue 3, dfg-2d1):
/// Schäfer & Turek (1996) 2D-1, steady flow at Re = 20 around a cylinder that the background mesh
/// does NOT fit: a gmsh mesh of the empty channel [0, 2.2] x [0, 0.41], refined around the cylinder
/// by a distance field (cells of size D / (10 2^level) within 0.07 of its centre, four times that
/// beyond 0.3, and half of it on the circle of the cylinder, graded at a slope of 1/4 away from
/// it), cut by the level set of the disc of diameter D = 0.1 centred at (0.2, 0.2).
///   rho = 1, mu = 1e-3; inflow u = 4 Um y (H - y) / H^2, Um = 0.3; no-slip walls; do-nothing outlet;
///   Nitsche no-slip on the cylinder (thesis Eq. 3.36); CIP (Eq. 3.32), ghost penalty (Eq. 3.33);
///   Newton from the Stokes solution;
///   c_D, c_L = 2 F / (rho Umean^2 D) with Umean = 0.2 and F the Nitsche flux on the interface
///   (the variational force, flow_functionals.hpp); delta_p = p(0.15, 0.2) - p(0.25, 0.2), the
///   pressure of the cut cells at the front and back points of the cylinder.
/// References (shared/reference/benchmarks.yaml, FeatFlow values of Nabh 1998): c_D 5.57953523384,
/// c_L 0.010618948146, delta_p 0.11752016697. Tolerances: c_D 0.5 %, c_L 5 %, delta_p 1 %.
#include "mesh/simplex_mesh.hpp"
#include "verification/effort.hpp"
#include "verify/verification.hpp"

#include <string>

namespace wmbp::verification {

/// The reference values of benchmarks.yaml.
struct DfgReference {
  static constexpr double drag_coefficient = 5.57953523384;
  static constexpr double lift_coefficient = 0.010618948146;
  static constexpr double pressure_difference = 0.11752016697;  ///< [Pa]
};

struct EmbeddedDfgResult {
  int level;
  mesh::Index cells;
  mesh::Index cut_cells;
  mesh::Index unknowns;
  double drag_coefficient;
  double lift_coefficient;
  double pressure_difference;  ///< [Pa]
  int newton_steps;
  double seconds;  ///< wall time of meshing, cut, assembly and solves [s]
};

/// Meshes, cuts and solves one level.
EmbeddedDfgResult solve_embedded_dfg(int level);

/// One row of the convergence table, with the errors relative to the reference.
std::string embedded_dfg_row(const EmbeddedDfgResult& result);

/// dfg-2d1: levels 0-3 (full; tolerances checked on level 2, about 20 s on an idle 2-core machine)
/// or levels 0-1 (quick, with the tolerances that level 1 reaches).
verify::Report dfg_2d1(Effort effort = Effort::full);

}  // namespace wmbp::verification
