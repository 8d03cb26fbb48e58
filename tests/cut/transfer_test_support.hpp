#pragma once
/// Shared tools of the field-transfer tests and benchmark: a body moved through a fixed mesh step
/// by step (two fluid domains, swapped each step, as the unsteady solver holds them), P1 fields on
/// the XFEM dofs, the side of a wall each dof lies on, and errors at chosen dofs.
#include "cut/field_transfer.hpp"
#include "cut/fluid_quadrature.hpp"
#include "levelset/moving_body.hpp"
#include "mesh/structured_mesh.hpp"
#include "test_bodies.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <memory>
#include <utility>
#include <vector>

namespace wmbp::cut::test {

/// Longest edge of the cells of unit_box_mesh<dim>(n) [m].
template <int dim>
double unit_box_cell_diameter(int n) {
  return std::sqrt(double(dim)) / n;
}

/// A body at rest translated by displacement(t) [m]; in the tests t counts steps.
template <int dim>
levelset::MovingBody<dim> translated(levelset::LevelSetPtr<dim> body_at_rest,
                                     std::function<Vector<dim>(double t)> displacement) {
  return levelset::MovingBody<dim>(std::move(body_at_rest), levelset::translation_law<dim>(std::move(displacement)));
}

/// A moving body on a fixed mesh as the unsteady solver holds it: the previous and the current
/// fluid domain, swapped at every step, and the transfer between them.
template <int dim>
class MovingScene {
 public:
  MovingScene(const mesh::SimplexMesh<dim>& mesh, levelset::MovingBody<dim> body, FluidDomainOptions options = {})
      : body_(std::move(body)), previous_(mesh, options), current_(mesh, options) {
    current_.update(body_);
  }

  /// Moves the body to its placement at `time`, re-cuts and plans the transfer.
  void move_to(double time) {
    std::swap(previous_, current_);
    body_.set_time(time);
    current_.update(body_);
    transfer_.plan(previous_, current_);
  }

  const levelset::MovingBody<dim>& body() const { return body_; }
  const FluidDomain<dim>& previous() const { return previous_; }
  const FluidDomain<dim>& current() const { return current_; }
  const FieldTransfer<dim>& transfer() const { return transfer_; }

 private:
  levelset::MovingBody<dim> body_;
  FluidDomain<dim> previous_;
  FluidDomain<dim> current_;
  FieldTransfer<dim> transfer_;
};

/// The statistics of several steps, counts summed, layers the deepest.
inline void accumulate(TransferStatistics& total, const TransferStatistics& step) {
  total.kept += step.kept;
  total.extended += step.extended;
  total.extrapolated += step.extrapolated;
  total.unreached += step.unreached;
  total.hidden += step.hidden;
  total.dropped += step.dropped;
  total.layers = std::max(total.layers, step.layers);
  total.contested += step.contested;
}

/// A field of `components` functions of x, one block per component (fem::BlockLayout).
template <int dim>
using ComponentFunction = std::function<double(int component, const Point<dim>& x)>;

/// A field on the XFEM dofs of a domain, one block per component, from its value at each dof
/// (which may differ between the copies of a vertex); hidden dofs 0.
template <int dim>
Eigen::VectorXd interpolate(const FluidDomain<dim>& domain, int components,
                            const std::function<double(int component, Index dof)>& value_of_dof) {
  Eigen::VectorXd field = Eigen::VectorXd::Zero(components * Eigen::Index(domain.n_dofs()));
  for (int c = 0; c < components; ++c)
    for (Index dof = 0; dof < domain.n_dofs(); ++dof)
      if (!domain.is_hidden(dof)) field[c * Eigen::Index(domain.n_dofs()) + dof] = value_of_dof(c, dof);
  return field;
}

/// The P1 interpolant of f on the XFEM dofs: every copy of a vertex gets f at the vertex.
template <int dim>
Eigen::VectorXd interpolate(const FluidDomain<dim>& domain, int components, const ComponentFunction<dim>& f) {
  return interpolate<dim>(domain, components, [&](int c, Index dof) { return f(c, domain.dof_point(dof)); });
}

/// The side of a wall normal . x = offset each dof lies on (1 beyond, 0 before), from the fluid
/// centroids of the active cells that use it; -1 for hidden dofs.
template <int dim>
std::vector<int> side_of_dofs(const FluidDomain<dim>& domain, const Vector<dim>& normal, double offset) {
  FluidQuadrature<dim> quadrature(1);
  quadrature.rebuild(domain);
  std::vector<int> side(domain.n_dofs(), -1);
  for (ActiveIndex a = 0; a < domain.n_active(); ++a)
    for (const Index dof : domain.cell_dofs(a)) side[dof] = normal.dot(quadrature.fluid_centroid(a)) > offset ? 1 : 0;
  return side;
}

/// Largest |field - f| over the dofs of `domain` whose origin in the last transfer is one of
/// `origins` (all dofs if empty), over every component.
template <int dim>
double largest_error(const FluidDomain<dim>& domain, const FieldTransfer<dim>& transfer,
                     const Eigen::VectorXd& field, int components,
                     const std::function<double(int component, Index dof)>& exact,
                     std::initializer_list<DofOrigin> origins) {
  double largest = 0.0;
  for (Index dof = 0; dof < domain.n_dofs(); ++dof) {
    if (domain.is_hidden(dof)) continue;
    const bool listed = origins.size() == 0 ||
                        std::find(origins.begin(), origins.end(), transfer.origin(dof)) != origins.end();
    if (!listed) continue;
    for (int c = 0; c < components; ++c)
      largest = std::max(largest, std::abs(field[c * Eigen::Index(domain.n_dofs()) + dof] - exact(c, dof)));
  }
  return largest;
}

}  // namespace wmbp::cut::test
