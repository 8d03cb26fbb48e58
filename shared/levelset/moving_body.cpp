#include "levelset/moving_body.hpp"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <vector>

namespace wmbp::levelset {
namespace {

/// Tolerance on QᵀQ = I [-]: a rotation assembled from angles is orthogonal to rounding.
constexpr double orthogonality_tolerance = 1e-12;

template <int dim>
bool is_proper_rigid_motion(const RigidMotion<dim>& motion) {
  using Matrix = Eigen::Matrix<double, dim, dim>;
  const Matrix rotation = motion.linear();
  return (rotation.transpose() * rotation - Matrix::Identity()).norm() < orthogonality_tolerance &&
         rotation.determinant() > 0.0;
}

/// W + Wᵀ = 0 up to rounding relative to |W| (an analytic spin is skew to rounding).
template <int dim>
bool is_skew(const Eigen::Matrix<double, dim, dim>& spin) {
  return (spin + spin.transpose()).norm() <= orthogonality_tolerance * spin.norm();
}

}  // namespace

Eigen::Matrix2d spin_matrix(double omega_rad_s) {
  Eigen::Matrix2d spin;
  spin << 0.0, -omega_rad_s, omega_rad_s, 0.0;
  return spin;
}

Eigen::Matrix3d spin_matrix(const Vector<3>& omega_rad_s) {
  Eigen::Matrix3d spin;
  spin << 0.0, -omega_rad_s.z(), omega_rad_s.y(),  //
      omega_rad_s.z(), 0.0, -omega_rad_s.x(),      //
      -omega_rad_s.y(), omega_rad_s.x(), 0.0;
  return spin;
}

template <int dim>
MotionLaw<dim> translation_law(std::function<Vector<dim>(double time_s)> displacement_m) {
  return [displacement = std::move(displacement_m)](double time_s) {
    RigidMotion<dim> motion = RigidMotion<dim>::Identity();
    motion.translation() = displacement(time_s);
    return motion;
  };
}

template <int dim>
MotionRateLaw<dim> differentiated_motion(MotionLaw<dim> placement, double step_s) {
  if (!(step_s > 0.0)) throw std::invalid_argument("differentiated_motion: the step must be positive");
  if (!placement) throw std::invalid_argument("differentiated_motion: a placement law is needed");
  return [placement = std::move(placement), step_s](double time_s) {
    constexpr std::array<double, 4> offsets{-2.0, -1.0, 1.0, 2.0};
    constexpr std::array<double, 4> weights{1.0, -8.0, 8.0, -1.0};
    Eigen::Matrix<double, dim, dim + 1> derivative = Eigen::Matrix<double, dim, dim + 1>::Zero();
    for (std::size_t k = 0; k < offsets.size(); ++k)
      derivative += weights[k] * placement(time_s + offsets[k] * step_s).affine();
    derivative /= 12.0 * step_s;
    const RigidMotion<dim> now = placement(time_s);
    RigidMotionRate<dim> rate;
    rate.translation_rate = derivative.col(dim);
    const Eigen::Matrix<double, dim, dim> spin = derivative.template leftCols<dim>() * now.linear().transpose();
    rate.spin = 0.5 * (spin - spin.transpose());
    return rate;
  };
}

template <int dim>
MovingBody<dim>::MovingBody(LevelSetPtr<dim> body_at_rest, MotionLaw<dim> placement, MotionRateLaw<dim> rate)
    : body_(std::move(body_at_rest)), motion_(std::move(placement)), rate_law_(std::move(rate)) {
  if (!body_ || !motion_) throw std::invalid_argument("MovingBody: a body and a motion law are needed");
  if (!rate_law_) rate_law_ = differentiated_motion<dim>(motion_);
  set_time(0.0);
}

template <int dim>
MovingBody<dim>::MovingBody(LevelSetPtr<dim> body_at_rest, PrescribedMotion<dim> motion)
    : MovingBody(std::move(body_at_rest), std::move(motion.placement), std::move(motion.rate)) {}

template <int dim>
void MovingBody<dim>::set_time(double time_s) {
  const RigidMotion<dim> placement = motion_(time_s);
  if (!is_proper_rigid_motion<dim>(placement))
    throw std::invalid_argument("MovingBody: the motion law returned a transform that is not rigid");
  const RigidMotionRate<dim> rate = rate_law_(time_s);
  if (!is_skew<dim>(rate.spin))
    throw std::invalid_argument("MovingBody: the rate law returned a spin that is not skew-symmetric");
  time_s_ = time_s;
  placement_ = placement;
  to_rest_ = placement.inverse(Eigen::Isometry);
  rate_ = rate;
}

template <int dim>
Vector<dim> MovingBody<dim>::velocity(const Point<dim>& x) const {
  return rate_.translation_rate + rate_.spin * (x - placement_.translation());
}

template <int dim>
double MovingBody<dim>::value(const Point<dim>& x) const {
  return body_->value(to_rest_ * x);
}

template <int dim>
Vector<dim> MovingBody<dim>::gradient(const Point<dim>& x) const {
  return placement_.linear() * body_->gradient(to_rest_ * x);
}

template <int dim>
void MovingBody<dim>::evaluate(std::span<const Point<dim>> points, double band_m,
                               std::span<double> phi) const {
  std::vector<Point<dim>> points_at_rest(points.size());
  std::ranges::transform(points, points_at_rest.begin(), [&](const Point<dim>& x) { return Point<dim>(to_rest_ * x); });
  body_->band_values(points_at_rest, band_m, phi);
}

template MotionLaw<2> translation_law(std::function<Vector<2>(double)>);
template MotionRateLaw<2> differentiated_motion(MotionLaw<2>, double);
template MotionRateLaw<3> differentiated_motion(MotionLaw<3>, double);
template MotionLaw<3> translation_law(std::function<Vector<3>(double)>);
template class MovingBody<2>;
template class MovingBody<3>;

}  // namespace wmbp::levelset
