#include "levelset/shapes.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace wmbp::levelset {
namespace {

/// x / |x|, or the first axis where x = 0 (any unit vector is a one-sided gradient there).
template <int dim>
Vector<dim> direction_of(const Vector<dim>& x) {
  const double length = x.norm();
  return length > 0.0 ? Vector<dim>(x / length) : Vector<dim>::Unit(0);
}

/// The (r,z) point of a 3D point: distance from the z axis and height [m].
Point<2> meridian_point(const Point<3>& x) { return {x.head<2>().norm(), x[2]}; }

}  // namespace

template <int dim>
Ball<dim>::Ball(const Point<dim>& center, double radius_m) : center_(center), radius_(radius_m) {
  if (!(radius_m > 0.0)) throw std::invalid_argument("Ball: the radius must be positive");
}

template <int dim>
double Ball<dim>::value(const Point<dim>& x) const {
  return (x - center_).norm() - radius_;
}

template <int dim>
Vector<dim> Ball<dim>::gradient(const Point<dim>& x) const {
  return direction_of<dim>(x - center_);
}

template <int dim>
HalfSpace<dim>::HalfSpace(const Point<dim>& point_on_plane, const Vector<dim>& outward_normal)
    : point_(point_on_plane), normal_(outward_normal.normalized()) {
  if (!(outward_normal.norm() > 0.0)) throw std::invalid_argument("HalfSpace: zero normal");
}

template <int dim>
double HalfSpace<dim>::value(const Point<dim>& x) const {
  return normal_.dot(x - point_);
}

template <int dim>
Box<dim>::Box(const Point<dim>& lower, const Point<dim>& upper, double corner_radius_m)
    : center_((lower + upper) / 2.0),
      inner_half_sides_((upper - lower) / 2.0 - Vector<dim>::Constant(corner_radius_m)),
      corner_radius_(corner_radius_m) {
  if (!((upper - lower).minCoeff() > 0.0))
    throw std::invalid_argument("Box: the upper corner must lie above the lower one on every axis");
  if (!(corner_radius_m >= 0.0 && inner_half_sides_.minCoeff() >= 0.0))
    throw std::invalid_argument("Box: the corner radius must lie between 0 and half the smallest side");
}

template <int dim>
Vector<dim> Box<dim>::slab_offsets(const Point<dim>& x) const {
  return (x - center_).cwiseAbs() - inner_half_sides_;
}

template <int dim>
double Box<dim>::value(const Point<dim>& x) const {
  const Vector<dim> offsets = slab_offsets(x);
  const double outside = offsets.cwiseMax(0.0).norm();
  const double inside = std::min(offsets.maxCoeff(), 0.0);
  return outside + inside - corner_radius_;
}

template <int dim>
Vector<dim> Box<dim>::gradient(const Point<dim>& x) const {
  const Vector<dim> offsets = slab_offsets(x);
  const Vector<dim> side = (x - center_).unaryExpr([](double c) { return c < 0.0 ? -1.0 : 1.0; });
  if (offsets.maxCoeff() > 0.0) return side.cwiseProduct(offsets.cwiseMax(0.0).normalized());
  // Inside the inner box the nearest face is the one of the largest (least negative) offset.
  int axis = 0;
  offsets.maxCoeff(&axis);
  return side[axis] * Vector<dim>::Unit(axis);
}

BodyOfRevolution::BodyOfRevolution(LevelSetPtr<2> cross_section)
    : cross_section_(std::move(cross_section)) {
  if (!cross_section_) throw std::invalid_argument("BodyOfRevolution: no cross-section");
}

double BodyOfRevolution::value(const Point<3>& x) const {
  return cross_section_->value(meridian_point(x));
}

Vector<3> BodyOfRevolution::gradient(const Point<3>& x) const {
  const Vector<2> meridian_gradient = cross_section_->gradient(meridian_point(x));
  const Vector<2> radial = direction_of<2>(x.head<2>());
  return {meridian_gradient[0] * radial[0], meridian_gradient[0] * radial[1], meridian_gradient[1]};
}

void BodyOfRevolution::evaluate(std::span<const Point<3>> points, double band_m,
                                std::span<double> phi) const {
  std::vector<Point<2>> meridian_points(points.size());
  std::transform(points.begin(), points.end(), meridian_points.begin(), meridian_point);
  cross_section_->band_values(meridian_points, band_m, phi);
}

template <int dim>
Grown<dim>::Grown(LevelSetPtr<dim> body, double margin_m) : body_(std::move(body)), margin_(margin_m) {
  if (!(margin_m >= 0.0)) throw std::invalid_argument("Grown: the margin must not be negative");
}

template class Ball<2>;
template class Ball<3>;
template class HalfSpace<2>;
template class HalfSpace<3>;
template class Box<2>;
template class Box<3>;
template class Grown<2>;
template class Grown<3>;

}  // namespace wmbp::levelset
