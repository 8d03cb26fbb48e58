#include "verification/signal_analysis.hpp"

#include <unsupported/Eigen/FFT>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <span>
#include <stdexcept>

namespace wmbp::verification {
namespace {

/// The linear interpolant of segment [t_i, t_{i+1}] at t.
double interpolate(const TimeSeries& series, std::size_t i, double t) {
  const double s = (t - series.times[i]) / (series.times[i + 1] - series.times[i]);
  return (1.0 - s) * series.values[i] + s * series.values[i + 1];
}

/// (1 / (b - a)) ∫_a^b y dt of the linear interpolant, exactly (trapezoidal rule per segment).
double mean_over(const TimeSeries& series, double a, double b) {
  double integral = 0.0;
  for (std::size_t i = 0; i + 1 < series.size(); ++i) {
    const double lo = std::max(series.times[i], a), hi = std::min(series.times[i + 1], b);
    if (hi <= lo) continue;
    integral += 0.5 * (interpolate(series, i, lo) + interpolate(series, i, hi)) * (hi - lo);
  }
  return integral / (b - a);
}

/// The vertex of the parabola through (t_{i-1}, y_{i-1}), (t_i, y_i), (t_{i+1}, y_{i+1}) when it
/// has the curvature of an extremum of the given sign (-1 maximum, +1 minimum); else sample i.
std::pair<double, double> parabola_vertex(const TimeSeries& series, std::size_t i, double curvature_sign) {
  const std::pair<double, double> sample{series.times[i], series.values[i]};
  if (i == 0 || i + 1 == series.size()) return sample;
  // y = A s^2 + B s + y_i with s = t - t_i, through the two neighbours at s = -h1 and s = h2
  const double h1 = series.times[i] - series.times[i - 1], h2 = series.times[i + 1] - series.times[i];
  const double d1 = series.values[i - 1] - series.values[i], d2 = series.values[i + 1] - series.values[i];
  const double a = (d1 / h1 + d2 / h2) / (h1 + h2);
  const double b = (d2 / h2 * h1 - d1 / h1 * h2) / (h1 + h2);
  if (a * curvature_sign <= 0.0) return sample;
  const double s = std::clamp(-b / (2.0 * a), -h1, h2);
  return {series.times[i] + s, series.values[i] + s * (b + a * s)};
}

/// The slope of the least-squares line through (i, y_i), i = 0 .. size - 1 (per sample).
double least_squares_slope(std::span<const double> y) {
  const double centre = 0.5 * double(y.size() - 1);
  double covariance = 0.0, variance = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    covariance += (double(i) - centre) * y[i];
    variance += (double(i) - centre) * (double(i) - centre);
  }
  return covariance / variance;
}

}  // namespace

void TimeSeries::append(double time_s, double value) {
  if (!times.empty() && !(time_s > times.back()))
    throw std::invalid_argument(fmt::format("time series: sample at t = {} s after t = {} s", time_s, times.back()));
  times.push_back(time_s);
  values.push_back(value);
}

TimeSeries TimeSeries::since(double start_s) const {
  const auto first = std::lower_bound(times.begin(), times.end(), start_s) - times.begin();
  return {{times.begin() + first, times.end()}, {values.begin() + first, values.end()}};
}

std::vector<double> upward_crossings(const TimeSeries& series, double level) {
  std::vector<double> crossings;
  for (std::size_t i = 0; i + 1 < series.size(); ++i) {
    const double below = series.values[i] - level, above = series.values[i + 1] - level;
    if (!(below < 0.0 && above >= 0.0)) continue;
    const double s = below / (below - above);
    crossings.push_back(series.times[i] + s * (series.times[i + 1] - series.times[i]));
  }
  return crossings;
}

PeriodicWindow periodic_window(const TimeSeries& series, int periods) {
  if (periods < 1) throw std::invalid_argument("periodic_window: periods must be at least 1");
  if (series.size() < 3) throw std::invalid_argument("periodic_window: fewer than 3 samples");
  const auto [lowest, highest] = std::minmax_element(series.values.begin(), series.values.end());
  const double range = *highest - *lowest;
  // the window's ends are points where y equals the level, so a change of the level changes the
  // window's mean only to second order: the fixed point settles in a few iterations
  constexpr int max_iterations = 50;
  PeriodicWindow window{.periods = periods, .mean = mean_over(series, series.times.front(), series.times.back())};
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    const std::vector<double> crossings = upward_crossings(series, window.mean);
    if (crossings.size() < std::size_t(periods) + 1)
      throw std::invalid_argument(fmt::format("periodic_window: {} complete period(s) of {} asked for",
                                              std::max<int>(int(crossings.size()) - 1, 0), periods));
    window.start = crossings[crossings.size() - 1 - periods];
    window.end = crossings.back();
    const double mean = mean_over(series, window.start, window.end);
    const bool converged = std::abs(mean - window.mean) <= 1e-12 * range;
    window.mean = mean;
    if (converged) break;
  }
  window.period = (window.end - window.start) / periods;
  window.frequency = 1.0 / window.period;
  return window;
}

Extremes extremes(const TimeSeries& series, double start_s, double end_s) {
  const auto first = std::size_t(std::lower_bound(series.times.begin(), series.times.end(), start_s) -
                                 series.times.begin());
  const auto last = std::size_t(std::upper_bound(series.times.begin(), series.times.end(), end_s) -
                                series.times.begin());
  if (first >= last)
    throw std::invalid_argument(fmt::format("extremes: no sample in [{}, {}] s", start_s, end_s));
  const auto begin = series.values.begin();
  const auto [lowest, highest] = std::minmax_element(begin + first, begin + last);
  const auto [t_max, y_max] = parabola_vertex(series, std::size_t(highest - begin), -1.0);
  const auto [t_min, y_min] = parabola_vertex(series, std::size_t(lowest - begin), 1.0);
  return {y_max, t_max, y_min, t_min};
}

HighFrequencyContent high_frequency_content(const TimeSeries& series, double cutoff_hz) {
  const std::size_t n = series.size();
  if (n < 4) throw std::invalid_argument("high_frequency_content: fewer than 4 samples");
  if (!(cutoff_hz > 0.0)) throw std::invalid_argument("high_frequency_content: the cutoff must be positive");
  const double step = (series.times.back() - series.times.front()) / double(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i)
    if (std::abs(series.times[i + 1] - series.times[i] - step) > 1e-6 * step)
      throw std::invalid_argument(
          fmt::format("high_frequency_content: non-uniform sampling at t = {} s", series.times[i]));

  HighFrequencyContent content;
  for (const double y : series.values) content.mean += y / double(n);
  // the cubic Hermite trend through the end values with the end slopes, per sample
  const std::vector<double>& y = series.values;
  const std::size_t fitted = std::clamp<std::size_t>(std::size_t(std::lround(1.0 / (cutoff_hz * step))), 3, n / 2);
  const double y0 = y[0], y1 = y[n - 1];
  const double slope0 = least_squares_slope(std::span(y).first(fitted));
  const double slope1 = least_squares_slope(std::span(y).last(fitted));
  const double length = double(n - 1);
  std::vector<double> detrended(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = double(i) / length;
    const double h00 = (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s), h10 = s * (1.0 - s) * (1.0 - s);
    const double h01 = s * s * (3.0 - 2.0 * s), h11 = s * s * (s - 1.0);
    detrended[i] = y[i] - (h00 * y0 + h10 * length * slope0 + h01 * y1 + h11 * length * slope1);
  }
  Eigen::FFT<double> fft;
  std::vector<std::complex<double>> spectrum;
  fft.fwd(spectrum, detrended);
  double square_sum = 0.0;
  for (std::size_t k = 0; k < n; ++k)
    if (double(std::min(k, n - k)) / (double(n) * step) > cutoff_hz) square_sum += std::norm(spectrum[k]);
  content.rms = std::sqrt(square_sum) / double(n);
  content.fraction = content.rms / std::abs(content.mean);
  return content;
}

}  // namespace wmbp::verification
