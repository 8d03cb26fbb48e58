#pragma once
/// Analytic bodies: exact signed distances for tests and for the simple parts of a scene (the
/// magnet ring's rounded cross-section, walls given as half-spaces, bodies of revolution in 3D).
#include "levelset/level_set.hpp"

namespace wmbp::levelset {

/// A ball (a disc in 2D). Exact signed distance.
template <int dim>
class Ball final : public LevelSet<dim> {
 public:
  /// center [m], radius_m > 0 [m].
  Ball(const Point<dim>& center, double radius_m);

  double value(const Point<dim>& x) const override;
  Vector<dim> gradient(const Point<dim>& x) const override;
  DistanceQuality quality() const override { return DistanceQuality::exact; }

 private:
  Point<dim> center_;
  double radius_;
};

/// The half-space {x : n·(x − p) <= 0} behind a plane (a line in 2D). Exact signed distance.
template <int dim>
class HalfSpace final : public LevelSet<dim> {
 public:
  /// point_on_plane [m]; outward_normal points from the body into the fluid (any length > 0).
  HalfSpace(const Point<dim>& point_on_plane, const Vector<dim>& outward_normal);

  double value(const Point<dim>& x) const override;
  Vector<dim> gradient(const Point<dim>&) const override { return normal_; }
  DistanceQuality quality() const override { return DistanceQuality::exact; }

 private:
  Point<dim> point_;
  Vector<dim> normal_;
};

/// An axis-aligned box [lower, upper] whose edges and corners are rounded with a radius (0 for a
/// sharp box). In (r,z) with a radius it is the magnet ring's cross-section. Exact signed distance:
/// the box is the set of points within corner_radius of the inner box shrunk by corner_radius.
template <int dim>
class Box final : public LevelSet<dim> {
 public:
  /// lower < upper componentwise [m]; 0 <= corner_radius_m <= half the smallest side [m].
  Box(const Point<dim>& lower, const Point<dim>& upper, double corner_radius_m = 0.0);

  double value(const Point<dim>& x) const override;
  Vector<dim> gradient(const Point<dim>& x) const override;
  DistanceQuality quality() const override { return DistanceQuality::exact; }

 private:
  /// Componentwise signed distance of x to the slabs of the inner box [m].
  Vector<dim> slab_offsets(const Point<dim>& x) const;

  Point<dim> center_;
  Vector<dim> inner_half_sides_;
  double corner_radius_;
};

/// The 3D body swept by an (r,z) cross-section turning about the z axis: φ(x) = φ_rz(√(x²+y²), z).
/// Only the cross-section's part at r >= 0 matters. Examples: a cylinder is a Box<2> from (−R, z0)
/// to (R, z1); the magnet ring is a rounded Box<2> from (r_in, z0) to (r_out, z1); the membrane is
/// its (r,z) polygon. Place it elsewhere with a MovingBody.
///
/// Always a lower bound (the map x -> (r,z) is 1-Lipschitz). It is the exact signed distance when
/// the cross-section's level set is exact and the cross-section lies at r >= 0 or is mirror
/// symmetric about r = 0; otherwise part of its boundary lies on the axis, which is no surface in 3D.
class BodyOfRevolution final : public LevelSet<3> {
 public:
  explicit BodyOfRevolution(LevelSetPtr<2> cross_section);

  double value(const Point<3>& x) const override;
  Vector<3> gradient(const Point<3>& x) const override;
  DistanceQuality quality() const override { return DistanceQuality::lower_bound; }

 protected:
  void evaluate(std::span<const Point<3>> points, double band_m, std::span<double> phi) const override;

 private:
  LevelSetPtr<2> cross_section_;
};

/// A body grown by `margin` in every direction: φ − margin, its surface moved outward by that much
/// (up to the kinks of φ, where the offset of an exact distance is exact anyway). Keeps the quality
/// of φ. Used to close the gap that a faceted neighbour leaves against an exact curved face (the
/// chords of a revolved membrane mesh's rim inside the exact holder, which would otherwise leave
/// thin fluid pockets between them).
template <int dim>
class Grown final : public LevelSet<dim> {
 public:
  Grown(LevelSetPtr<dim> body, double margin_m);

  double value(const Point<dim>& x) const override { return body_->value(x) - margin_; }
  Vector<dim> gradient(const Point<dim>& x) const override { return body_->gradient(x); }
  DistanceQuality quality() const override { return body_->quality(); }

 private:
  LevelSetPtr<dim> body_;
  double margin_;
};

extern template class Ball<2>;
extern template class Ball<3>;
extern template class HalfSpace<2>;
extern template class HalfSpace<3>;
extern template class Box<2>;
extern template class Box<3>;
extern template class Grown<2>;
extern template class Grown<3>;

}  // namespace wmbp::levelset
