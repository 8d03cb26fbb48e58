// Pump metrics from a time history (shared/pump/pump_history) and the prescribed holder motion
// (operating_point.hpp), against closed forms:
//   - Q(t) = Q0 + A sin(2 pi f t) sampled at N steps per period: the trapezoidal mean over the last
//     period (thesis Eq. 4.1) is Q0 exactly (the trapezoidal rule integrates a periodic sine exactly);
//   - the rectangle-rule volumes Σ Δt Q^{n+1} of a linear ramp differ from the exact integral by
//     Δt/2 (Q_end − Q_start), the BDF1 lag the run's balance carries;
//   - the ramped motion's velocity is the derivative of its displacement (checked by a central
//     difference), and the unramped motion is Φ/2 sin(2 pi f t);
//   - the later periods' mean and standard error: by hand on short series, and against the spread
//     of the means of many AR(1) series (Monte Carlo).
#include "pump/operating_point.hpp"
#include "pump/pump_history.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

namespace wmbp::pump {
namespace {

constexpr double pi = std::numbers::pi;

std::vector<PumpSample> sampled(double period, int steps_per_period, int periods, auto inlet, auto outlet) {
  std::vector<PumpSample> samples;
  const double dt = period / steps_per_period;
  for (int n = 0; n <= steps_per_period * periods; ++n) {
    const double t = n * dt;
    samples.push_back({.time_s = t, .inlet_flow_m3_s = inlet(t), .outlet_flow_m3_s = outlet(t)});
  }
  return samples;
}

TEST(PumpHistory, TrapezoidalMeanOfAPeriodicFlowIsItsMean) {
  const double period = 1.0 / 120.0, mean = 3e-5, amplitude = 2e-4;
  const auto oscillating = [&](double t) { return mean + amplitude * std::sin(2 * pi * t / period + 0.3); };
  const auto samples = sampled(period, 42, 3, oscillating, oscillating);
  const PeriodBalance balance = last_period_balance(samples, period);
  EXPECT_NEAR(balance.start_s, 2 * period, 1e-15);
  EXPECT_NEAR(balance.end_s, 3 * period, 1e-15);
  EXPECT_NEAR(balance.mean_outlet_flow_m3_s, mean, 1e-12 * amplitude);
  EXPECT_NEAR(balance.mean_inlet_flow_m3_s, mean, 1e-12 * amplitude);
  // Periodic signal: the rectangle rule equals the trapezoidal one.
  EXPECT_NEAR(balance.outlet_volume_m3, mean * period, 1e-12 * amplitude * period);
}

TEST(PumpHistory, RectangleRuleVolumesCarryTheHalfStepLag) {
  const double period = 0.02, slope = 1e-3;
  const int steps = 40;
  const auto ramp = [&](double t) { return slope * t; };
  const auto samples = sampled(period, steps, 2, ramp, [](double) { return 0.0; });
  const PeriodBalance balance = last_period_balance(samples, period);
  const double exact = 0.5 * slope * ((2 * period) * (2 * period) - period * period);
  const double dt = period / steps;
  EXPECT_NEAR(balance.inlet_volume_m3, exact + 0.5 * dt * slope * period, 1e-15);
  EXPECT_NEAR(balance.mean_inlet_flow_m3_s * period, exact, 1e-15);
  EXPECT_NEAR(balance.imbalance_m3(), -balance.inlet_volume_m3, 1e-18);
}

TEST(PumpHistory, FlowPerPeriodFollowsASettlingMean) {
  // Q(t) = Q0 + s t + A sin(2 pi t / T): the mean over [kT, (k+1)T] is Q0 + s (k + 1/2) T, exactly by
  // the trapezoidal rule (linear part and periodic part); a last partial period is not counted.
  const double period = 1.0 / 120.0, mean = 3e-5, slope = 1e-3, amplitude = 2e-4;
  const auto settling = [&](double t) { return mean + slope * t + amplitude * std::sin(2 * pi * t / period + 0.3); };
  std::vector<PumpSample> samples = sampled(period, 42, 4, settling, settling);
  samples.push_back({.time_s = samples.back().time_s + period / 42});
  const std::vector<double> means = mean_outlet_flow_per_period(samples, period);
  ASSERT_EQ(means.size(), 4u);
  for (std::size_t k = 0; k < means.size(); ++k)
    EXPECT_NEAR(means[k], mean + slope * (k + 0.5) * period, 1e-12 * amplitude) << "period " << k + 1;
  EXPECT_TRUE(mean_outlet_flow_per_period(std::span(samples).first(20), period).empty());
}

TEST(PumpHistory, RejectsLessThanOnePeriod) {
  const auto samples = sampled(0.02, 10, 1, [](double) { return 0.0; }, [](double) { return 0.0; });
  EXPECT_THROW(last_period_balance(std::span(samples).first(5), 0.02), std::invalid_argument);
}

TEST(PumpHistory, EnvelopeIsTheRangeOverItsWindow) {
  MembraneEnvelope envelope(2);
  envelope.record(std::vector{5.0, 5.0});  // before start(): ignored
  envelope.start();
  for (const double t : {0.0, 0.25, 0.5, 0.75}) envelope.record(std::vector{std::sin(2 * pi * t), -2.0 * t});
  EXPECT_NEAR(envelope.lower()[0], -1.0, 1e-15);
  EXPECT_NEAR(envelope.upper()[0], 1.0, 1e-15);
  EXPECT_NEAR(envelope.lower()[1], -1.5, 1e-15);
  EXPECT_NEAR(envelope.upper()[1], 0.0, 1e-15);
}

TEST(HolderMotion, FollowsTheStrokeAndItsVelocityIsItsDerivative) {
  const OperatingPoint point{.head_Pa = 0.0, .frequency_Hz = 120.0, .stroke_m = 1.06e-3, .outlet_pressure_Pa = 0.0};
  const HolderMotion steady(point);
  for (const double t : {0.001, 0.004, 0.0123})
    EXPECT_NEAR(steady.displacement(t), 0.53e-3 * std::sin(2 * pi * 120.0 * t), 1e-18);
  const HolderMotion ramped(point, 2.0);
  EXPECT_EQ(ramped.displacement(0.0), 0.0);
  const double h = 1e-7;
  for (const double t : {0.0005, 0.004, 0.0123, 0.0166, 0.03}) {
    const double difference = (ramped.displacement(t + h) - ramped.displacement(t - h)) / (2 * h);
    EXPECT_NEAR(ramped.velocity(t), difference, 1e-6 * 0.53e-3 * 2 * pi * 120.0) << "t = " << t;
  }
  // After the ramp (2 periods = 16.7 ms) the ramped motion is the steady one.
  EXPECT_NEAR(ramped.displacement(0.03), steady.displacement(0.03), 1e-18);
}

TEST(PumpHistory, LaterPeriodsMeanAndStandardErrorByHand) {
  // Later half 0 0 1 1 0 0 1 1: mean 1/2, deviations ±1/2, Σd² = 2, Σ d_i d_{i+1} = 1/4 (+ − + − + − +).
  const std::vector<double> flow{5, 5, 5, 5, 5, 5, 5, 5, 0, 0, 1, 1, 0, 0, 1, 1};
  const LaterPeriods later = later_periods(flow);
  EXPECT_EQ(later.first, 9u);
  EXPECT_EQ(later.last, 16u);
  EXPECT_DOUBLE_EQ(later.mean, 0.5);
  EXPECT_EQ(later.min, 0.0);
  EXPECT_EQ(later.max, 1.0);
  EXPECT_DOUBLE_EQ(later.autocorrelation, 0.125);
  ASSERT_TRUE(later.standard_error);
  EXPECT_NEAR(*later.standard_error, std::sqrt(2.0 / 7.0 / 8.0 * 1.125 / 0.875), 1e-15);

  // Alternating: rho = -5/6 is clipped to 0, SE = s / sqrt(m) with s² = 6/5 over m = 6 (of 11).
  const LaterPeriods alternating = later_periods(std::vector<double>{9, 9, 9, 9, 9, 1, -1, 1, -1, 1, -1});
  EXPECT_EQ(alternating.first, 6u);
  EXPECT_EQ(alternating.autocorrelation, 0.0);
  EXPECT_NEAR(*alternating.standard_error, std::sqrt(0.2), 1e-15);

  // Two later periods: no standard error.
  EXPECT_FALSE(later_periods(std::vector<double>{1, 2, 3}).standard_error);
  EXPECT_THROW(later_periods(std::vector<double>{}), std::invalid_argument);
}

TEST(PumpHistory, StandardErrorMatchesTheSpreadOfMeansOfCorrelatedPeriods) {
  // 4000 stationary AR(1) series x_{i+1} = rho x_i + e_i (rho = 0.3, the pump's lag-1
  // autocorrelation, axisym/README.md), 25 later periods each: the rms of the predicted standard
  // errors against the standard deviation of the 4000 means. Measured: -4 % (the estimated rho is
  // biased low on 25 values); s / sqrt(m) alone, ignoring the correlation, is 29 % low.
  constexpr double rho = 0.3;
  constexpr int series = 4000, m = 25;
  std::mt19937_64 random(2026);
  std::normal_distribution<double> innovation;
  double sum_means = 0.0, sum_squared_means = 0.0, sum_squared_errors = 0.0, sum_squared_naive = 0.0;
  for (int k = 0; k < series; ++k) {
    double x = innovation(random) / std::sqrt(1.0 - rho * rho);  // the stationary distribution
    std::vector<double> flow(2 * m - 1);
    for (double& q : flow) q = x = rho * x + innovation(random);
    const LaterPeriods later = later_periods(flow);
    sum_means += later.mean;
    sum_squared_means += later.mean * later.mean;
    sum_squared_errors += *later.standard_error * *later.standard_error;
    const double correlation_factor = (1.0 + later.autocorrelation) / (1.0 - later.autocorrelation);
    sum_squared_naive += *later.standard_error * *later.standard_error / correlation_factor;
  }
  const double spread = std::sqrt(sum_squared_means / series - std::pow(sum_means / series, 2));
  const double predicted = std::sqrt(sum_squared_errors / series), naive = std::sqrt(sum_squared_naive / series);
  std::printf("standard error / spread of the means: %.3f (without the correlation factor %.3f)\n",
              predicted / spread, naive / spread);
  EXPECT_NEAR(predicted / spread, 1.0, 0.1);
  EXPECT_LT(naive / spread, 0.8);
}

}  // namespace
}  // namespace wmbp::pump
