#pragma once
/// The time history of a pump run and the metrics taken from it, the same at every fidelity
/// (axisymmetric, sector, full 3D): flow rates through the ports, the membrane sensors, the volume
/// balance over the last period and the time-averaged flow rate of thesis Eq. (4.1). SI units.
#include <array>
#include <optional>
#include <span>
#include <vector>

namespace wmbp::pump {

/// The membrane sensors of thesis Fig. 4.8, on the mid-plane at rest: leading edge (the tip, at the
/// central orifice), a midpoint and the trailing edge (at the holder).
inline constexpr std::array<const char*, 3> sensor_names{"leading_edge", "midpoint", "trailing_edge"};

/// One time level of a run.
struct PumpSample {
  double time_s = 0.0;
  double inlet_flow_m3_s = 0.0;    ///< into the pump through the inlet
  double outlet_flow_m3_s = 0.0;   ///< out of the pump through the outlet
  double holder_displacement_m = 0.0;  ///< φ(t)
  double structure_volume_m3 = 0.0;    ///< V_s, the membrane's volume as the fluid sees it (its deformed boundary)
  double fluid_volume_m3 = 0.0;        ///< of the cut fluid domain
  std::array<double, 3> sensor_displacement_m{};  ///< axial displacement of the sensors
  double contact_force_N = 0.0;        ///< magnitude of the contact force on the membrane
  double contact_area_m2 = 0.0;        ///< active contact area
};

/// The balance of the last full period [t_end − T, t_end].
struct PeriodBalance {
  double start_s = 0.0, end_s = 0.0;
  /// (1/T) ∫ Q dt by the trapezoidal rule over the time levels (thesis Eq. 4.1) [m^3/s].
  double mean_outlet_flow_m3_s = 0.0, mean_inlet_flow_m3_s = 0.0;
  /// Σ Δt Q^{n+1} over the steps of the period: the scheme's own balance (BDF1 moves the fluid
  /// volume by Δt Q^{n+1} in the step to t^{n+1}) [m^3].
  double inlet_volume_m3 = 0.0, outlet_volume_m3 = 0.0;
  double structure_volume_change_m3 = 0.0;  ///< ΔV_s
  double fluid_volume_change_m3 = 0.0;      ///< ΔV_f of the cut domain
  /// V_out − V_in − ΔV_s: zero for exact mass conservation with rigid bodies of constant volume [m^3].
  double imbalance_m3() const { return outlet_volume_m3 - inlet_volume_m3 - structure_volume_change_m3; }
};

/// The balance over the last `period_s` of `samples` (ascending in time, the first at the start of
/// the run). Throws std::invalid_argument if the samples span less than one period.
PeriodBalance last_period_balance(std::span<const PumpSample> samples, double period_s);

/// The trapezoidal mean outflow (thesis Eq. 4.1) of every full period [kT, (k+1)T] from the first
/// sample on [m^3/s]: how the flow settles from the start of a run to its periodic state. Empty if
/// the samples span less than one period.
std::vector<double> mean_outlet_flow_per_period(std::span<const PumpSample> samples, double period_s);

/// The flow of the later half of a run's periods (the last ceil(n/2) of n, counted from 1). The
/// settled flow of the pump need not be periodic: it scatters from period to period (the flat
/// design at H = 50 mmHg by ±19 % over 25 periods, axisym/README.md), and what a run can give is
/// a time mean with a statistical error. The standard error treats the periods' flows as a
/// stationary series with lag-1 autocorrelation rho (an AR(1) process):
///   SE = s / sqrt(m) * sqrt((1 + rho) / (1 - rho)),
/// s the sample standard deviation of the m periods, rho their lag-1 autocorrelation coefficient
/// clipped to [0, 0.9] (a negative estimate is not trusted to shrink the error; near 1 the series
/// is still drifting and the error is only a lower bound).
struct LaterPeriods {
  std::size_t first = 0, last = 0;  ///< periods, counted from 1
  double mean = 0.0, min = 0.0, max = 0.0;
  /// Empty for fewer than 3 periods, which give no estimate of rho.
  std::optional<double> standard_error;
  double autocorrelation = 0.0;  ///< rho as clipped
};

/// The statistics above of `flow_per_period` (any unit; the results have it). Throws
/// std::invalid_argument if it is empty.
LaterPeriods later_periods(std::span<const double> flow_per_period);

/// Minimum and maximum of the axial displacement of points along the membrane over a time window
/// (the membrane envelope of thesis Fig. 4.9).
class MembraneEnvelope {
 public:
  /// The envelope of `n_points` points; record() before start() is ignored.
  explicit MembraneEnvelope(std::size_t n_points) : lower_(n_points, 0.0), upper_(n_points, 0.0) {}

  /// Starts a new window (forgetting what was recorded).
  void start() { started_ = true, empty_ = true; }
  /// Adds the axial displacements of the points at one time level [m].
  void record(std::span<const double> displacement_m);

  bool empty() const { return empty_; }
  const std::vector<double>& lower() const { return lower_; }
  const std::vector<double>& upper() const { return upper_; }

 private:
  std::vector<double> lower_, upper_;
  bool started_ = false, empty_ = true;
};

}  // namespace wmbp::pump
