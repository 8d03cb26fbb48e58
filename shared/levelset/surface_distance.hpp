#pragma once
/// Signed distance to a closed surface that deforms every time step: the membrane's (r,z) polygon
/// in 2D, its deformed triangle surface in 3D. The distance comes from a CGAL AABB tree of the
/// facets (CGAL stays inside surface_distance.cpp), the sign from the angle-weighted pseudo-normal
/// of the closest feature (OrientedSurface). Exact signed distance (up to rounding).
///
/// The sign is exact wherever |φ| exceeds rounding of the coordinates (~1e-16 of their size); a
/// point within rounding of the surface may get φ = 0, which the cut layer snaps anyway.
///
/// Cost: construction and move_vertices() rebuild the tree in O(n log n) for n facets. A query
/// starts from a nearby surface point (the previous closest point of the batch, or the nearest
/// vertex from CGAL's kd-tree) and costs roughly O(log n), but more far from the surface, where
/// many facets are nearly as close: far from a flat membrane the full evaluation is slow, while the
/// narrow band answers there from the bounding box or a sign certificate without any search.
///
/// Const member functions may run concurrently: the trees are built eagerly, queries only read.
#include "levelset/level_set.hpp"
#include "levelset/oriented_surface.hpp"

#include <memory>

namespace wmbp::levelset {

/// A point of a surface and the facet that holds it.
template <int dim>
struct SurfacePoint {
  std::int32_t facet = -1;
  Point<dim> point;  ///< [m]
};

template <int dim>
class SurfaceDistance final : public LevelSet<dim> {
 public:
  /// A closed surface of either orientation (see OrientedSurface for what is checked).
  explicit SurfaceDistance(ClosedSurface<dim> surface);
  ~SurfaceDistance() override;
  SurfaceDistance(SurfaceDistance&&) noexcept;
  SurfaceDistance& operator=(SurfaceDistance&&) noexcept;

  /// New positions of all vertices [m], same connectivity; rebuilds the tree.
  void move_vertices(std::span<const Point<dim>> vertices_m);

  /// The surface with its facets oriented outwards.
  const ClosedSurface<dim>& surface() const { return surface_.surface(); }

  double value(const Point<dim>& x) const override;
  /// (x − c)/|x − c| times the sign, c the closest point; the unit pseudo-normal on the surface.
  Vector<dim> gradient(const Point<dim>& x) const override;
  DistanceQuality quality() const override { return DistanceQuality::exact; }
  /// The closest point of the surface to x (where a fluid interface point meets the structure).
  SurfacePoint<dim> closest_point(const Point<dim>& x) const;

 protected:
  /// Within the band the exact signed distance. Outside it ±band_m, with the sign of the full
  /// evaluation: points farther than band_m from the surface's bounding box are fluid; for the
  /// others the search stops at band_m, and the sign comes from a ball known to be free of the
  /// surface (from earlier points of the batch) that holds the point, or else from one full search.
  void evaluate(std::span<const Point<dim>> points, double band_m, std::span<double> phi) const override;

 private:
  struct Tree;

  OrientedSurface<dim> surface_;
  std::unique_ptr<Tree> tree_;
};

extern template class SurfaceDistance<2>;
extern template class SurfaceDistance<3>;

}  // namespace wmbp::levelset
