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

/// The unit normal of a facet's plane.
template <int dim>
Vector<dim> facet_plane_normal(const std::array<Point<dim>, dim>& corners) {
  Vector<dim> normal;
  if constexpr (dim == 2) normal = Vector<2>(corners[0][1] - corners[1][1], corners[1][0] - corners[0][0]);
  else normal = (corners[1] - corners[0]).cross(corners[2] - corners[0]);
  return normal.normalized();
}

}  // namespace

template <int dim>
auto StructureSurface<dim>::facet_nodes(Index f) const -> FacetNodes {
  const mesh::SimplexMesh<dim>& mesh = dofs_->mesh();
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
  const auto cell_dofs = dofs_->cell_dofs(cell);
  FacetNodes nodes{cell, {}, {}};
  for (const int c : corners) nodes.corners.push_back(cell_dofs[c]);
  if (dofs_->degree() == 2)
    for (int k = 0; k < dim; ++k)  // the midpoint of the edge from corner k to corner k + 1
      nodes.midpoints.push_back(cell_dofs[midpoint_dof<dim>(corners[k], corners[(k + 1) % dim])]);
  return nodes;
}

template <int dim>
Index StructureSurface<dim>::surface_vertex(Index dof, int image, const std::vector<Point<dim>>& dof_points) {
  const int source = image != original && on_mirror_plane_[image][dof] ? original : image;
  Index& vertex = vertex_of_dof_[source + 1][dof];
  if (vertex == mesh::no_index) {
    vertex = static_cast<Index>(node_dofs_.size());
    node_dofs_.push_back(dof);
    node_images_.push_back(source);
    rest_.push_back(in_image(dof_points[dof], source));
  }
  return vertex;
}

template <int dim>
StructureSurface<dim>::StructureSurface(const fem::DofMap<dim>& dofs, const std::vector<std::string>& mirror_planes)
    : dofs_(&dofs), vertex_of_dof_(mirror_planes.size() + 1, std::vector<Index>(dofs.n_dofs(), mesh::no_index)) {
  const mesh::SimplexMesh<dim>& mesh = dofs.mesh();
  const std::vector<Point<dim>> dof_points = dofs.dof_coordinates();
  std::vector<int> plane_of_facet(mesh.n_facets(), original);
  for (const std::string& name : mirror_planes) {
    const int plane = static_cast<int>(mirrors_.size());
    const std::vector<Index> facets = mesh.facets_with_tag(name);
    if (facets.empty()) throw std::invalid_argument("structure surface: the mirror plane " + name + " has no facets");
    const auto first = mesh.facet_points(facets.front());
    const Mirror mirror{first[0], facet_plane_normal<dim>(first)};
    on_mirror_plane_.emplace_back(dofs.n_dofs(), false);
    double extent = 0.0, off_plane = 0.0;
    for (const Index f : facets) {
      plane_of_facet[f] = plane;
      const FacetNodes nodes = facet_nodes(f);
      for (const auto* list : {&nodes.corners, &nodes.midpoints})
        for (const Index dof : *list) {
          on_mirror_plane_[plane][dof] = true;
          extent = std::max(extent, (dof_points[dof] - mirror.origin).norm());
          off_plane = std::max(off_plane, std::abs((dof_points[dof] - mirror.origin).dot(mirror.normal)));
        }
    }
    if (off_plane > 1e-9 * extent)
      throw std::invalid_argument("structure surface: the mirror boundary " + name + " is not plane (a node " +
                                  std::to_string(off_plane) + " m off it)");
    mirrors_.push_back(mirror);
  }
  levelset::ClosedSurface<dim> surface;
  for (int image = original; image < int(mirrors_.size()); ++image)
    for (const Index f : mesh.boundary_facets()) {
      // The structure without its symmetry planes; each image without its own plane.
      const int plane = plane_of_facet[f];
      if (image == original ? plane != original : plane == image) continue;
      add_facet_pieces(facet_nodes(f), image, dof_points, surface);
    }
  surface.vertices = rest_;
  deformed_ = rest_;
  distance_ = std::make_shared<levelset::SurfaceDistance<dim>>(std::move(surface));
}

template <int dim>
void StructureSurface<dim>::add_facet_pieces(const FacetNodes& facet, int image,
                                             const std::vector<Point<dim>>& dof_points,
                                             levelset::ClosedSurface<dim>& surface) {
  const auto add = [&](std::array<Index, dim> dofs) {
    std::array<Index, dim> vertices;
    for (int k = 0; k < dim; ++k) vertices[k] = surface_vertex(dofs[k], image, dof_points);
    if (image != original) std::swap(vertices[0], vertices[1]);
    levelset::FacetVertices<dim> piece;
    for (int k = 0; k < dim; ++k) piece[k] = static_cast<std::int32_t>(vertices[k]);
    pieces_.push_back({facet.cell, vertices, image});
    surface.facets.push_back(piece);
  };
  std::array<Index, dim> corners;
  std::copy(facet.corners.begin(), facet.corners.end(), corners.begin());
  if (facet.midpoints.empty()) return add(corners);
  const std::vector<Index>& midpoints = facet.midpoints;
  if constexpr (dim == 2) {
    add({corners[0], midpoints[0]});
    add({midpoints[0], corners[1]});
  } else {
    // The red split of the P2 triangle (a, b, c) by its midpoints m_ab, m_bc, m_ca, same orientation.
    const Index a = corners[0], b = corners[1], c = corners[2];
    const Index ab = midpoints[0], bc = midpoints[1], ca = midpoints[2];
    add({a, ab, ca});
    add({ab, b, bc});
    add({ca, bc, c});
    add({ab, bc, ca});
  }
}

template <int dim>
void StructureSurface<dim>::deform(const Eigen::VectorXd& displacement) {
  const Index n_scalar = dofs_->n_dofs();
  for (std::size_t v = 0; v < node_dofs_.size(); ++v) {
    Vector<dim> d;
    for (int c = 0; c < dim; ++c) d[c] = displacement[c * n_scalar + node_dofs_[v]];
    const int image = node_images_[v];
    // a reflection turns the displacement by I - 2 n n^T
    if (image != original) d -= 2.0 * d.dot(mirrors_[image].normal) * mirrors_[image].normal;
    deformed_[v] = rest_[v] + d;
  }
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
  // Back from an image: the nodes it shares with the original lie on the plane, which the
  // reflection keeps, so the reflected position is the original piece's.
  return {piece.cell, in_image(position, piece.image), in_image(closest.point, piece.image)};
}

template class StructureSurface<2>;
template class StructureSurface<3>;

}  // namespace wmbp::fsi
