#include "fsi/structure_surface.hpp"

#include "mesh/reference_simplex.hpp"

#include <algorithm>

namespace wmbp::fsi {
namespace {

/// The local dof of the P2 midpoint of the edge between local vertices a and b of a cell.
template <int dim>
int midpoint_dof(int a, int b) {
  const auto& edges = mesh::ReferenceSimplex<dim>::edges;
  for (int e = 0; e < int(edges.size()); ++e)
    if ((edges[e][0] == a && edges[e][1] == b) || (edges[e][0] == b && edges[e][1] == a)) return dim + 1 + e;
  throw std::logic_error("structure surface: no edge between the local vertices");
}

/// The barycentric coordinates of y in the (dim-1)-simplex of `corners`, y on its plane.
template <int dim>
std::array<double, dim> barycentric(const std::array<Point<dim>, dim>& corners, const Point<dim>& y) {
  Eigen::Matrix<double, dim, dim - 1> edges;
  for (int k = 1; k < dim; ++k) edges.col(k - 1) = corners[k] - corners[0];
  const Eigen::Matrix<double, dim - 1, 1> along =
      (edges.transpose() * edges).ldlt().solve(edges.transpose() * (y - corners[0]));
  std::array<double, dim> lambda;
  lambda[0] = 1.0 - along.sum();
  for (int k = 1; k < dim; ++k) lambda[k] = along[k - 1];
  // The closest point lies in the piece: clamp the rounding.
  double sum = 0.0;
  for (double& l : lambda) sum += (l = std::max(l, 0.0));
  for (double& l : lambda) l /= sum;
  return lambda;
}

}  // namespace

template <int dim>
Index StructureSurface<dim>::surface_vertex(Index dof, const std::vector<Point<dim>>& dof_points) {
  if (vertex_of_dof_[dof] == mesh::no_index) {
    vertex_of_dof_[dof] = static_cast<Index>(node_dofs_.size());
    node_dofs_.push_back(dof);
    rest_.push_back(dof_points[dof]);
  }
  return vertex_of_dof_[dof];
}

template <int dim>
StructureSurface<dim>::StructureSurface(const fem::DofMap<dim>& dofs)
    : dofs_(&dofs), vertex_of_dof_(dofs.n_dofs(), mesh::no_index) {
  const mesh::SimplexMesh<dim>& mesh = dofs.mesh();
  const std::vector<Point<dim>> dof_points = dofs.dof_coordinates();
  levelset::ClosedSurface<dim> surface;
  for (const Index f : mesh.boundary_facets()) {
    const mesh::Facet<dim>& facet = mesh.facet(f);
    const Index cell = facet.cells[0];
    const int opposite = facet.local_index[0];
    std::array<int, dim> corners = mesh::ReferenceSimplex<dim>::facets[opposite];
    // Orient the facet outwards as ClosedSurface counts it (the cell on the left of a segment in
    // 2D, the normal e1 x e2 away from the cell in 3D): det[e1, .., corner 0 - opposite vertex] is
    // negative in 2D and positive in 3D.
    const auto points = mesh.cell_points(cell);
    Eigen::Matrix<double, dim, dim> frame;
    for (int k = 1; k < dim; ++k) frame.col(k - 1) = points[corners[k]] - points[corners[0]];
    frame.col(dim - 1) = points[corners[0]] - points[opposite];
    if ((dim == 2) == (frame.determinant() > 0.0)) std::swap(corners[0], corners[1]);
    const auto cell_dofs = dofs.cell_dofs(cell);
    std::vector<Index> corner_dofs, midpoint_dofs;
    for (const int c : corners) corner_dofs.push_back(cell_dofs[c]);
    if (dofs.degree() == 2)
      for (int k = 0; k < dim; ++k)  // the midpoint of the edge from corner k to corner k + 1
        midpoint_dofs.push_back(cell_dofs[midpoint_dof<dim>(corners[k], corners[(k + 1) % dim])]);
    add_facet_pieces(cell, corner_dofs, midpoint_dofs, dof_points, surface);
  }
  surface.vertices = rest_;
  deformed_ = rest_;
  distance_ = std::make_shared<levelset::SurfaceDistance<dim>>(std::move(surface));
}

template <int dim>
void StructureSurface<dim>::add_facet_pieces(Index cell, const std::vector<Index>& corner_dofs,
                                             const std::vector<Index>& midpoint_dofs,
                                             const std::vector<Point<dim>>& dof_points,
                                             levelset::ClosedSurface<dim>& surface) {
  const auto add = [&](std::array<Index, dim> dofs) {
    std::array<Index, dim> vertices;
    levelset::FacetVertices<dim> facet;
    for (int k = 0; k < dim; ++k) facet[k] = static_cast<std::int32_t>(vertices[k] = surface_vertex(dofs[k], dof_points));
    pieces_.push_back({cell, vertices});
    surface.facets.push_back(facet);
  };
  std::array<Index, dim> corners;
  std::copy(corner_dofs.begin(), corner_dofs.end(), corners.begin());
  if (midpoint_dofs.empty()) return add(corners);
  if constexpr (dim == 2) {
    add({corners[0], midpoint_dofs[0]});
    add({midpoint_dofs[0], corners[1]});
  } else {
    // The red split of the P2 triangle (a, b, c) by its midpoints m_ab, m_bc, m_ca, same orientation.
    const Index a = corners[0], b = corners[1], c = corners[2];
    const Index ab = midpoint_dofs[0], bc = midpoint_dofs[1], ca = midpoint_dofs[2];
    add({a, ab, ca});
    add({ab, b, bc});
    add({ca, bc, c});
    add({ab, bc, ca});
  }
}

template <int dim>
void StructureSurface<dim>::deform(const Eigen::VectorXd& displacement) {
  const Index n_scalar = dofs_->n_dofs();
  for (std::size_t v = 0; v < node_dofs_.size(); ++v)
    for (int c = 0; c < dim; ++c) deformed_[v][c] = rest_[v][c] + displacement[c * n_scalar + node_dofs_[v]];
  distance_->move_vertices(deformed_);
}

template <int dim>
MaterialPoint<dim> StructureSurface<dim>::material_point(const Point<dim>& x) const {
  const levelset::SurfacePoint<dim> closest = distance_->closest_point(x);
  const Piece& piece = pieces_[closest.facet];
  std::array<Point<dim>, dim> corners;
  for (int k = 0; k < dim; ++k) corners[k] = deformed_[piece.vertices[k]];
  const std::array<double, dim> lambda = barycentric<dim>(corners, closest.point);
  Point<dim> position = Point<dim>::Zero();
  for (int k = 0; k < dim; ++k) position += lambda[k] * rest_[piece.vertices[k]];
  return {piece.cell, position, closest.point};
}

template class StructureSurface<2>;
template class StructureSurface<3>;

}  // namespace wmbp::fsi
