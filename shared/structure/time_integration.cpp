#include "structure/time_integration.hpp"

namespace wmbp::structure {

MechanicalEnergy mechanical_energy(const StructureMatrices& matrices, const StructureState& state) {
  return {0.5 * state.velocity.dot(matrices.mass * state.velocity),
          0.5 * state.displacement.dot(matrices.stiffness * state.displacement)};
}

template <int dim>
NewmarkScheme<dim>::NewmarkScheme(const StructureMatrices& matrices, const DirichletMotion<dim>& motion,
                                  double time_step, StructureState initial)
    : matrices_(&matrices),
      motion_(&motion),
      time_step_(time_step),
      solver_(Eigen::SparseMatrix<double>(matrices.stiffness + matrices.mass / (beta * time_step * time_step)),
              motion.dofs()),
      state_(std::move(initial)) {
  // M a^0 = -K d^0 on the free dofs; the constrained dofs follow their prescribed history.
  const ConstrainedSolver mass_solver(matrices.mass, motion.dofs());
  state_.acceleration = mass_solver.solve(-(matrices.stiffness * state_.displacement),
                                          motion.accelerations(state_.time, time_step));
}

template <int dim>
void NewmarkScheme<dim>::step() {
  const double dt = time_step_;
  const double inertia_scale = 1.0 / (beta * dt * dt);
  const Eigen::VectorXd predictor = inertia_scale * state_.displacement + state_.velocity / (beta * dt) +
                                    (0.5 / beta - 1.0) * state_.acceleration;
  const double next_time = state_.time + dt;
  const Eigen::VectorXd displacement = solver_.solve(matrices_->mass * predictor, motion_->values(next_time));
  const Eigen::VectorXd acceleration = inertia_scale * displacement - predictor;
  state_.velocity += dt * ((1.0 - gamma) * state_.acceleration + gamma * acceleration);
  state_.displacement = displacement;
  state_.acceleration = acceleration;
  state_.time = next_time;
}

template <int dim>
BackwardScheme<dim>::BackwardScheme(const StructureMatrices& matrices, const DirichletMotion<dim>& motion,
                                    double time_step, StructureState initial)
    : matrices_(&matrices),
      motion_(&motion),
      time_step_(time_step),
      solver_(Eigen::SparseMatrix<double>(matrices.stiffness + matrices.mass / (time_step * time_step)), motion.dofs()),
      state_(std::move(initial)) {
  previous_displacement_ = state_.displacement - time_step * state_.velocity;
  state_.acceleration = Eigen::VectorXd::Zero(state_.displacement.size());
}

template <int dim>
void BackwardScheme<dim>::step() {
  const double dt = time_step_;
  const double next_time = state_.time + dt;
  const Eigen::VectorXd history = (2.0 * state_.displacement - previous_displacement_) / (dt * dt);
  const Eigen::VectorXd displacement = solver_.solve(matrices_->mass * history, motion_->values(next_time));
  const Eigen::VectorXd velocity = (displacement - state_.displacement) / dt;
  state_.acceleration = (velocity - state_.velocity) / dt;
  previous_displacement_ = state_.displacement;
  state_.displacement = displacement;
  state_.velocity = velocity;
  state_.time = next_time;
}

template class NewmarkScheme<2>;
template class NewmarkScheme<3>;
template class BackwardScheme<2>;
template class BackwardScheme<3>;

}  // namespace wmbp::structure
