// Signal analysis on synthetic histories whose period, mean, extremes and high-frequency content
// are known in closed form.
#include "verification/signal_analysis.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>

namespace wmbp::verification::test {
namespace {

constexpr double two_pi = 2.0 * std::numbers::pi;

TimeSeries sampled(const std::function<double(double)>& y, double start, double end, double step) {
  TimeSeries series;
  for (int i = 0; start + i * step <= end + 1e-12; ++i) series.append(start + i * step, y(start + i * step));
  return series;
}

// 2.5 + sin(2 pi f t) + 0.3 sin(4 pi f t + 0.7): one upward crossing of the mean 2.5 per period
// 1 / f, the history starting and ending at arbitrary phases
double shedding_like(double t) {
  constexpr double f = 3.0;
  return 2.5 + std::sin(two_pi * f * t) + 0.3 * std::sin(2.0 * two_pi * f * t + 0.7);
}

TEST(PeriodicWindow, PeriodAndMeanOfAHarmonicSignal) {
  // 37.7 samples per period, not commensurate with it: the crossing errors of the window's ends do
  // not cancel
  const TimeSeries series = sampled(shedding_like, 0.013, 2.41, 1.0 / 113.0);
  const PeriodicWindow window = periodic_window(series, 4);
  EXPECT_EQ(window.periods, 4);
  EXPECT_NEAR(window.period, 1.0 / 3.0, 3e-5);  // crossings off by up to ~y'' dt^2 / (8 y')
  EXPECT_NEAR(window.frequency * window.period, 1.0, 1e-14);
  EXPECT_NEAR(window.end - window.start, 4.0 * window.period, 1e-14);
  EXPECT_LE(window.end, 2.41);
  // the mean of whole periods, not the biased mean of the whole history
  EXPECT_NEAR(window.mean, 2.5, 5e-6);
}

TEST(PeriodicWindow, CrossingsAreSecondOrderInTheStep) {
  // sin(w t) (1 + sin(w t) / 2) crosses 0 upwards exactly at t = k T, with curvature w^2 there
  constexpr double period = 0.25;
  const auto y = [](double t) {
    const double s = std::sin(two_pi * t / period);
    return s * (1.0 + 0.5 * s);
  };
  const auto max_error = [&](double step) {
    const std::vector<double> crossings = upward_crossings(sampled(y, 0.01, 4.9, step), 0.0);
    EXPECT_EQ(crossings.size(), 19u);
    double error = 0.0;
    for (const double c : crossings) error = std::max(error, std::abs(c - period * std::round(c / period)));
    return error;
  };
  const double coarse = max_error(period / 23.3), fine = max_error(period / 46.6);
  EXPECT_NEAR(std::log2(coarse / fine), 2.0, 0.3);
}

TEST(PeriodicWindow, FindsTheUpwardCrossingsOfALinearRamp) {
  const TimeSeries series = sampled([](double t) { return std::fmod(t, 0.5) - 0.25; }, 0.0, 2.2, 0.01);
  const std::vector<double> crossings = upward_crossings(series, 0.0);
  ASSERT_EQ(crossings.size(), 4u);
  for (std::size_t j = 0; j < crossings.size(); ++j) EXPECT_NEAR(crossings[j], 0.25 + 0.5 * double(j), 1e-9);
}

TEST(PeriodicWindow, RejectsTooFewPeriods) {
  const TimeSeries series = sampled(shedding_like, 0.0, 0.8, 0.005);
  EXPECT_THROW(periodic_window(series, 3), std::invalid_argument);
  EXPECT_THROW(periodic_window(series, 0), std::invalid_argument);
  EXPECT_NO_THROW(periodic_window(series, 1));
}

TEST(Extremes, ParabolaRecoversThePeakBetweenSamples) {
  // 1 + 0.8 cos(2 pi t / T): maxima 1.8 at t = k T, minima 0.2 at (k + 1/2) T; T / dt = 30 and the
  // samples miss the peaks by dt / 3, so the sample maximum is off by 0.8 (1 - cos(2 pi / 90)) = 1.9e-3
  constexpr double period = 0.3, step = period / 30.0;
  const TimeSeries series = sampled([](double t) { return 1.0 + 0.8 * std::cos(two_pi * t / period); },
                                    step / 3.0, 1.0, step);
  const Extremes found = extremes(series, 0.35, 0.65);
  EXPECT_NEAR(found.maximum, 1.8, 3e-5);
  EXPECT_NEAR(found.time_of_maximum, 2.0 * period, 1e-4 * period);
  EXPECT_NEAR(found.minimum, 0.2, 3e-5);
  EXPECT_NEAR(found.time_of_minimum, 1.5 * period, 1e-4 * period);
  EXPECT_THROW(extremes(series, 2.0, 3.0), std::invalid_argument);
}

TEST(HighFrequencyContent, RmsOfAHighHarmonicOnASlowTrend) {
  // 10 + 0.2 t + 0.5 sin(2 pi 0.3 t) + a sin(2 pi 20 t): above 2 Hz only the last term, RMS a / sqrt 2
  constexpr double a = 0.05;
  const TimeSeries series = sampled(
      [](double t) { return 10.0 + 0.2 * t + 0.5 * std::sin(two_pi * 0.3 * t) + a * std::sin(two_pi * 20.0 * t); },
      0.0, 10.0, 0.005);
  const HighFrequencyContent content = high_frequency_content(series, 2.0);
  EXPECT_NEAR(content.mean, 11.0, 0.02);
  EXPECT_NEAR(content.rms, a / std::sqrt(2.0), 1e-3 * a);
  EXPECT_NEAR(content.fraction, content.rms / content.mean, 1e-15);
}

TEST(HighFrequencyContent, SmoothRelaxationHasNone) {
  // a drag relaxing to its steady value: nothing above ten times its rate
  const TimeSeries series = sampled([](double t) { return 3.0 + 2.0 * std::exp(-t / 0.4); }, 0.0, 2.0, 0.01);
  EXPECT_LT(high_frequency_content(series, 10.0 / 0.4).fraction, 1e-4);
}

TEST(HighFrequencyContent, IsolatedSpikesShowUp) {
  // a spike of height 1 every 50 samples (2 Hz at dt = 0.01 s) on a constant 4, 20 whole periods:
  // the fluctuation's mean square (1/50)(49/50) is spread evenly over the 49 harmonics j = 1..49 at
  // min(j, 50 - j) 2 Hz, of which 45 lie above 5 Hz: r^2 = 45/49 (1/50)(49/50) = 0.018 exactly
  TimeSeries series;
  for (int i = 0; i < 1000; ++i) series.append(0.01 * i, 4.0 + (i % 50 == 25 ? 1.0 : 0.0));
  const HighFrequencyContent content = high_frequency_content(series, 5.0);
  EXPECT_NEAR(content.mean, 4.02, 1e-12);
  EXPECT_NEAR(content.rms, std::sqrt(0.018), 1e-9);
  EXPECT_NEAR(content.fraction, std::sqrt(0.018) / 4.02, 1e-9);
}

TEST(HighFrequencyContent, RejectsNonUniformSampling) {
  TimeSeries series;
  for (double t : {0.0, 0.1, 0.2, 0.35, 0.4}) series.append(t, 1.0);
  EXPECT_THROW(high_frequency_content(series, 1.0), std::invalid_argument);
  EXPECT_THROW(series.append(0.4, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace wmbp::verification::test
