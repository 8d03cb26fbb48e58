#include "structure/dirichlet_motion.hpp"

#include "structure/structure_matrices.hpp"

#include <algorithm>

namespace wmbp::structure {

template <int dim>
DirichletMotion<dim>::DirichletMotion(const fem::DofMap<dim>& dofs, std::vector<PrescribedMotion<dim>> conditions,
                                      bool hold_axis)
    : conditions_(std::move(conditions)) {
  const auto layout = displacement_layout(dofs);
  const auto coordinates = dofs.dof_coordinates();
  std::vector<bool> taken(layout.n_dofs(), false);
  const auto constrain = [&](Index scalar, int component, int condition) {
    const Index dof = layout.global(component, scalar);
    if (taken[dof]) return;
    taken[dof] = true;
    constraints_.push_back({dof, condition, component, coordinates[scalar]});
  };
  for (int k = 0; k < int(conditions_.size()); ++k)
    for (const Index scalar : dofs.dofs_on_facets(conditions_[k].boundary))
      for (int c = 0; c < dim; ++c)
        if (conditions_[k].components[c]) constrain(scalar, c, k);
  if constexpr (dim == 2) {
    if (hold_axis)
      for (const Index scalar : fem::dofs_on_axis(dofs)) constrain(scalar, fem::Axisymmetric::radial_component, -1);
  }
  std::sort(constraints_.begin(), constraints_.end(), [](const auto& a, const auto& b) { return a.dof < b.dof; });
  for (const auto& constraint : constraints_) constrained_.push_back(constraint.dof);
}

template <int dim>
std::vector<double> DirichletMotion<dim>::values(double t) const {
  std::vector<double> prescribed;
  prescribed.reserve(constraints_.size());
  for (const auto& constraint : constraints_)
    prescribed.push_back(constraint.condition < 0
                             ? 0.0
                             : conditions_[constraint.condition].displacement(constraint.position, t)[constraint.component]);
  return prescribed;
}

template <int dim>
std::vector<double> DirichletMotion<dim>::accelerations(double t, double dt) const {
  const auto before = values(t - dt), now = values(t), after = values(t + dt);
  std::vector<double> acceleration(now.size());
  for (std::size_t k = 0; k < now.size(); ++k) acceleration[k] = (after[k] - 2.0 * now[k] + before[k]) / (dt * dt);
  return acceleration;
}

template class DirichletMotion<2>;
template class DirichletMotion<3>;

}  // namespace wmbp::structure
