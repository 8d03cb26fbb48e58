#pragma once
/// The result of cutting one background simplex K by the level set of the bodies (thesis §3.4.1):
/// its class (fluid, cut or hidden element), the sub-simplices of its fluid part {φ_h > 0} and of
/// its body part {φ_h < 0}, the interface facets {φ_h = 0} ∩ K, and the connected fluid components
/// (the sub-elements P_i^K of a split element, Eq. 3.22). Computed for every cut cell at every time
/// step, so it is compact: 16-bit indices into one point list per cell, nothing stored for cells
/// that are entirely fluid or hidden.
#include "core/point.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace wmbp::cut {

enum class CellKind : std::uint8_t {
  fluid,   ///< K lies in the fluid: integrate over K itself
  cut,     ///< K meets the interface: integrate over its fluid sub-simplices
  hidden,  ///< K lies in the body: no fluid dofs live on it
};

/// Index into CellCut::points.
using PointIndex = std::uint16_t;
/// Number of a fluid component of one cell, 0 .. component_count - 1.
using ComponentId = std::uint16_t;

/// A triangle (dim = 2) or tetrahedron (dim = 3) of the fluid or of the body part of a cell.
template <int dim>
struct SubSimplex {
  std::array<PointIndex, dim + 1> vertices;
  /// Fluid component of a fluid piece; 0 for body pieces (components are a fluid notion).
  ComponentId component;
  double measure;  ///< area [m^2] or volume [m^3]
};

/// A segment (dim = 2) or triangle (dim = 3) of the interface {φ_h = 0}, seen from the fluid. An
/// interface lying on a facet of K (its vertices snapped onto it) belongs to the cell on the fluid
/// side only, so that it is counted once over the mesh. Where leaves of different refinement
/// depths meet, their interpolants differ on the shared facet; the part of it that is fluid for
/// one leaf and body for the other is an interface facet too, with the facet's normal, so that the
/// fluid part of K is closed.
template <int dim>
struct InterfaceFacet {
  std::array<PointIndex, dim> vertices;
  /// The fluid component on the side the normal points to.
  ComponentId component;
  Vector<dim> normal;  ///< unit normal pointing into the fluid: ∇φ_h / |∇φ_h| [-]
  double measure;      ///< length [m] or area [m^2]
};

/// A piece of the fluid part of one of the background cell's own facets, with the component that
/// touches it: neighbouring cells glue their components through these (XFEM, thesis Eq. 3.24).
template <int dim>
struct BoundaryFacet {
  std::array<PointIndex, dim> vertices;
  ComponentId component;
  std::uint8_t cell_facet;  ///< local facet of K, numbered by the vertex it omits
  double measure;           ///< length [m] or area [m^2]
};

template <int dim>
struct CellCut {
  CellKind kind = CellKind::fluid;
  /// Number of connected fluid components: 0 hidden, 1 fluid or cut, >= 2 split element.
  ComponentId component_count = 0;
  /// Deepest refinement level among the leaves that were clipped (0: K itself).
  std::uint8_t refinement_depth = 0;

  double cell_measure = 0.0;       ///< |K| [m^dim]
  double fluid_measure = 0.0;      ///< |K ∩ {φ_h > 0}| [m^dim]
  double body_measure = 0.0;       ///< |K ∩ {φ_h < 0}| [m^dim]
  double interface_measure = 0.0;  ///< |K ∩ {φ_h = 0}| seen from the fluid [m^(dim-1)]

  /// Vertices of all pieces below [m]; empty unless kind == cut.
  std::vector<Point<dim>> points;
  std::vector<SubSimplex<dim>> fluid;
  /// Empty when CutOptions::keep_body_pieces is off.
  std::vector<SubSimplex<dim>> body;
  std::vector<InterfaceFacet<dim>> interface;
  /// The fluid part of K's facets (only for kind == cut: a fluid cell's facets are wholly fluid).
  std::vector<BoundaryFacet<dim>> boundary;

  /// A split element: its fluid part is not connected (thesis Eq. 3.20), each component gets its
  /// own copy of the cell's dofs.
  bool is_split() const { return component_count >= 2; }

  /// The facets of K that component touches with positive measure, as bits (1 << cell_facet). A
  /// fluid cell's single component touches all of them.
  unsigned touched_facets(ComponentId component) const;

  /// Measure of the part of facet cell_facet of a cut cell that is fluid and belongs to component
  /// [m^(dim-1)].
  double boundary_fluid_measure(ComponentId component, int cell_facet) const;

  /// Gives component k to the body: its fluid pieces (kept as body pieces if keep_body_pieces),
  /// interface and facet pieces go, and the components above k are numbered one lower; a cell
  /// left without fluid becomes hidden. For fluid pockets that no neighbour shares (FluidDomain).
  void drop_component(ComponentId k, bool keep_body_pieces);

  /// Forget the cut, keeping the allocated memory for the next cell.
  void clear();
};

extern template struct CellCut<2>;
extern template struct CellCut<3>;

}  // namespace wmbp::cut
