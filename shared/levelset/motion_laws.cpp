#include "levelset/motion_laws.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace wmbp::levelset {

template <int dim>
PrescribedMotion<dim> translation_motion(std::function<Vector<dim>(double time_s)> displacement_m,
                                         std::function<Vector<dim>(double time_s)> velocity_m_s) {
  if (!displacement_m || !velocity_m_s)
    throw std::invalid_argument("translation_motion: a displacement and a velocity are needed");
  return {.placement = translation_law<dim>(std::move(displacement_m)),
          .rate = [velocity = std::move(velocity_m_s)](double time_s) {
            return RigidMotionRate<dim>{.translation_rate = velocity(time_s)};
          }};
}

AxialStroke::AxialStroke(double stroke_m, double frequency_hz, double ramp_periods)
    : amplitude_(0.5 * stroke_m), omega_(2.0 * std::numbers::pi * frequency_hz), ramp_s_(ramp_periods / frequency_hz) {
  if (!(stroke_m >= 0.0)) throw std::invalid_argument("axial stroke: the stroke must be >= 0");
  if (!(frequency_hz > 0.0)) throw std::invalid_argument("axial stroke: the frequency must be positive");
  if (!(ramp_periods >= 0.0)) throw std::invalid_argument("axial stroke: the ramp must be >= 0 periods");
}

double AxialStroke::ramp(double time_s) const {
  if (time_s <= 0.0) return ramp_s_ > 0.0 ? 0.0 : 1.0;
  return ramping(time_s) ? 0.5 * (1.0 - std::cos(std::numbers::pi * time_s / ramp_s_)) : 1.0;
}

double AxialStroke::ramp_rate(double time_s) const {
  return ramping(time_s) ? 0.5 * std::numbers::pi / ramp_s_ * std::sin(std::numbers::pi * time_s / ramp_s_) : 0.0;
}

template <int dim>
PrescribedMotion<dim> axial_stroke_motion(const AxialStroke& stroke) {
  const Vector<dim> axis = Vector<dim>::Unit(dim - 1);
  return translation_motion<dim>([=](double time_s) { return Vector<dim>(stroke.displacement(time_s) * axis); },
                                 [=](double time_s) { return Vector<dim>(stroke.velocity(time_s) * axis); });
}

template <int dim>
PrescribedMotion<dim> axial_stroke_motion(double stroke_m, double frequency_hz) {
  return axial_stroke_motion<dim>(AxialStroke(stroke_m, frequency_hz));
}

template PrescribedMotion<2> translation_motion(std::function<Vector<2>(double)>, std::function<Vector<2>(double)>);
template PrescribedMotion<3> translation_motion(std::function<Vector<3>(double)>, std::function<Vector<3>(double)>);
template PrescribedMotion<2> axial_stroke_motion(const AxialStroke&);
template PrescribedMotion<3> axial_stroke_motion(const AxialStroke&);
template PrescribedMotion<2> axial_stroke_motion(double, double);
template PrescribedMotion<3> axial_stroke_motion(double, double);

}  // namespace wmbp::levelset
