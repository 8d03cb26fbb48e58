#pragma once
/// Ready prescribed motions with their analytic rates, for MovingBody.
#include "levelset/moving_body.hpp"

#include <cmath>
#include <functional>

namespace wmbp::levelset {

/// A translation by displacement_m(t) [m] with its velocity velocity_m_s(t) = ḋ(t) [m/s].
template <int dim>
PrescribedMotion<dim> translation_motion(std::function<Vector<dim>(double time_s)> displacement_m,
                                         std::function<Vector<dim>(double time_s)> velocity_m_s);

/// The stroke law of the magnet ring and the membrane holder (thesis Eq. 3.4) along the axis,
///   φ(t) = Φ/2 sin(2π f t),  φ'(t) = π f Φ cos(2π f t),
/// with an optional smooth start: over the first `ramp_periods` periods the amplitude grows as
/// (1 − cos(π t / T_ramp)) / 2, which starts the motion with zero velocity and acceleration
/// amplitude instead of the jump of the unramped sine. stroke_m = Φ >= 0 is the peak-to-peak travel
/// [m], frequency_hz = f > 0 [Hz], ramp_periods >= 0; throws std::invalid_argument otherwise.
class AxialStroke {
 public:
  AxialStroke(double stroke_m, double frequency_hz, double ramp_periods = 0.0);

  /// φ(t) [m].
  double displacement(double time_s) const { return ramp(time_s) * amplitude_ * std::sin(omega_ * time_s); }
  /// φ'(t) [m/s].
  double velocity(double time_s) const {
    return ramp_rate(time_s) * amplitude_ * std::sin(omega_ * time_s) +
           ramp(time_s) * amplitude_ * omega_ * std::cos(omega_ * time_s);
  }

 private:
  bool ramping(double time_s) const { return time_s > 0.0 && time_s < ramp_s_; }
  double ramp(double time_s) const;
  double ramp_rate(double time_s) const;

  double amplitude_;
  double omega_;
  double ramp_s_;
};

/// The translation by φ(t) e_z of a stroke law, e_z the last axis (z of the axisymmetric (r,z) plane
/// and of 3D space).
template <int dim>
PrescribedMotion<dim> axial_stroke_motion(const AxialStroke& stroke);
/// The unramped stroke d(t) = Φ/2 sin(2π f t) e_z; throws std::invalid_argument for Φ < 0 or f <= 0.
template <int dim>
PrescribedMotion<dim> axial_stroke_motion(double stroke_m, double frequency_hz);

extern template PrescribedMotion<2> translation_motion(std::function<Vector<2>(double)>,
                                                       std::function<Vector<2>(double)>);
extern template PrescribedMotion<3> translation_motion(std::function<Vector<3>(double)>,
                                                       std::function<Vector<3>(double)>);
extern template PrescribedMotion<2> axial_stroke_motion(const AxialStroke&);
extern template PrescribedMotion<3> axial_stroke_motion(const AxialStroke&);
extern template PrescribedMotion<2> axial_stroke_motion(double, double);
extern template PrescribedMotion<3> axial_stroke_motion(double, double);

}  // namespace wmbp::levelset
