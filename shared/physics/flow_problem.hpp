#pragma once
/// A stationary flow problem: the fluid, the penalties, the boundary conditions and the body force,
/// independent of the mesh it is solved on (fitted or cut).
#include "physics/flow_boundary_conditions.hpp"
#include "physics/flow_parameters.hpp"

namespace wmbp::physics {

template <int dim>
struct FlowProblem {
  FlowParameters parameters;
  FlowBoundaryConditions<dim> boundary_conditions;
  VectorField<dim> body_force;  ///< f [N/m^3]; empty: none
  bool convection = true;       ///< Navier-Stokes; false: Stokes (no convection is assembled)
};

}  // namespace wmbp::physics
