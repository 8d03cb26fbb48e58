#include "cut/fluid_overlap.hpp"

#include "fem/quadrature.hpp"

#include <stdexcept>

namespace wmbp::cut {
namespace {

template <int dim>
double component_measure(const CellCut<dim>& cell_cut, ComponentId component) {
  double measure = 0.0;
  for (const SubSimplex<dim>& piece : cell_cut.fluid)
    if (piece.component == component) measure += piece.measure;
  return measure;
}

}  // namespace

template <int dim>
FluidOverlap<dim>::FluidOverlap(const FluidDomain<dim>& previous, const FluidDomain<dim>& current)
    : previous_(&previous),
      current_(&current),
      clipper_({.snap = previous.cut_options().snap, .keep_body_pieces = false}) {
  if (&previous.mesh() != &current.mesh())
    throw std::invalid_argument("FluidOverlap: the two fluid domains must lie on the same mesh");
}

template <int dim>
std::span<const SharedFluid> FluidOverlap<dim>::shared_with(ActiveIndex current) {
  shared_.clear();
  const auto [cell, component] = current_->active_cell(current);
  const CellCut<dim>* now = current_->cut(cell);
  const CellCut<dim>* before = previous_->cut(cell);
  switch (previous_->kind(cell)) {
    case CellKind::hidden:
      break;
    case CellKind::fluid:
      add(cell, 0, now != nullptr ? component_measure(*now, component) : current_->mesh().cell_measure(cell));
      break;
    case CellKind::cut:
      if (now == nullptr) {
        for (ComponentId k = 0; k < before->component_count; ++k) add(cell, k, component_measure(*before, k));
      } else if (before->refinement_depth == 0) {
        add(cell, 0, clipped_by_previous_interpolant(cell, component));
      } else {
        sample_previous_pieces(cell, component);
      }
      break;
  }
  return shared_;
}

template <int dim>
double FluidOverlap<dim>::clipped_by_previous_interpolant(Index cell, ComponentId component) {
  const SnapRule& snap = previous_->cut_options().snap;
  const SimplexVertices<dim> corners = previous_->mesh().cell_points(cell);
  VertexValues<dim> corner_values;
  for (int i = 0; i <= dim; ++i)
    corner_values[i] = snap.snapped(previous_->vertex_values()[previous_->mesh().cell(cell)[i]]);
  const CellCut<dim>& now = *current_->cut(cell);
  double measure = 0.0;
  for (const SubSimplex<dim>& piece : now.fluid) {
    if (piece.component != component) continue;
    const SimplexVertices<dim> points = piece_vertices(now, piece);
    VertexValues<dim> values;
    for (int v = 0; v <= dim; ++v) {
      const auto lambda = barycentric_coordinates<dim>(corners, points[v]);
      values[v] = 0.0;
      for (int i = 0; i <= dim; ++i) values[v] += lambda[i] * corner_values[i];
    }
    clipper_.cut(points, values, clipped_);
    // the fraction, so that a sliver keeps the relative accuracy of its measure
    measure += piece.measure * (clipped_.fluid_measure / clipped_.cell_measure);
  }
  return measure;
}

template <int dim>
void FluidOverlap<dim>::sample_previous_pieces(Index cell, ComponentId component) {
  const CellCut<dim>& before = *previous_->cut(cell);
  const CellCut<dim>& now = *current_->cut(cell);
  const fem::Quadrature<dim>& reference = fem::simplex_quadrature<dim>(2);
  double reference_measure = 1.0;  // 1 / dim!
  for (int i = 2; i <= dim; ++i) reference_measure /= i;
  // the components of a split cell are asked for one after the other
  if (cell != located_cell_) locator_.index(before, previous_->mesh().cell_points(cell));
  located_cell_ = cell;
  sampled_.assign(before.component_count, 0.0);
  for (const SubSimplex<dim>& piece : now.fluid) {
    if (piece.component != component) continue;
    const SimplexVertices<dim> points = piece_vertices(now, piece);
    for (int q = 0; q < reference.size(); ++q) {
      Point<dim> x = points[0];
      for (int k = 0; k < dim; ++k) x += reference.points[q][k] * (points[k + 1] - points[0]);
      const int found = locator_.component_at(x);
      if (found >= 0) sampled_[found] += reference.weights[q] / reference_measure * piece.measure;
    }
  }
  for (ComponentId k = 0; k < before.component_count; ++k) add(cell, k, sampled_[k]);
}

template <int dim>
void FluidOverlap<dim>::add(Index cell, ComponentId previous_component, double measure) {
  if (measure > 0.0) shared_.push_back({previous_->active_index(cell, previous_component), measure});
}

template class FluidOverlap<2>;
template class FluidOverlap<3>;

}  // namespace wmbp::cut
