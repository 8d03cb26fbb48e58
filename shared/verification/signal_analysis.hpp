#pragma once
/// Analysis of sampled time histories for the unsteady verification cases (dfg-2d2: Strouhal number
/// and peak coefficients of a vortex street; moving-cylinder-smoothness: spikes in a drag history).
/// A history is y_i = y(t_i), i = 0..n-1, with t strictly increasing.
///
/// Periodic window (periodic_window). The upward crossings of a level ybar are the times c that
/// solve y(c) = ybar on the linear interpolant between two samples with y_i < ybar <= y_{i+1}
/// (interpolation error O(Δt^2) of the crossing, O(Δt^3) where the signal has an inflection there,
/// as a sine at its mean). With c_0 < ... < c_m the crossings of the mean, the last P complete
/// periods are the window W = [c_{m-P}, c_m], and
///   T = (c_m - c_{m-P}) / P,  f = 1 / T,
///   ybar = (1 / |W|) ∫_W y dt  (trapezoidal rule on the linear interpolant).
/// The mean and the window depend on each other: the mean of a history that does not span whole
/// periods is biased, which shifts the crossings. They are found by fixed point, from the mean of
/// the whole history, until the mean changes by less than 1e-12 of the signal's range. One upward
/// crossing of the mean per period is assumed (one dominant harmonic, as the lift of a vortex
/// street; the drag, which oscillates at twice the shedding frequency, gives its own period).
///
/// Extremes (extremes). The maximum over a window is the vertex of the parabola through the largest
/// sample in it and its two neighbours (the sample maximum where the largest sample is at an end of
/// the history): a sample misses a smooth peak by up to y'' Δt^2 / 8, the parabola by O(Δt^3)
/// (Δt^4 for a symmetric peak). Likewise the minimum.
///
/// High-frequency content (high_frequency_content), of a uniformly sampled history (Δt constant to
/// 1e-6 relative): the root mean square r of its Fourier components above a cutoff frequency f_c,
///   r^2 = (1 / n^2) Σ_{k : f_k > f_c} |Y_k|^2,  f_k = min(k, n - k) / (n Δt),  Y = DFT(y - ℓ),
/// with ℓ the cubic through the first and the last sample with the slopes there, those of the
/// least-squares lines through the samples of the first and the last 1 / f_c (which averages the
/// components above f_c out of the slopes). Removing ℓ makes the periodic extension that the DFT assumes continuous
/// with a continuous slope: a jump between the ends would leak O(1/k) into every bin, a kink
/// O(1/k^2), and so pass a slow trend off as high-frequency content. By Parseval r^2 is the mean
/// square of the part of y - ℓ above f_c. The content is reported relative to the mean, r / |ybar|
/// with ybar the mean of the samples: for a drag history, the size of its spikes as a fraction of
/// the drag.
#include <cstddef>
#include <vector>

namespace wmbp::verification {

/// A scalar history sampled at strictly increasing times.
struct TimeSeries {
  std::vector<double> times;   ///< t_i [s]
  std::vector<double> values;  ///< y_i (any unit)

  /// Adds a sample; throws std::invalid_argument unless time_s is later than the last sample.
  void append(double time_s, double value);
  std::size_t size() const { return times.size(); }
  /// The samples with t_i >= start_s.
  TimeSeries since(double start_s) const;
};

/// Upward crossings of `level`, linearly interpolated [s].
std::vector<double> upward_crossings(const TimeSeries& series, double level);

/// The last complete periods of an oscillating history.
struct PeriodicWindow {
  double start = 0.0;      ///< c_{m-P} [s]
  double end = 0.0;        ///< c_m [s]
  int periods = 0;         ///< P
  double period = 0.0;     ///< T [s]
  double frequency = 0.0;  ///< f = 1 / T [Hz]
  double mean = 0.0;       ///< ybar over [start, end]
};

/// The last `periods` complete periods of `series`. Throws std::invalid_argument if periods < 1 or
/// the history has fewer complete periods.
PeriodicWindow periodic_window(const TimeSeries& series, int periods);

struct Extremes {
  double maximum = 0.0;
  double time_of_maximum = 0.0;  ///< [s]
  double minimum = 0.0;
  double time_of_minimum = 0.0;  ///< [s]
};

/// Maximum and minimum over the samples with start_s <= t_i <= end_s, refined by parabolas.
/// Throws std::invalid_argument if no sample lies in the window.
Extremes extremes(const TimeSeries& series, double start_s, double end_s);

struct HighFrequencyContent {
  double mean = 0.0;      ///< ybar, mean of the samples
  double rms = 0.0;       ///< r, RMS of the components above the cutoff (unit of y)
  double fraction = 0.0;  ///< r / |ybar|
};

/// The content of `series` above cutoff_hz. Throws std::invalid_argument for fewer than 4 samples,
/// non-uniform sampling or a cutoff that is not positive.
HighFrequencyContent high_frequency_content(const TimeSeries& series, double cutoff_hz);

}  // namespace wmbp::verification
