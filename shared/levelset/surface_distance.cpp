#include "levelset/surface_distance.hpp"

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace wmbp::levelset {
namespace {

// Closest-point queries need no exact predicates; CGAL recommends the plain double kernel for them.
using Kernel = CGAL::Simple_cartesian<double>;
using CgalPoint = Kernel::Point_3;

/// CGAL's AABB tree is three-dimensional: the plane is embedded as z = 0.
CgalPoint to_cgal(const Point<2>& x) { return {x[0], x[1], 0.0}; }
CgalPoint to_cgal(const Point<3>& x) { return {x[0], x[1], x[2]}; }

template <int dim>
Point<dim> from_cgal(const CgalPoint& p) {
  if constexpr (dim == 2)
    return {p.x(), p.y()};
  else
    return {p.x(), p.y(), p.z()};
}

template <int dim>
struct CgalFacet;

template <>
struct CgalFacet<2> {
  using Object = Kernel::Segment_3;
  using Primitive = CGAL::AABB_segment_primitive<Kernel, std::vector<Object>::const_iterator>;
  static Object make(const std::array<Point<2>, 2>& c) { return {to_cgal(c[0]), to_cgal(c[1])}; }
};

template <>
struct CgalFacet<3> {
  using Object = Kernel::Triangle_3;
  using Primitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<Object>::const_iterator>;
  static Object make(const std::array<Point<3>, 3>& c) {
    return {to_cgal(c[0]), to_cgal(c[1]), to_cgal(c[2])};
  }
};

/// Offset x − c from the closest point c and the side of x [m, ±1].
template <int dim>
struct Projection {
  Vector<dim> offset;
  double sign;

  double signed_distance() const { return sign * offset.norm(); }
};

/// A ball that holds no point of the surface, so φ has one sign in it. Kept centred on the latest
/// point of a sweep through the cloud, so that the next points of a structured cloud fall into it.
template <int dim>
struct SignCertificate {
  Point<dim> center = Point<dim>::Zero();
  double radius_m = 0.0;
  double sign = 1.0;

  /// Radius of the ball about x inside the certificate's ball [m]; <= 0 if x is not in it.
  double reach(const Point<dim>& x) const { return radius_m - (x - center).norm(); }

  /// Re-centres on x, known to be free of the surface within free_radius_m and of side sign_of_x.
  void move_to(const Point<dim>& x, double free_radius_m, double sign_of_x) {
    radius_m = std::max(free_radius_m, reach(x));
    center = x;
    sign = sign_of_x;
  }
};

}  // namespace

template <int dim>
struct SurfaceDistance<dim>::Tree {
  using AabbTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, typename CgalFacet<dim>::Primitive>>;
  /// A point of the surface with its facet, or (with no_facet()) the limit of a bounded search.
  using Hit = typename AabbTree::Point_and_primitive_id;

  std::vector<typename CgalFacet<dim>::Object> facets;
  AabbTree tree;
  Eigen::AlignedBox<double, dim> bounding_box;

  void rebuild(const OrientedSurface<dim>& surface) {
    const auto n_facets = static_cast<std::int32_t>(surface.surface().facets.size());
    facets.resize(n_facets);
    for (std::int32_t f = 0; f < n_facets; ++f) facets[f] = CgalFacet<dim>::make(surface.facet_corners(f));
    tree.rebuild(facets.cbegin(), facets.cend());
    // Built now rather than lazily on the first query, so that concurrent queries only read.
    tree.accelerate_distance_queries();
    bounding_box.setEmpty();
    for (const auto& vertex : surface.surface().vertices) bounding_box.extend(vertex);
  }

  static bool within(const Point<dim>& x, const Hit& hit, double distance_m) {
    return (from_cgal<dim>(hit.first) - x).norm() < distance_m;
  }

  static Hit closer_hit(const CgalPoint& query, const Hit& a, const Hit& b) {
    return CGAL::squared_distance(query, a.first) <= CGAL::squared_distance(query, b.first) ? a : b;
  }

  auto no_facet() const { return facets.cend(); }
  std::int32_t facet_index(const Hit& hit) const { return static_cast<std::int32_t>(hit.second - facets.cbegin()); }

  /// Where x lies with respect to a hit on the surface: sign from the pseudo-normal of its feature.
  Projection<dim> project(const OrientedSurface<dim>& surface, const Point<dim>& x, const Hit& hit) const {
    const Point<dim> closest = from_cgal<dim>(hit.first);
    const Vector<dim> offset = x - closest;
    return {offset, offset.dot(surface.pseudo_normal(facet_index(hit), closest)) < 0.0 ? -1.0 : 1.0};
  }

  /// A fake hit at distance band_m from x: a search started from it finds only facets nearer.
  Hit band_limit(const Point<dim>& x, double band_m) const {
    return {to_cgal(Point<dim>(x + band_m * Vector<dim>::Unit(0))), no_facet()};
  }
};

template <int dim>
SurfaceDistance<dim>::SurfaceDistance(ClosedSurface<dim> surface)
    : surface_(std::move(surface)), tree_(std::make_unique<Tree>()) {
  tree_->rebuild(surface_);
}

template <int dim>
SurfaceDistance<dim>::~SurfaceDistance() = default;
template <int dim>
SurfaceDistance<dim>::SurfaceDistance(SurfaceDistance&&) noexcept = default;
template <int dim>
SurfaceDistance<dim>& SurfaceDistance<dim>::operator=(SurfaceDistance&&) noexcept = default;

template <int dim>
void SurfaceDistance<dim>::move_vertices(std::span<const Point<dim>> vertices_m) {
  surface_.move_vertices(vertices_m);
  tree_->rebuild(surface_);
}

template <int dim>
double SurfaceDistance<dim>::value(const Point<dim>& x) const {
  const auto hit = tree_->tree.closest_point_and_primitive(to_cgal(x));
  return tree_->project(surface_, x, hit).signed_distance();
}

template <int dim>
SurfacePoint<dim> SurfaceDistance<dim>::closest_point(const Point<dim>& x) const {
  const auto hit = tree_->tree.closest_point_and_primitive(to_cgal(x));
  return {tree_->facet_index(hit), from_cgal<dim>(hit.first)};
}

template <int dim>
Vector<dim> SurfaceDistance<dim>::gradient(const Point<dim>& x) const {
  const auto hit = tree_->tree.closest_point_and_primitive(to_cgal(x));
  const Projection<dim> projection = tree_->project(surface_, x, hit);
  if (projection.offset.norm() > 0.0) return projection.sign * projection.offset.normalized();
  return surface_.pseudo_normal(tree_->facet_index(hit), from_cgal<dim>(hit.first)).normalized();
}

template <int dim>
void SurfaceDistance<dim>::evaluate(std::span<const Point<dim>> points, double band_m,
                                    std::span<double> phi) const {
  if (points.empty()) return;
  const Tree& tree = *tree_;
  // Any surface point is a valid start of a search; the previous closest point is usually a good one.
  typename Tree::Hit nearest = tree.tree.best_hint(to_cgal(points.front()));
  SignCertificate<dim> certificate;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Point<dim>& x = points[i];
    if (tree.bounding_box.exteriorDistance(x) >= band_m) {
      phi[i] = band_m;  // the body lies inside its bounding box, so x is in the fluid
      continue;
    }
    const double reach = certificate.reach(x);
    if (reach >= band_m) {  // the whole band about x is free of the surface: no search at all
      phi[i] = certificate.sign * band_m;
      certificate.move_to(x, band_m, certificate.sign);
      continue;
    }
    const CgalPoint query = to_cgal(x);
    // The previous closest point seeds the search if it lies in the band (as in a structured cloud);
    // else the closer of it and the nearest vertex from CGAL's kd-tree. The full evaluation has no
    // band to judge the seed by and always asks the kd-tree.
    if (band_m == unbounded_band || !tree.within(x, nearest, band_m))
      nearest = tree.closer_hit(query, nearest, tree.tree.best_hint(query));
    const auto hit = tree.tree.closest_point_and_primitive(
        query, tree.within(x, nearest, band_m) ? nearest : tree.band_limit(x, band_m));
    if (hit.second != tree.no_facet()) {
      nearest = hit;
      const Projection<dim> projection = tree.project(surface_, x, hit);
      phi[i] = projection.signed_distance();
      certificate.move_to(x, projection.offset.norm(), projection.sign);
      continue;
    }
    // No facet within the band: only the sign is needed, from the certificate or one full search.
    if (reach > 0.0) {
      certificate.move_to(x, band_m, certificate.sign);
    } else {
      nearest = tree.tree.closest_point_and_primitive(query, nearest);
      const Projection<dim> projection = tree.project(surface_, x, nearest);
      certificate.move_to(x, projection.offset.norm(), projection.sign);
    }
    phi[i] = certificate.sign * band_m;
  }
}

template class SurfaceDistance<2>;
template class SurfaceDistance<3>;

}  // namespace wmbp::levelset
