#pragma once
/// The vertex numbering and the few measures the cutting kernel needs. The numbering is that of
/// mesh::ReferenceSimplex (facet k opposite vertex k, edges in lexicographic order), so that the
/// local facet of a BoundaryFacet is the local facet of the background mesh's cell.
#include "core/point.hpp"
#include "mesh/reference_simplex.hpp"
#include "mesh/simplex_mesh.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <tuple>
#include <utility>

namespace wmbp::cut {

/// Vertex coordinates of a simplex [m].
template <int dim>
using SimplexVertices = std::array<Point<dim>, dim + 1>;

/// Level-set values at the vertices of a simplex [units of φ; m for a signed distance].
template <int dim>
using VertexValues = std::array<double, dim + 1>;

/// The local edge of a dim-simplex joining its vertices a != b.
template <int dim>
constexpr int local_edge(int a, int b) {
  constexpr auto& edges = mesh::ReferenceSimplex<dim>::edges;
  for (int e = 0; e < mesh::ReferenceSimplex<dim>::n_edges; ++e)
    if ((edges[e][0] == a && edges[e][1] == b) || (edges[e][0] == b && edges[e][1] == a)) return e;
  return -1;
}

// The whole cell is measured by mesh::simplex_measure. The pieces are measured below with cross and
// triple products rather than the Gram determinant of mesh::simplex_measure, so that a sliver
// triangle in space keeps its full relative accuracy.

/// Area of a triangle [m^2].
inline double simplex_measure(const Point<2>& a, const Point<2>& b, const Point<2>& c) {
  const Vector<2> u = b - a, v = c - a;
  return 0.5 * std::abs(u.x() * v.y() - u.y() * v.x());
}

/// Volume of a tetrahedron [m^3].
inline double simplex_measure(const Point<3>& a, const Point<3>& b, const Point<3>& c,
                              const Point<3>& d) {
  return std::abs((b - a).dot((c - a).cross(d - a))) / 6.0;
}

/// Length of a segment [m].
inline double simplex_measure(const Point<2>& a, const Point<2>& b) { return (b - a).norm(); }

/// Area of a triangle in space [m^2].
inline double simplex_measure(const Point<3>& a, const Point<3>& b, const Point<3>& c) {
  return 0.5 * (b - a).cross(c - a).norm();
}

/// Measure of the simplex whose n vertices are point_of(ids[0]), ..., point_of(ids[n-1]) [m^(n-1)].
template <class Ids, class PointOf>
double measure_of(const Ids& ids, PointOf&& point_of) {
  return [&]<std::size_t... i>(std::index_sequence<i...>) {
    return simplex_measure(point_of(ids[i])...);
  }(std::make_index_sequence<std::tuple_size_v<Ids>>{});
}

/// Measure of the simplex with the vertices x [m^(n-1)], by the formulas above.
template <int dim, std::size_t n>
double measure_of_points(const std::array<Point<dim>, n>& x) {
  return measure_of(x, [](const Point<dim>& p) -> const Point<dim>& { return p; });
}

/// Gradient of the linear interpolant of the vertex values v on the simplex x [units of φ / m].
template <int dim>
Vector<dim> linear_gradient(const SimplexVertices<dim>& x, const VertexValues<dim>& v) {
  Eigen::Matrix<double, dim, dim> edges_transposed;
  Vector<dim> increments;
  for (int i = 0; i < dim; ++i) {
    edges_transposed.row(i) = (x[i + 1] - x[0]).transpose();
    increments(i) = v[i + 1] - v[0];
  }
  return edges_transposed.partialPivLu().solve(increments);
}

/// Barycentric coordinates of x with respect to the simplex with these vertices [-]: the weights
/// of the linear interpolant at x, all in [0, 1] inside the simplex, some negative outside.
template <int dim>
std::array<double, dim + 1> barycentric_coordinates(const SimplexVertices<dim>& vertices, const Point<dim>& x) {
  Eigen::Matrix<double, dim, dim> edges;
  for (int k = 0; k < dim; ++k) edges.col(k) = vertices[k + 1] - vertices[0];
  const Vector<dim> lambda = edges.inverse() * (x - vertices[0]);
  std::array<double, dim + 1> coordinates;
  coordinates[0] = 1.0 - lambda.sum();
  for (int k = 0; k < dim; ++k) coordinates[k + 1] = lambda[k];
  return coordinates;
}

/// Largest distance from vertex i to the other vertices [m]: the ball of that radius about x[i]
/// contains the whole simplex.
template <int dim>
double reach_from_vertex(const SimplexVertices<dim>& x, int i) {
  double reach = 0.0;
  for (int j = 0; j <= dim; ++j) reach = std::max(reach, (x[j] - x[i]).norm());
  return reach;
}

}  // namespace wmbp::cut
