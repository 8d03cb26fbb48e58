#pragma once
/// Verification of unsteady Navier-Stokes on a cut mesh against a published benchmark (issue 4,
/// dfg-2d2): Schäfer & Turek (1996) 2D-2, periodic vortex shedding at Re = 100 behind a cylinder
/// that the background mesh does NOT fit. The channel [0, 2.2] x [0, 0.41] is meshed by gmsh without
/// the cylinder, refined around it (h = D / n within 0.07 of its centre, growing to 6 h
/// beyond 0.3) and along its wake (2 h in [0.1, 1.2] x [0.08, 0.33]), and cut by the level set of
/// the disc of diameter D = 0.1 centred at (0.2, 0.2).
///   rho = 1, mu = 1e-3; inflow u = 4 Um y (H - y) / H^2, Um = 1.5 (Umean = 1, Re = Umean D / nu = 100);
///   no-slip walls; do-nothing outlet with directional backflow stabilisation; Nitsche no-slip on
///   the cylinder (thesis Eq. 3.36); CIP (Eq. 3.32) with the pressure weight γ_p = 0.01, the low
///   end of the thesis's range (the core's 0.05 damps the lift; below), ghost penalty (Eq. 3.33); BDF2 with
///   semi-implicit convection (unsteady_flow_solver.hpp), from u(0) = the inflow profile.
/// The flow is symmetric up to the channel's slight asymmetry (0.2 vs 0.21) and would take many
/// seconds to start shedding on its own. During the first second the cylinder therefore spins with
/// the surface speed Umean/2 sin(pi t), a perturbation that starts the street; the periodic state that
/// follows does not depend on it, and only the periods after t = end_time - periods T are analysed.
///   c_D, c_L = 2 F / (rho Umean^2 D) with F the Nitsche flux on the interface (flow_functionals.hpp);
///   St = D f / Umean with f the frequency of c_L (signal_analysis.hpp: upward crossings of the
///   mean over whole periods); c_D max, c_L max over the last complete lift periods (parabolic peaks).
/// References (shared/reference/benchmarks.yaml, dfg_2d2, the 1996 bounds): c_D max in [3.22, 3.24],
/// c_L max in [0.99, 1.01], St in [0.295, 0.305]; FeatFlow's finest values 3.22739, 0.98658, 0.3018.
#include "mesh/simplex_mesh.hpp"
#include "verification/effort.hpp"
#include "verification/signal_analysis.hpp"
#include "verify/verification.hpp"

#include <string>

namespace wmbp::verification {

/// The bounds of benchmarks.yaml dfg_2d2, as the midpoint and half-width of each interval, and
/// FeatFlow's c_L max (its c_D max, 3.22739, lies inside its interval).
struct Dfg2d2Reference {
  static constexpr double drag_max = 3.23, drag_max_half_width = 0.01;
  static constexpr double lift_max = 1.00, lift_max_half_width = 0.01;
  static constexpr double lift_max_featflow = 0.98658;  ///< outside [0.99, 1.01]
  static constexpr double strouhal = 0.300, strouhal_half_width = 0.005;
};

struct Dfg2d2Settings {
  int cells_per_diameter = 16;  ///< n: h = D / n at the cylinder
  double time_step = 0.01;   ///< [s]
  double end_time = 8.0;     ///< [s]
  int periods = 3;           ///< lift periods analysed at the end
};

struct Dfg2d2Result {
  Dfg2d2Settings settings;
  mesh::Index cells = 0;
  mesh::Index cut_cells = 0;
  mesh::Index unknowns = 0;
  int steps = 0;
  double strouhal = 0.0;
  double drag_max = 0.0;
  double lift_max = 0.0;
  double lift_min = 0.0;
  /// |c_L max - c_L max one period earlier| / (c_L max - c_L min): how periodic the end is.
  double lift_amplitude_drift = 0.0;
  TimeSeries drag;  ///< c_D(t)
  TimeSeries lift;  ///< c_L(t)
  double seconds = 0.0;  ///< wall time of meshing, cutting and time stepping [s]
};

/// Meshes, cuts and integrates one setting.
Dfg2d2Result solve_dfg_2d2(const Dfg2d2Settings& settings);

/// One row of the results table.
std::string dfg_2d2_row(const Dfg2d2Result& result);

/// dfg-2d2: full, h = D/24 at the cylinder (16834 cells) at Δt = 0.005 s up to t = 8 s: St and
/// c_D max checked against the 1996 bounds, c_L max within 2 % of FeatFlow's value (the 1996
/// interval [0.99, 1.01] does not contain FeatFlow's converged 0.98658), and successive c_L maxima
/// within 1e-3 of the amplitude (a periodic state); quick, h = D/8 (1932 cells) at Δt = 0.02 s up
/// to t = 4 s: the street has started (c_L max within 50 % of 1) at a Strouhal number within 15 %
/// of 0.3. Wall times on the 2-core machine: full 7.8 min (with one other run), quick 13 s.
/// With γ_p = 0.01 (Δt = 0.005 s; percentages against FeatFlow's values):
///   h = D/16 (C 1.2): St 0.2978, c_D max 3.3023 (+2.3 %), c_L max 0.9639 (-2.3 %);
///   h = D/24 (C 1.8): St 0.3015, c_D max 3.2278 (+0.01 %), c_L max 0.9744 (-1.2 %)  (the check);
///   h = D/16, Δt = 0.0025 s: St 0.2970, c_D max 3.2947, c_L max 0.9480 (the lift falls with Δt, as below).
/// The errors on the way there, with the core's γ_p = 0.05 (the force functional is not one of
/// them, the Nitsche flux being the reaction of the step to round-off, flow_functionals.hpp;
/// Courant number U_max Δt / h at the cylinder):
///   h = D/16, Δt = 0.01 s  (C 2.4): St 0.2981, c_D max 3.3238 (+3.0 %), c_L max 0.9901 (+0.4 %);
///   h = D/16, Δt = 0.005 s (C 1.2): St 0.2958, c_D max 3.2936 (+2.1 %), c_L max 0.9225 (-6.5 %);
///   h = D/24, Δt = 0.01 s  (C 3.6): St 0.3036, c_D max 3.2542 (+0.8 %), c_L max 1.0199 (+3.4 %)
///                                   (up to t = 7 s);
///   h = D/24, Δt = 0.005 s (C 1.8): St 0.3008, c_D max 3.2230 (-0.1 %), c_L max 0.9583 (-2.9 %).
/// Percentages against FeatFlow's 3.22739 and 0.98658. c_D max converges: Richardson in Δt (BDF2)
/// gives 3.284 at D/16 and 3.213 at D/24 (+1.7 % and -0.5 %), as the steady 2D-1 c_D on the same
/// meshes (+0.98 % at D/16, +0.19 % at D/24, +0.06 % at D/32). c_L max does not yet: it falls as Δt
/// halves (the larger steps' error raises the lift's amplitude), and the Δt -> 0 limits, 0.900 at D/16
/// and 0.938 at D/24 (-8.8 % and -4.9 %), approach FeatFlow's value only slowly in h: the level-1
/// c_L max inside the 1996 interval was the time-step error cancelling the mesh error.
verify::Report dfg_2d2(Effort effort = Effort::full);

}  // namespace wmbp::verification
