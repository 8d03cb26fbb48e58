#pragma once
// Helpers shared by the flow tests: exact solutions, error norms of the flow components, observed
// convergence orders.
#include "fem/error_norms.hpp"
#include "mesh/structured_mesh.hpp"
#include "physics/stationary_flow_solver.hpp"

#include <cmath>
#include <functional>
#include <vector>

namespace wmbp::physics::testing {

/// An exact flow: velocity [m/s], its gradient G(i, j) = du_i/dx_j [1/s] and the pressure [Pa].
template <int dim>
struct ExactFlow {
  VectorField<dim> velocity;
  std::function<fem::Gradient<dim>(const Point<dim>&)> velocity_gradient;
  fem::ScalarField<dim> pressure;
};

/// ||u - u_h||_L2 over all velocity components, in the measure of the coordinates.
template <int dim, fem::CoordinateSystem Coords>
double velocity_l2_error(const StationaryFlowSolver<dim, Coords>& solver, const ExactFlow<dim>& exact) {
  double squared = 0.0;
  for (int c = 0; c < dim; ++c) {
    const auto errors = fem::error_norms<dim, 1, Coords>(
        solver.space().dofs(), solver.component(c), [&](const Point<dim>& x) { return exact.velocity(x)[c]; },
        [&](const Point<dim>& x) { return Vector<dim>(exact.velocity_gradient(x).row(c).transpose()); }, 4);
    squared += errors.l2 * errors.l2;
  }
  return std::sqrt(squared);
}

/// ||p - p_h||_L2 in the measure of the coordinates.
template <int dim, fem::CoordinateSystem Coords>
double pressure_l2_error(const StationaryFlowSolver<dim, Coords>& solver, const ExactFlow<dim>& exact) {
  return fem::error_norms<dim, 1, Coords>(
             solver.space().dofs(), solver.component(dim), exact.pressure,
             [](const Point<dim>&) { return Vector<dim>::Zero().eval(); }, 4)
      .l2;
}

/// Observed orders log(e_{k-1} / e_k) / log(h_{k-1} / h_k) of a refinement sequence.
inline std::vector<double> observed_orders(const std::vector<double>& h, const std::vector<double>& errors) {
  std::vector<double> orders;
  for (std::size_t k = 1; k < h.size(); ++k)
    orders.push_back(std::log(errors[k - 1] / errors[k]) / std::log(h[k - 1] / h[k]));
  return orders;
}

/// The exact stress sigma n = (-p I + mu (G + G^T)) n of an exact flow, as a traction condition.
template <int dim>
TractionCondition<dim> exact_traction(std::string boundary, const ExactFlow<dim>& exact, double viscosity) {
  return {std::move(boundary), [exact, viscosity](const Point<dim>& x, const Vector<dim>& n) {
            const fem::Gradient<dim> G = exact.velocity_gradient(x);
            return Vector<dim>(viscosity * (G + G.transpose()) * n - exact.pressure(x) * n);
          }};
}

}  // namespace wmbp::physics::testing
