#pragma once
/// Ready prescribed motions with their analytic rates, for MovingBody.
#include "levelset/moving_body.hpp"

#include <functional>

namespace wmbp::levelset {

/// A translation by displacement_m(t) [m] with its velocity velocity_m_s(t) = ḋ(t) [m/s].
template <int dim>
PrescribedMotion<dim> translation_motion(std::function<Vector<dim>(double time_s)> displacement_m,
                                         std::function<Vector<dim>(double time_s)> velocity_m_s);

/// The stroke of the magnet ring and the membrane holder (thesis Eq. 3.4):
///   d(t) = Φ/2 sin(2π f t) e_z,  ḋ(t) = π f Φ cos(2π f t) e_z,
/// with e_z the last axis (z of the axisymmetric (r,z) plane and of 3D space). stroke_m = Φ >= 0 is
/// the peak-to-peak travel [m], frequency_hz = f > 0 [Hz]; throws std::invalid_argument otherwise.
template <int dim>
PrescribedMotion<dim> axial_stroke_motion(double stroke_m, double frequency_hz);

extern template PrescribedMotion<2> translation_motion(std::function<Vector<2>(double)>,
                                                       std::function<Vector<2>(double)>);
extern template PrescribedMotion<3> translation_motion(std::function<Vector<3>(double)>,
                                                       std::function<Vector<3>(double)>);
extern template PrescribedMotion<2> axial_stroke_motion(double, double);
extern template PrescribedMotion<3> axial_stroke_motion(double, double);

}  // namespace wmbp::levelset
