#pragma once
/// Errors of the velocity of a flow solution on a cut mesh (physics::CutFlowSpace) against an
/// analytic velocity, over the fluid part Ω_h only, all components together, in the measure of the
/// coordinate system.
#include "fem/error_norms.hpp"
#include "physics/cut_flow_space.hpp"

#include <functional>

namespace wmbp::verification {

/// An analytic velocity [m/s] and its gradient G(i, j) = d u_i / d x_j [1/s].
template <int dim>
struct ExactVelocity {
  physics::VectorField<dim> value;
  std::function<fem::Gradient<dim>(const Point<dim>&)> gradient;
};

/// ||u - u_h||_L2(Ω_h) and ||grad(u - u_h)||_L2(Ω_h) summed over the velocity components of the
/// flow vector `flow` (flow layout of `space`), with the rules of `quadrature` (rebuilt on the
/// space's domain, usually of higher degree than the space's own).
template <fem::CoordinateSystem Coords>
fem::ErrorNorms velocity_error_norms(const physics::CutFlowSpace<Coords::dimension, Coords>& space,
                                     const cut::FluidQuadrature<Coords::dimension>& quadrature,
                                     const Eigen::VectorXd& flow, const ExactVelocity<Coords::dimension>& exact);

extern template fem::ErrorNorms velocity_error_norms<fem::Cartesian<2>>(const physics::CutFlowSpace<2, fem::Cartesian<2>>&,
                                                                        const cut::FluidQuadrature<2>&,
                                                                        const Eigen::VectorXd&, const ExactVelocity<2>&);
extern template fem::ErrorNorms velocity_error_norms<fem::Axisymmetric>(const physics::CutFlowSpace<2, fem::Axisymmetric>&,
                                                                        const cut::FluidQuadrature<2>&,
                                                                        const Eigen::VectorXd&, const ExactVelocity<2>&);
extern template fem::ErrorNorms velocity_error_norms<fem::Cartesian<3>>(const physics::CutFlowSpace<3, fem::Cartesian<3>>&,
                                                                        const cut::FluidQuadrature<3>&,
                                                                        const Eigen::VectorXd&, const ExactVelocity<3>&);

}  // namespace wmbp::verification
