#include "pump/pump_history.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace wmbp::pump {

PeriodBalance last_period_balance(std::span<const PumpSample> samples, double period_s) {
  if (samples.size() < 2 || samples.back().time_s - samples.front().time_s < period_s * (1.0 - 1e-9))
    throw std::invalid_argument(fmt::format("pump metrics: the run covers less than one period of {} s", period_s));
  PeriodBalance balance;
  balance.end_s = samples.back().time_s;
  // The first level of the window: the time level closest to t_end − T (runs take an integer number
  // of steps per period, so it lies on that time up to rounding).
  const double start = balance.end_s - period_s;
  std::size_t first = samples.size() - 1;
  while (first > 0 && samples[first - 1].time_s > start - 1e-9 * period_s) --first;
  balance.start_s = samples[first].time_s;
  const double window = balance.end_s - balance.start_s;
  for (std::size_t n = first + 1; n < samples.size(); ++n) {
    const PumpSample& before = samples[n - 1];
    const PumpSample& after = samples[n];
    const double dt = after.time_s - before.time_s;
    balance.mean_outlet_flow_m3_s += 0.5 * dt * (before.outlet_flow_m3_s + after.outlet_flow_m3_s) / window;
    balance.mean_inlet_flow_m3_s += 0.5 * dt * (before.inlet_flow_m3_s + after.inlet_flow_m3_s) / window;
    balance.outlet_volume_m3 += dt * after.outlet_flow_m3_s;
    balance.inlet_volume_m3 += dt * after.inlet_flow_m3_s;
  }
  balance.structure_volume_change_m3 = samples.back().structure_volume_m3 - samples[first].structure_volume_m3;
  balance.fluid_volume_change_m3 = samples.back().fluid_volume_m3 - samples[first].fluid_volume_m3;
  return balance;
}

std::vector<double> mean_outlet_flow_per_period(std::span<const PumpSample> samples, double period_s) {
  std::vector<double> means;
  if (samples.empty()) return means;
  const double start = samples.front().time_s;
  std::size_t end = 0;  // the sample closing the period under way
  for (int k = 1;; ++k) {
    const double period_end = start + k * period_s;
    while (end < samples.size() && samples[end].time_s < period_end - 1e-9 * period_s) ++end;
    if (end == samples.size()) return means;
    means.push_back(last_period_balance(samples.first(end + 1), period_s).mean_outlet_flow_m3_s);
  }
}

LaterPeriods later_periods(std::span<const double> flow_per_period) {
  if (flow_per_period.empty()) throw std::invalid_argument("later periods: no period");
  const auto later = flow_per_period.subspan(flow_per_period.size() / 2);
  const auto [low, high] = std::minmax_element(later.begin(), later.end());
  const double m = double(later.size());
  LaterPeriods result{.first = flow_per_period.size() - later.size() + 1,
                      .last = flow_per_period.size(),
                      .mean = std::accumulate(later.begin(), later.end(), 0.0) / m,
                      .min = *low,
                      .max = *high};
  if (later.size() < 3) return result;
  double squares = 0.0, lagged = 0.0;
  for (std::size_t i = 0; i < later.size(); ++i) {
    const double deviation = later[i] - result.mean;
    squares += deviation * deviation;
    if (i + 1 < later.size()) lagged += deviation * (later[i + 1] - result.mean);
  }
  result.autocorrelation = squares > 0.0 ? std::clamp(lagged / squares, 0.0, 0.9) : 0.0;
  const double rho = result.autocorrelation;
  result.standard_error = std::sqrt(squares / (m - 1.0) / m * (1.0 + rho) / (1.0 - rho));
  return result;
}

void MembraneEnvelope::record(std::span<const double> displacement_m) {
  if (!started_) return;
  if (displacement_m.size() != lower_.size())
    throw std::invalid_argument("membrane envelope: wrong number of displacements");
  for (std::size_t k = 0; k < lower_.size(); ++k) {
    lower_[k] = empty_ ? displacement_m[k] : std::min(lower_[k], displacement_m[k]);
    upper_[k] = empty_ ? displacement_m[k] : std::max(upper_[k], displacement_m[k]);
  }
  empty_ = false;
}

}  // namespace wmbp::pump
