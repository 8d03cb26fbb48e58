#pragma once
/// Verification that a body moving through the background mesh does not make its force history
/// spike (issue 4, moving-cylinder-smoothness). As a cut body moves, background cells become
/// covered and uncovered every few steps; the dof map changes and the history is carried across by
/// the transfer of thesis Eq. (3.39) (cut/field_transfer.hpp). A poor transfer shows as spikes in
/// the drag at the rate at which the interface crosses mesh vertices, U / h, far above the rate
/// D / U at which the physical drag changes.
///
/// Scene: a cylinder of diameter D = 0.1 in a channel [0, 2] x [0, 0.41], fluid rho = 1, mu = 5e-3.
/// Two runs, Galilean equivalents up to the distance of the channel's ends, on the same gmsh
/// background mesh (h = D / (5 2^level) along the path y in [0.105, 0.305], x in [0.2, 1.7], 4 h
/// elsewhere):
///   moving  the cylinder, centred at (0.35, 0.205) at t = 0, is carried at the speed V(t) through
///           fluid at rest, V(t) = U (1 - cos(pi t / t_r)) / 2 for t < t_r = 0.25 s, then U = 1
///           (Re = U D rho / mu = 20); Nitsche no-slip with the body's velocity (moving_wall);
///           no-slip walls and right end (the fluid ahead at rest: no net flux through the channel,
///           which a do-nothing end would let the cylinder drive like a leaky piston), do-nothing
///           left end with directional backflow stabilisation;
///   at rest the cylinder stays at (0.8, 0.205) in the cylinder's frame: walls and the right end
///           move at -V(t) (strong), the left end is do-nothing (backflow-stabilised), and the
///           frame's acceleration enters as the body force -rho V'(t) e_x.
/// BDF2 with semi-implicit convection, Δt such that the cylinder moves h/2 per step at speed U.
/// The drag is -F_x (Nitsche flux, flow_functionals.hpp) in both, which is also the reaction of the
/// step's residual on the interface cells (time derivative and convection included; the two agree
/// to 3e-15 in every step of the moving run). Over the window t in
/// [0.5 s, end] (after the start-up) the high-frequency content (signal_analysis.hpp) is the RMS of
/// the drag's Fourier components above f_c = 2 U / D = 20 Hz (the drag changes on the time D / U it
/// takes to move one diameter; the interface crosses vertices at U / h = 50 2^level Hz) relative to
/// the mean drag.
#include "mesh/simplex_mesh.hpp"
#include "verification/effort.hpp"
#include "verification/signal_analysis.hpp"
#include "verify/verification.hpp"

#include <string>

namespace wmbp::verification {

enum class CylinderFrame {
  moving,   ///< the cylinder moves through the background mesh and the fluid at rest
  at_rest,  ///< the cylinder's frame: the far field moves at -V(t)
};

struct MovingCylinderSettings {
  int level = 1;          ///< h = D / (5 2^level) along the path
  double end_time = 0.9;  ///< [s]
  CylinderFrame frame = CylinderFrame::moving;
};

struct MovingCylinderResult {
  MovingCylinderSettings settings;
  mesh::Index cells = 0;
  double time_step = 0.0;  ///< [s]
  int steps = 0;
  /// Steps in which cells were covered or uncovered (some previous dof dropped or some current dof
  /// extended), and the largest number of extension layers of a step (2 or more: extrapolation).
  int steps_with_cover_changes = 0;
  int max_extension_layers = 0;
  TimeSeries drag;  ///< -F_x(t) [N/m]
  HighFrequencyContent high_frequency;
  double seconds = 0.0;  ///< wall time [s]
};

/// Start of the analysed window [s] and the cutoff frequency [Hz].
inline constexpr double moving_cylinder_window_start = 0.5;
inline constexpr double moving_cylinder_cutoff_hz = 20.0;

/// Meshes, cuts and integrates one run.
MovingCylinderResult solve_moving_cylinder(const MovingCylinderSettings& settings);

/// moving-cylinder-smoothness: both frames up to t = 0.9 s on level 1 (full) or level 0 (quick);
/// the high-frequency fraction must stay below 1 % of the mean drag for the moving run and 1e-5
/// for the run at rest, and the mean drags must agree within 2 %. Measured (moving / at rest):
/// level 0 8.8e-3 / 1.2e-6, mean drags 0.2223 / 0.2240 N/m, 23 s for both runs; level 1 8.3e-3 /
/// 8.7e-7, 0.1921 / 0.1924 N/m, 5.4 min (wall times on the 2-core machine). The ripple of the
/// moving run does not shrink with h at a fixed h/2 per step. Since the force is the reaction of
/// the step, the ripple is in the discrete solution on the moving cut, not in the functional; on
/// level 0 it grows as the step shrinks and levels off: 4.1e-3, 8.8e-3, 1.27e-2, 1.42e-2 at h,
/// h/2, h/4, h/8 per step (not an instability in 1/Δt).
verify::Report moving_cylinder_smoothness(Effort effort = Effort::full);

}  // namespace wmbp::verification
