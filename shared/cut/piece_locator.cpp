#include "cut/piece_locator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wmbp::cut {
namespace {

/// Tolerance on the barycentric coordinates of a point inside a piece [-].
constexpr double inside_tolerance = 1e-12;
/// Cap on the buckets along each axis: one bucket per leaf up to depth 4 (the deepest in 3D); the
/// deeper refinements of triangles share buckets rather than allocate up to 128^2 of them.
constexpr int max_buckets_per_axis = 16;
/// Margin by which a piece's bucket range is widened, in reference coordinates [-], so that a
/// point on a bucket's edge finds the pieces on both sides.
constexpr double bucket_margin = 1e-9;

/// Visits every bucket of the box [lower, upper] of bucket indices (inclusive), by linear index.
template <int dim, class Visit>
void for_each_bucket(const std::array<int, dim>& lower, const std::array<int, dim>& upper, int per_axis,
                     Visit&& visit) {
  std::array<int, dim> i = lower;
  for (;;) {
    int linear = 0;
    for (int k = dim - 1; k >= 0; --k) linear = linear * per_axis + i[k];
    visit(linear);
    int k = 0;
    for (; k < dim && i[k] == upper[k]; ++k) i[k] = lower[k];
    if (k == dim) return;
    ++i[k];
  }
}

}  // namespace

template <int dim>
void PieceLocator<dim>::index(const CellCut<dim>& cell_cut, const SimplexVertices<dim>& corners) {
  cut_ = &cell_cut;
  origin_ = corners[0];
  Eigen::Matrix<double, dim, dim> jacobian;
  for (int k = 0; k < dim; ++k) jacobian.col(k) = corners[k + 1] - corners[0];
  inverse_jacobian_ = jacobian.inverse();
  buckets_per_axis_ = std::min(1 << cell_cut.refinement_depth, max_buckets_per_axis);
  int n_buckets = 1;
  for (int k = 0; k < dim; ++k) n_buckets *= buckets_per_axis_;

  // two passes over the pieces' bucket ranges: count, then fill (compressed rows)
  lower_.resize(cell_cut.fluid.size());
  upper_.resize(cell_cut.fluid.size());
  piece_origins_.resize(cell_cut.fluid.size());
  piece_inverses_.resize(cell_cut.fluid.size());
  for (std::size_t p = 0; p < cell_cut.fluid.size(); ++p) {
    const SimplexVertices<dim> vertices = piece_vertices(cell_cut, cell_cut.fluid[p]);
    Eigen::Matrix<double, dim, dim> edges;
    for (int k = 0; k < dim; ++k) edges.col(k) = vertices[k + 1] - vertices[0];
    piece_origins_[p] = vertices[0];
    piece_inverses_[p] = edges.inverse();
    Vector<dim> low = Vector<dim>::Constant(std::numeric_limits<double>::infinity()), high = -low;
    for (const PointIndex v : cell_cut.fluid[p].vertices) {
      const Vector<dim> xi = reference_coordinates(cell_cut.points[v]);
      low = low.cwiseMin(xi);
      high = high.cwiseMax(xi);
    }
    for (int k = 0; k < dim; ++k) {
      lower_[p][k] = bucket_along_axis(low[k] - bucket_margin);
      upper_[p][k] = bucket_along_axis(high[k] + bucket_margin);
    }
  }
  bucket_begin_.assign(n_buckets + 1, 0);
  for (std::size_t p = 0; p < cell_cut.fluid.size(); ++p)
    for_each_bucket<dim>(lower_[p], upper_[p], buckets_per_axis_, [&](int b) { ++bucket_begin_[b + 1]; });
  for (int b = 0; b < n_buckets; ++b) bucket_begin_[b + 1] += bucket_begin_[b];
  pieces_.resize(bucket_begin_[n_buckets]);
  filled_.assign(bucket_begin_.begin(), bucket_begin_.end() - 1);
  for (std::size_t p = 0; p < cell_cut.fluid.size(); ++p)
    for_each_bucket<dim>(lower_[p], upper_[p], buckets_per_axis_, [&](int b) { pieces_[filled_[b]++] = int(p); });
}

template <int dim>
int PieceLocator<dim>::component_at(const Point<dim>& x) const {
  const Vector<dim> xi = reference_coordinates(x);
  int bucket = 0;
  for (int k = dim - 1; k >= 0; --k) bucket = bucket * buckets_per_axis_ + bucket_along_axis(xi[k]);
  for (int i = bucket_begin_[bucket]; i < bucket_begin_[bucket + 1]; ++i) {
    const int p = pieces_[i];
    const Vector<dim> lambda = piece_inverses_[p] * (x - piece_origins_[p]);
    if (lambda.minCoeff() >= -inside_tolerance && lambda.sum() <= 1.0 + inside_tolerance)
      return cut_->fluid[p].component;
  }
  return -1;
}

template <int dim>
Vector<dim> PieceLocator<dim>::reference_coordinates(const Point<dim>& x) const {
  return inverse_jacobian_ * (x - origin_);
}

template <int dim>
int PieceLocator<dim>::bucket_along_axis(double xi) const {
  return std::clamp(int(std::floor(xi * buckets_per_axis_)), 0, buckets_per_axis_ - 1);
}

template class PieceLocator<2>;
template class PieceLocator<3>;

}  // namespace wmbp::cut
