#pragma once
/// Bodies carried by a prescribed rigid motion, such as the magnet ring and its holder, which
/// translate along the axis by d(t) = Φ/2 sin(2πft) e_z: φ_t(x) = φ_0(x − d(t)). A rigid motion
/// preserves distances, so the moved body has the quality of the body at rest.
///
/// The motion x = Q(t) X + c(t) carries the material point X of the body at rest; its velocity is
///   v(x, t) = ċ(t) + W(t) (x − c(t)),  W = Q̇ Qᵀ (skew-symmetric: W y = ω × y in 3D),
/// the no-slip data u = φ̇ on the body's surface (thesis Eq. 3.3e) that the Nitsche terms impose
/// (Eq. 3.36). A law gives the rate (ċ, W) analytically where it can (motion_laws.hpp); otherwise
/// it is differentiated numerically (differentiated_motion).
#include "levelset/level_set.hpp"

#include <Eigen/Geometry>

#include <functional>

namespace wmbp::levelset {

/// A rotation followed by a translation, x = Q X + c: maps the body at rest onto its placement.
template <int dim>
using RigidMotion = Eigen::Transform<double, dim, Eigen::Isometry>;

/// The placement of a body as a function of time [s].
template <int dim>
using MotionLaw = std::function<RigidMotion<dim>(double time_s)>;

/// The time derivative of a rigid motion x = Q X + c at one instant.
template <int dim>
struct RigidMotionRate {
  using Matrix = Eigen::Matrix<double, dim, dim>;
  /// ċ: velocity of the placed origin of the body's frame [m/s].
  Vector<dim> translation_rate = Vector<dim>::Zero();
  /// W = Q̇ Qᵀ, skew-symmetric [1/s]: [[0, −ω], [ω, 0]] in 2D, the cross-product matrix of the
  /// angular velocity ω in 3D (spin_matrix()).
  Matrix spin = Matrix::Zero();
};

/// The rate of a placement law as a function of time [s].
template <int dim>
using MotionRateLaw = std::function<RigidMotionRate<dim>(double time_s)>;

/// A placement law with its rate, from one set of parameters.
template <int dim>
struct PrescribedMotion {
  MotionLaw<dim> placement;
  /// Empty: MovingBody differentiates the placement (differentiated_motion).
  MotionRateLaw<dim> rate;
};

/// The spin W of a rotation in the plane at angular velocity omega_rad_s (counter-clockwise) [1/s].
Eigen::Matrix2d spin_matrix(double omega_rad_s);
/// The spin W y = ω × y of a rotation at angular velocity omega_rad_s [rad/s] [1/s].
Eigen::Matrix3d spin_matrix(const Vector<3>& omega_rad_s);

/// The motion law of a pure translation by displacement_m(t) [m].
template <int dim>
MotionLaw<dim> translation_law(std::function<Vector<dim>(double time_s)> displacement_m);

/// Time step of differentiated_motion's default [s]. The fourth-order difference has a truncation
/// error of about (2π step/T)⁴/30 relative to the velocity of a motion of period T, and a round-off
/// error of about 1e-16 |c| / step [m/s]: for the pump (T >= 1/300 s, |c| of a few cm) both stay
/// below 1e-11 of the velocity. Pass a larger step for motions slower than a second.
inline constexpr double default_difference_step_s = 1e-6;

/// The rate of a placement law by the fourth-order central difference
///   ḟ(t) ≈ (f(t − 2τ) − 8 f(t − τ) + 8 f(t + τ) − f(t + 2τ)) / (12 τ)
/// of c and Q, with W = Q̇ Qᵀ projected onto the skew-symmetric matrices (the projection removes
/// the part of the error that is not a rotation rate). The law is evaluated at t ± τ, t ± 2τ, so
/// it must be defined there (also before t = 0). Throws std::invalid_argument unless step_s > 0.
template <int dim>
MotionRateLaw<dim> differentiated_motion(MotionLaw<dim> placement, double step_s = default_difference_step_s);

/// A body at rest moved rigidly: φ_t(x) = φ_0(T(t)⁻¹ x).
template <int dim>
class MovingBody final : public LevelSet<dim> {
 public:
  /// Places the body at time 0. Without a rate law the rate is differentiated_motion(placement).
  MovingBody(LevelSetPtr<dim> body_at_rest, MotionLaw<dim> placement, MotionRateLaw<dim> rate = {});
  MovingBody(LevelSetPtr<dim> body_at_rest, PrescribedMotion<dim> motion);

  /// Moves the body to its placement at time_s [s]. Throws std::invalid_argument if the law returns
  /// a transform that is not a proper rigid motion (orthogonal with determinant 1) or a spin that
  /// is not skew-symmetric; the body then stays where it was.
  void set_time(double time_s);

  double time() const { return time_s_; }
  const RigidMotion<dim>& placement() const { return placement_; }
  /// (ċ, W) at time() [m/s, 1/s].
  const RigidMotionRate<dim>& rate() const { return rate_; }

  /// Velocity at time() of the body's material point at x, v = ċ + W (x − c) [m/s]: the fluid
  /// velocity on the body's surface under no-slip (thesis Eq. 3.3e). Defined for every x (the
  /// rigid motion extended to the whole space).
  Vector<dim> velocity(const Point<dim>& x) const;

  double value(const Point<dim>& x) const override;
  Vector<dim> gradient(const Point<dim>& x) const override;
  DistanceQuality quality() const override { return body_->quality(); }

 protected:
  void evaluate(std::span<const Point<dim>> points, double band_m, std::span<double> phi) const override;

 private:
  LevelSetPtr<dim> body_;
  MotionLaw<dim> motion_;
  MotionRateLaw<dim> rate_law_;
  double time_s_ = 0.0;
  RigidMotion<dim> placement_;
  RigidMotion<dim> to_rest_;
  RigidMotionRate<dim> rate_;
};

extern template class MovingBody<2>;
extern template class MovingBody<3>;

}  // namespace wmbp::levelset
