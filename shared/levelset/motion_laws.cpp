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

template <int dim>
PrescribedMotion<dim> axial_stroke_motion(double stroke_m, double frequency_hz) {
  if (!(stroke_m >= 0.0)) throw std::invalid_argument("axial_stroke_motion: the stroke must be >= 0");
  if (!(frequency_hz > 0.0)) throw std::invalid_argument("axial_stroke_motion: the frequency must be positive");
  const double angular_frequency = 2.0 * std::numbers::pi * frequency_hz;
  const Vector<dim> axis = Vector<dim>::Unit(dim - 1);
  return translation_motion<dim>(
      [=](double time_s) { return Vector<dim>(0.5 * stroke_m * std::sin(angular_frequency * time_s) * axis); },
      [=](double time_s) {
        return Vector<dim>(0.5 * stroke_m * angular_frequency * std::cos(angular_frequency * time_s) * axis);
      });
}

template PrescribedMotion<2> translation_motion(std::function<Vector<2>(double)>, std::function<Vector<2>(double)>);
template PrescribedMotion<3> translation_motion(std::function<Vector<3>(double)>, std::function<Vector<3>(double)>);
template PrescribedMotion<2> axial_stroke_motion(double, double);
template PrescribedMotion<3> axial_stroke_motion(double, double);

}  // namespace wmbp::levelset
