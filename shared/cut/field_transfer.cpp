#include "cut/field_transfer.hpp"

#include "cut/fluid_overlap.hpp"
#include "cut/simplex_geometry.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <tuple>

namespace wmbp::cut {
namespace {

template <int dim>
Point<dim> cell_centroid(const mesh::SimplexMesh<dim>& mesh, Index cell) {
  Point<dim> centroid = Point<dim>::Zero();
  for (const Point<dim>& x : mesh.cell_points(cell)) centroid += x;
  return centroid / (dim + 1);
}

}  // namespace

template <int dim>
void FieldTransfer<dim>::plan(const FluidDomain<dim>& previous, const FluidDomain<dim>& current) {
  if (&previous.mesh() != &current.mesh())
    throw std::invalid_argument("FieldTransfer: the two fluid domains must lie on the same mesh");
  n_previous_dofs_ = previous.n_dofs();
  collect_votes(previous, current);
  settle_contested_votes();
  keep_voted_copies(current);
  const int layers = extend_layer_by_layer(previous, current);
  write_rows(previous, current);
  tally_statistics(previous, layers);
}

template <int dim>
void FieldTransfer<dim>::collect_votes(const FluidDomain<dim>& previous, const FluidDomain<dim>& current) {
  candidates_.assign(current.n_dofs(), Candidate{});
  contested_.clear();
  FluidOverlap<dim> overlap(previous, current);
  for (ActiveIndex a = 0; a < current.n_active(); ++a) {
    const auto current_dofs = current.cell_dofs(a);
    for (const SharedFluid& shared : overlap.shared_with(a)) {
      const auto previous_dofs = previous.cell_dofs(shared.previous);
      for (int i = 0; i <= dim; ++i) vote({current_dofs[i], previous_dofs[i], shared.measure, shared.previous});
    }
  }
}

template <int dim>
void FieldTransfer<dim>::vote(const Vote& proposal) {
  Candidate& leading = candidates_[proposal.current_dof];
  if (leading.previous_dof == mesh::no_index) {
    leading = {proposal.previous_dof, proposal.weight, proposal.previous_cell, proposal.weight};
  } else if (leading.previous_dof == proposal.previous_dof) {
    leading.weight += proposal.weight;
    if (proposal.weight > leading.cell_weight) {
      leading.previous_cell = proposal.previous_cell;
      leading.cell_weight = proposal.weight;
    }
  } else {
    contested_.push_back(proposal);
  }
}

template <int dim>
void FieldTransfer<dim>::settle_contested_votes() {
  const auto order = [](const Vote& v) { return std::tie(v.current_dof, v.previous_dof, v.previous_cell); };
  std::ranges::sort(contested_, {}, order);
  for (auto entry = contested_.begin(); entry != contested_.end();) {
    const Index dof = entry->current_dof;
    Candidate& winner = candidates_[dof];
    while (entry != contested_.end() && entry->current_dof == dof) {
      Candidate rival{entry->previous_dof, 0.0, entry->previous_cell, entry->weight};
      for (; entry != contested_.end() && entry->current_dof == dof && entry->previous_dof == rival.previous_dof;
           ++entry) {
        rival.weight += entry->weight;
        if (entry->weight > rival.cell_weight) {
          rival.previous_cell = entry->previous_cell;
          rival.cell_weight = entry->weight;
        }
      }
      // the copy with the most shared fluid; equal shares (a symmetric scene) by number
      if (rival.weight > winner.weight || (rival.weight == winner.weight && rival.previous_dof < winner.previous_dof))
        winner = rival;
    }
  }
}

template <int dim>
void FieldTransfer<dim>::keep_voted_copies(const FluidDomain<dim>& current) {
  const Index n = current.n_dofs();
  origin_.assign(n, DofOrigin::unreached);
  source_cell_.assign(n, mesh::no_index);
  layer_.assign(n, -1);
  for (const Index dof : current.hidden_dofs()) origin_[dof] = DofOrigin::hidden;
  for (Index dof = 0; dof < n; ++dof)
    if (candidates_[dof].previous_dof != mesh::no_index) {
      origin_[dof] = DofOrigin::kept;
      source_cell_[dof] = candidates_[dof].previous_cell;
      layer_[dof] = 0;
    }
}

template <int dim>
int FieldTransfer<dim>::extend_layer_by_layer(const FluidDomain<dim>& previous, const FluidDomain<dim>& current) {
  pending_.clear();
  for (ActiveIndex a = 0; a < current.n_active(); ++a)
    for (const Index dof : current.cell_dofs(a))
      if (layer_[dof] < 0) pending_.emplace_back(dof, a);
  std::ranges::sort(pending_);
  int layers = 0;
  struct Extension {
    Index dof;
    ActiveIndex source;
  };
  std::vector<Extension> extensions;
  for (int layer = 1; !pending_.empty(); ++layer) {
    // every dof of the layer looks only at dofs of earlier layers, so the result does not depend
    // on the order in which the dofs are visited
    extensions.clear();
    for (auto slot = pending_.begin(); slot != pending_.end();) {
      const Index dof = slot->first;
      const Point<dim>& x = current.dof_point(dof);
      ActiveIndex nearest = mesh::no_index;
      double nearest_distance = std::numeric_limits<double>::infinity();
      for (; slot != pending_.end() && slot->first == dof; ++slot)
        for (const Index neighbour : current.cell_dofs(slot->second)) {
          if (layer_[neighbour] < 0 || layer_[neighbour] >= layer) continue;
          const ActiveIndex source = source_cell_[neighbour];
          const double distance = (cell_centroid(previous.mesh(), previous.active_cell(source).cell) - x).norm();
          if (distance < nearest_distance || (distance == nearest_distance && source < nearest)) {
            nearest = source;
            nearest_distance = distance;
          }
        }
      if (nearest != mesh::no_index) extensions.push_back({dof, nearest});
    }
    if (extensions.empty()) break;
    for (const Extension& extension : extensions) {
      layer_[extension.dof] = layer;
      source_cell_[extension.dof] = extension.source;
      origin_[extension.dof] = layer == 1 ? DofOrigin::extended : DofOrigin::extrapolated;
    }
    std::erase_if(pending_, [&](const auto& slot) { return layer_[slot.first] >= 0; });
    layers = layer;
  }
  return layers;
}

template <int dim>
void FieldTransfer<dim>::write_rows(const FluidDomain<dim>& previous, const FluidDomain<dim>& current) {
  row_begin_.assign(1, 0);
  columns_.clear();
  weights_.clear();
  for (Index dof = 0; dof < current.n_dofs(); ++dof) {
    if (origin_[dof] == DofOrigin::kept) {
      columns_.push_back(candidates_[dof].previous_dof);
      weights_.push_back(1.0);
    } else if (origin_[dof] == DofOrigin::extended || origin_[dof] == DofOrigin::extrapolated) {
      // natural extension, Eq. (3.39): the previous P1 polynomial of the source cell at the vertex
      const ActiveIndex source = source_cell_[dof];
      const auto lambda = barycentric_coordinates<dim>(previous.mesh().cell_points(previous.active_cell(source).cell),
                                                       current.dof_point(dof));
      const auto previous_dofs = previous.cell_dofs(source);
      for (int i = 0; i <= dim; ++i) {
        columns_.push_back(previous_dofs[i]);
        weights_.push_back(lambda[i]);
      }
    }
    row_begin_.push_back(static_cast<Index>(columns_.size()));
  }
}

template <int dim>
void FieldTransfer<dim>::tally_statistics(const FluidDomain<dim>& previous, int layers) {
  statistics_ = TransferStatistics{.layers = layers};
  std::vector<bool> carried(previous.n_dofs(), false);
  for (std::size_t dof = 0; dof < origin_.size(); ++dof) {
    switch (origin_[dof]) {
      case DofOrigin::kept:
        ++statistics_.kept;
        carried[candidates_[dof].previous_dof] = true;
        break;
      case DofOrigin::extended: ++statistics_.extended; break;
      case DofOrigin::extrapolated: ++statistics_.extrapolated; break;
      case DofOrigin::unreached: ++statistics_.unreached; break;
      case DofOrigin::hidden: ++statistics_.hidden; break;
    }
  }
  for (Index dof = 0; dof < previous.n_dofs(); ++dof)
    if (!carried[dof] && !previous.is_hidden(dof)) ++statistics_.dropped;
  // contested_ is sorted by current dof
  for (std::size_t k = 0; k < contested_.size(); ++k)
    if (k == 0 || contested_[k].current_dof != contested_[k - 1].current_dof) ++statistics_.contested;
}

template <int dim>
void FieldTransfer<dim>::carry(std::span<const double> previous_field, int components,
                               std::span<double> current_field) const {
  const Index n_current = n_current_dofs();
  if (components < 1 || previous_field.size() != std::size_t(components) * n_previous_dofs_ ||
      current_field.size() != std::size_t(components) * n_current)
    throw std::invalid_argument("FieldTransfer: the fields do not match the planned dof maps");
  for (int c = 0; c < components; ++c) {
    const double* from = previous_field.data() + std::size_t(c) * n_previous_dofs_;
    double* to = current_field.data() + std::size_t(c) * n_current;
    for (Index dof = 0; dof < n_current; ++dof) {
      double value = 0.0;
      for (Index k = row_begin_[dof]; k < row_begin_[dof + 1]; ++k) value += weights_[k] * from[columns_[k]];
      to[dof] = value;
    }
  }
}

template <int dim>
Eigen::VectorXd FieldTransfer<dim>::carry(const Eigen::VectorXd& previous_field, int components) const {
  Eigen::VectorXd current_field(std::max(components, 0) * Eigen::Index(n_current_dofs()));
  carry(std::span<const double>(previous_field.data(), previous_field.size()), components,
        std::span<double>(current_field.data(), current_field.size()));
  return current_field;
}

template class FieldTransfer<2>;
template class FieldTransfer<3>;

}  // namespace wmbp::cut
