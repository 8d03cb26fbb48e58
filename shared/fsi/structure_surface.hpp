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
/// Mirror planes (a sector of a symmetric structure, e.g. the 120-degree membrane between the cut
/// planes, thesis Eq. 3.9): the boundary facets on a symmetry plane are no surface the fluid sees
/// — the fluid's own boundary lies there — so they are left out, and the surface is continued by
/// its mirror images across each plane, which is what the symmetric structure beyond the plane
/// is. The image across a plane leaves out that plane's facets and keeps the others' (they close
/// the image 2 x 120 degrees away, far from the sector); the nodes on the plane are shared with
/// the original, so the union is a closed surface. A fluid point whose closest point lies on an
/// image gets the material point of the original piece (the reflection is its own inverse).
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
#include <string>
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
  /// `mirror_planes`: facet tags of plane boundaries that are symmetry planes (see above);
  /// std::invalid_argument if such a boundary is not plane.
  explicit StructureSurface(const fem::DofMap<dim>& dofs, const std::vector<std::string>& mirror_planes = {});

  /// Moves the surface to the boundary of the structure displaced by `displacement` (in
  /// structure::displacement_layout) and rebuilds the level set.
  void deform(const Eigen::VectorXd& displacement);

  /// The signed distance to the current deformed boundary (negative inside the structure).
  std::shared_ptr<const levelset::SurfaceDistance<dim>> level_set() const { return distance_; }
  /// The material point whose image on the deformed boundary is closest to x.
  MaterialPoint<dim> material_point(const Point<dim>& x) const;

 private:
  /// The reflection across a plane.
  struct Mirror {
    Point<dim> origin;
    Vector<dim> normal;  ///< unit
    Point<dim> operator()(const Point<dim>& x) const { return x - 2.0 * (x - origin).dot(normal) * normal; }
  };
  /// Where the surface vertices come from: the structure itself, or its image in one mirror.
  static constexpr int original = -1;

  /// A piece of the surface: dim surface vertices (boundary nodes) on a facet of `cell`, in the
  /// structure itself or in mirror `image`.
  struct Piece {
    Index cell;
    std::array<Index, dim> vertices;
    int image;
  };
  /// A boundary facet of the structure as scalar dofs, corners in outward order and (P2) midpoint k
  /// on the edge from corner k to corner k + 1.
  struct FacetNodes {
    Index cell;
    std::vector<Index> corners, midpoints;
  };

  FacetNodes facet_nodes(Index facet) const;
  /// The pieces of a boundary facet, in the structure or (reversed: a reflection turns the
  /// orientation) in mirror `image`.
  void add_facet_pieces(const FacetNodes& facet, int image, const std::vector<Point<dim>>& dof_points,
                        levelset::ClosedSurface<dim>& surface);
  /// The surface vertex of a scalar dof in `image`; on the mirror's own plane that of the original.
  Index surface_vertex(Index dof, int image, const std::vector<Point<dim>>& dof_points);
  Point<dim> in_image(const Point<dim>& x, int image) const { return image == original ? x : mirrors_[image](x); }

  const fem::DofMap<dim>* dofs_;
  std::vector<Mirror> mirrors_;
  std::vector<Index> node_dofs_;         ///< the scalar dof of each surface vertex
  std::vector<int> node_images_;         ///< and where it is (original or a mirror)
  std::vector<Point<dim>> rest_;         ///< surface vertices at rest [m]
  std::vector<Point<dim>> deformed_;     ///< and displaced [m]
  std::vector<Piece> pieces_;            ///< one per surface facet, in the surface's facet order
  /// Surface vertex of a scalar dof in the original (index 0) and in each image, or no_index.
  std::vector<std::vector<Index>> vertex_of_dof_;
  /// Per mirror, whether a scalar dof lies on its plane (a node of the plane's facets).
  std::vector<std::vector<bool>> on_mirror_plane_;
  std::shared_ptr<levelset::SurfaceDistance<dim>> distance_;
};

extern template class StructureSurface<2>;
extern template class StructureSurface<3>;

}  // namespace wmbp::fsi
