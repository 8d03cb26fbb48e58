#include "verification/flow_error_norms.hpp"

#include "verification/fluid_error_norms.hpp"

#include <cmath>

namespace wmbp::verification {

template <fem::CoordinateSystem Coords>
fem::ErrorNorms velocity_error_norms(const physics::CutFlowSpace<Coords::dimension, Coords>& space,
                                     const cut::FluidQuadrature<Coords::dimension>& quadrature,
                                     const Eigen::VectorXd& flow, const ExactVelocity<Coords::dimension>& exact) {
  constexpr int dim = Coords::dimension;
  double l2 = 0.0, h1 = 0.0;
  for (int c = 0; c < dim; ++c) {
    const fem::ErrorNorms component = fluid_error_norms<Coords>(
        space.domain(), quadrature, physics::component_field(flow, space.layout(), c),
        [&](const Point<dim>& x) { return exact.value(x)[c]; },
        [&](const Point<dim>& x) { return Vector<dim>(exact.gradient(x).row(c).transpose()); });
    l2 += component.l2 * component.l2;
    h1 += component.h1_seminorm * component.h1_seminorm;
  }
  return {std::sqrt(l2), std::sqrt(h1)};
}

template fem::ErrorNorms velocity_error_norms<fem::Cartesian<2>>(const physics::CutFlowSpace<2, fem::Cartesian<2>>&,
                                                                 const cut::FluidQuadrature<2>&, const Eigen::VectorXd&,
                                                                 const ExactVelocity<2>&);
template fem::ErrorNorms velocity_error_norms<fem::Axisymmetric>(const physics::CutFlowSpace<2, fem::Axisymmetric>&,
                                                                 const cut::FluidQuadrature<2>&, const Eigen::VectorXd&,
                                                                 const ExactVelocity<2>&);
template fem::ErrorNorms velocity_error_norms<fem::Cartesian<3>>(const physics::CutFlowSpace<3, fem::Cartesian<3>>&,
                                                                 const cut::FluidQuadrature<3>&, const Eigen::VectorXd&,
                                                                 const ExactVelocity<3>&);

}  // namespace wmbp::verification
