#pragma once
/// The boundary of a structure's Lagrangian mesh as the fluid sees it (thesis §3.4.2): the deformed
/// structure cuts the fixed fluid mesh, so its boundary, moved by the displacement of the last time
/// level (the explicit geometric coupling of the thesis, Ω^f ≈ Ω^f(d^n)), is a level set of the
/// cut (a levelset::SurfaceDistance, negative inside the structure); and the Nitsche coupling
/// (Eq. 3.36) needs, at each quadrature point x of the fluid side of the interface, the material
/// point of the structure there, to evaluate the structure's basis.
///
/// The surface runs through the boundary nodes of the dof map: one piece per boundary facet for
/// P1; for P2 two segments (vertex, midpoint, vertex) in 2D and four triangles (the red split by
/// the edge midpoints) in 3D, so that the cut sees the deformed P2 boundary as the polygon or
/// triangle surface through its nodes. A fluid point x is mapped to the closest point of the
/// deformed surface, and that point, by its barycentric coordinates in its piece, to the same
/// position in the piece at rest: the material point X, in the cell that owns the boundary facet.
///
/// 2D (planar, or the (r,z) cross-section in axisymmetry) and 3D.
///
/// Sample use:
///   fsi::StructureSurface<2> surface(beam.dofs());
///   surface.deform(newmark.state().displacement);      // before each cut
///   cut_with(surface.level_set());
///   const fsi::MaterialPoint<2> at = surface.material_point(x);   // basis of cell at.cell at at.position
#include "fem/dof_map.hpp"
#include "levelset/surface_distance.hpp"

#include <Eigen/Core>

#include <array>
#include <memory>
#include <vector>

namespace wmbp::fsi {

using mesh::Index;

/// A point of the structure at rest.
template <int dim>
struct MaterialPoint {
  Index cell = mesh::no_index;  ///< cell of the structure mesh
  Point<dim> position;          ///< X, in the reference configuration [m]
  Point<dim> deformed;          ///< its image on the deformed surface polygon [m]
};

template <int dim>
class StructureSurface {
 public:
  /// The boundary of the mesh of `dofs` (degree 1 or 2), undeformed; `dofs` must outlive this.
  explicit StructureSurface(const fem::DofMap<dim>& dofs);

  /// Moves the surface to the boundary of the structure displaced by `displacement` (in
  /// structure::displacement_layout) and rebuilds the level set.
  void deform(const Eigen::VectorXd& displacement);

  /// The signed distance to the current deformed boundary (negative inside the structure).
  std::shared_ptr<const levelset::SurfaceDistance<dim>> level_set() const { return distance_; }
  /// The material point whose image on the deformed boundary is closest to x.
  MaterialPoint<dim> material_point(const Point<dim>& x) const;

 private:
  /// A piece of the surface: dim surface vertices (boundary nodes) on a facet of `cell`.
  struct Piece {
    Index cell;
    std::array<Index, dim> vertices;
  };

  /// Adds the pieces of a boundary facet of `cell` from its corner and (P2) midpoint nodes as
  /// scalar dofs, corners in outward order, midpoint k on the edge from corner k to corner k + 1.
  void add_facet_pieces(Index cell, const std::vector<Index>& corner_dofs, const std::vector<Index>& midpoint_dofs,
                        const std::vector<Point<dim>>& dof_points, levelset::ClosedSurface<dim>& surface);
  Index surface_vertex(Index dof, const std::vector<Point<dim>>& dof_points);

  const fem::DofMap<dim>* dofs_;
  std::vector<Index> node_dofs_;         ///< the scalar dof of each surface vertex
  std::vector<Point<dim>> rest_;         ///< surface vertices at rest [m]
  std::vector<Point<dim>> deformed_;     ///< and displaced [m]
  std::vector<Piece> pieces_;            ///< one per surface facet, in the surface's facet order
  std::vector<Index> vertex_of_dof_;     ///< surface vertex of a scalar dof, or no_index
  std::shared_ptr<levelset::SurfaceDistance<dim>> distance_;
};

extern template class StructureSurface<2>;
extern template class StructureSurface<3>;

}  // namespace wmbp::fsi
