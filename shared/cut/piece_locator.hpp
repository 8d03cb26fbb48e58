#pragma once
/// Point location among the fluid pieces of one cut cell. The pieces of a refined cut are small
/// (leaves of the red refinement and their clipped parts) and many (hundreds in 3D), so they are
/// sorted into a lattice of buckets over the reference coordinates of the background cell, one
/// bucket per leaf size along each axis (at most 16): a query tests the few pieces of its bucket
/// only, each with a precomputed inverse map.
#include "cut/cell_cut.hpp"
#include "cut/simplex_geometry.hpp"

#include <array>
#include <vector>

namespace wmbp::cut {

/// Vertex coordinates of a sub-simplex of a cut [m].
template <int dim>
SimplexVertices<dim> piece_vertices(const CellCut<dim>& cell_cut, const SubSimplex<dim>& piece) {
  SimplexVertices<dim> vertices;
  for (int i = 0; i <= dim; ++i) vertices[i] = cell_cut.points[piece.vertices[i]];
  return vertices;
}

template <int dim>
class PieceLocator {
 public:
  /// Sorts the fluid pieces of `cell_cut`, the cut of the background cell with these corners [m],
  /// into buckets; cell_cut must outlive the queries. Reuses its memory.
  void index(const CellCut<dim>& cell_cut, const SimplexVertices<dim>& corners);

  /// The component of the fluid piece that contains x (up to a relative 1e-12 of its size), or -1
  /// if x lies in none.
  int component_at(const Point<dim>& x) const;

 private:
  /// Reference coordinates ξ of x in the background cell (λ_1 .. λ_dim) [-].
  Vector<dim> reference_coordinates(const Point<dim>& x) const;
  /// Bucket of a reference coordinate along one axis.
  int bucket_along_axis(double xi) const;

  const CellCut<dim>* cut_ = nullptr;
  Point<dim> origin_;
  Eigen::Matrix<double, dim, dim> inverse_jacobian_;
  int buckets_per_axis_ = 1;
  /// Pieces of bucket b: pieces_[bucket_begin_[b] .. bucket_begin_[b + 1] - 1].
  std::vector<int> bucket_begin_;
  std::vector<int> pieces_;
  /// x0 and J⁻¹ of the affine map of each piece, for its barycentric coordinates.
  std::vector<Point<dim>> piece_origins_;
  std::vector<Eigen::Matrix<double, dim, dim>> piece_inverses_;
  /// Scratch of index(): the range of buckets of each piece, and the fill position of each bucket.
  std::vector<std::array<int, dim>> lower_, upper_;
  std::vector<int> filled_;
};

extern template class PieceLocator<2>;
extern template class PieceLocator<3>;

}  // namespace wmbp::cut
