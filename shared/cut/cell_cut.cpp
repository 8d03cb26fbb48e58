#include "cut/cell_cut.hpp"

#include <algorithm>

namespace wmbp::cut {

template <int dim>
unsigned CellCut<dim>::touched_facets(ComponentId component) const {
  if (kind == CellKind::fluid) return component == 0 ? (1u << (dim + 1)) - 1 : 0u;
  unsigned facets = 0;
  for (const BoundaryFacet<dim>& facet : boundary)
    if (facet.component == component) facets |= 1u << facet.cell_facet;
  return facets;
}

template <int dim>
double CellCut<dim>::boundary_fluid_measure(ComponentId component, int cell_facet) const {
  double measure = 0.0;
  for (const BoundaryFacet<dim>& facet : boundary)
    if (facet.component == component && facet.cell_facet == cell_facet) measure += facet.measure;
  return measure;
}

template <int dim>
void CellCut<dim>::drop_component(ComponentId k, bool keep_body_pieces) {
  const auto renumber = [k](auto& piece) {
    if (piece.component > k) --piece.component;
  };
  for (const SubSimplex<dim>& piece : fluid)
    if (piece.component == k) {
      fluid_measure -= piece.measure;
      body_measure += piece.measure;
      if (keep_body_pieces) body.push_back({piece.vertices, 0, piece.measure});
    }
  for (const InterfaceFacet<dim>& facet : interface)
    if (facet.component == k) interface_measure -= facet.measure;
  std::erase_if(fluid, [k](const SubSimplex<dim>& piece) { return piece.component == k; });
  std::erase_if(interface, [k](const InterfaceFacet<dim>& facet) { return facet.component == k; });
  std::erase_if(boundary, [k](const BoundaryFacet<dim>& facet) { return facet.component == k; });
  std::for_each(fluid.begin(), fluid.end(), renumber);
  std::for_each(interface.begin(), interface.end(), renumber);
  std::for_each(boundary.begin(), boundary.end(), renumber);
  if (--component_count == 0) kind = CellKind::hidden;
}

template <int dim>
void CellCut<dim>::clear() {
  kind = CellKind::fluid;
  component_count = 0;
  refinement_depth = 0;
  cell_measure = fluid_measure = body_measure = interface_measure = 0.0;
  points.clear();
  fluid.clear();
  body.clear();
  interface.clear();
  boundary.clear();
}

template struct CellCut<2>;
template struct CellCut<3>;

}  // namespace wmbp::cut
