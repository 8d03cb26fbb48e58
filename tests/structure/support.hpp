#pragma once
/// Small helpers shared by the structure tests.
#include "fem/dof_map.hpp"
#include "structure/structure_matrices.hpp"

#include <functional>

namespace wmbp::structure::testing {

/// The displacement field f interpolated at every dof, in displacement_layout order.
template <int dim>
Eigen::VectorXd interpolate_displacement(const fem::DofMap<dim>& dofs, const std::function<Vector<dim>(const Point<dim>&)>& f) {
  const auto layout = displacement_layout(dofs);
  const auto coordinates = dofs.dof_coordinates();
  Eigen::VectorXd u(layout.n_dofs());
  for (Index i = 0; i < dofs.n_dofs(); ++i) {
    const Vector<dim> value = f(coordinates[i]);
    for (int c = 0; c < dim; ++c) u[layout.global(c, i)] = value[c];
  }
  return u;
}

}  // namespace wmbp::structure::testing
