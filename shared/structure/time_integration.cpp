#include "structure/time_integration.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace wmbp::structure {
namespace {

void check_level_size(const StructureState& state, const StructureMatrices& matrices) {
  const Eigen::Index n = matrices.mass.rows();
  if (state.displacement.size() != n || state.velocity.size() != n || state.acceleration.size() != n)
    throw std::invalid_argument(fmt::format(
        "structure scheme: the saved level has {} displacement dofs, the structure {}", state.displacement.size(), n));
}

}  // namespace

Eigen::SparseMatrix<double> effective_matrix(const StructureMatrices& matrices, const StepForm& form) {
  return (1.0 + matrices.retardation_time * form.velocity_coefficient) * matrices.stiffness + form.inertia * matrices.mass;
}

Eigen::VectorXd step_load(const StructureMatrices& matrices, const StepForm& form) {
  Eigen::VectorXd load = matrices.mass * form.history;
  if (matrices.retardation_time > 0.0) load += matrices.retardation_time * (matrices.stiffness * form.velocity_offset);
  return load;
}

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
      state_(std::move(initial)) {
  // M a^0 = -K (d^0 + tau v^0) on the free dofs; the constrained dofs follow their prescribed history.
  const ConstrainedSolver mass_solver(matrices.mass, motion.dofs());
  state_.acceleration = mass_solver.solve(
      -(matrices.stiffness * (state_.displacement + matrices.retardation_time * state_.velocity)),
      motion.accelerations(state_.time, time_step));
}

template <int dim>
StepForm NewmarkScheme<dim>::step_form() const {
  const double dt = time_step_;
  StepForm form;
  form.time = state_.time + dt;
  form.inertia = 1.0 / (beta * dt * dt);
  // a^{n+1} = inertia d^{n+1} - history, v^{n+1} = v^n + dt ((1 - gamma) a^n + gamma a^{n+1}).
  form.history = form.inertia * state_.displacement + state_.velocity / (beta * dt) +
                 (0.5 / beta - 1.0) * state_.acceleration;
  form.velocity_coefficient = gamma * dt * form.inertia;
  form.velocity_offset = gamma * dt * form.history - state_.velocity - dt * (1.0 - gamma) * state_.acceleration;
  return form;
}

template <int dim>
void NewmarkScheme<dim>::complete_step(const Eigen::VectorXd& displacement) {
  const StepForm form = step_form();
  const Eigen::VectorXd acceleration = form.inertia * displacement - form.history;
  state_.velocity = form.velocity_coefficient * displacement - form.velocity_offset;
  state_.displacement = displacement;
  state_.acceleration = acceleration;
  state_.time = form.time;
}

template <int dim>
void NewmarkScheme<dim>::restore(const SchemeLevel& level) {
  check_level_size(level.state, *matrices_);
  state_ = level.state;
}

template <int dim>
void NewmarkScheme<dim>::step() {
  const StepForm form = step_form();
  if (!solver_) solver_.emplace(effective_matrix(*matrices_, form), motion_->dofs());
  complete_step(solver_->solve(step_load(*matrices_, form), motion_->values(form.time)));
}

template <int dim>
BackwardScheme<dim>::BackwardScheme(const StructureMatrices& matrices, const DirichletMotion<dim>& motion,
                                    double time_step, StructureState initial)
    : matrices_(&matrices),
      motion_(&motion),
      time_step_(time_step),
      state_(std::move(initial)) {
  previous_displacement_ = state_.displacement - time_step * state_.velocity;
  state_.acceleration = Eigen::VectorXd::Zero(state_.displacement.size());
}

template <int dim>
StepForm BackwardScheme<dim>::step_form() const {
  const double dt = time_step_;
  StepForm form;
  form.time = state_.time + dt;
  form.inertia = 1.0 / (dt * dt);
  form.history = (2.0 * state_.displacement - previous_displacement_) / (dt * dt);
  form.velocity_coefficient = 1.0 / dt;
  form.velocity_offset = state_.displacement / dt;
  return form;
}

template <int dim>
void BackwardScheme<dim>::complete_step(const Eigen::VectorXd& displacement) {
  const double dt = time_step_;
  const Eigen::VectorXd velocity = (displacement - state_.displacement) / dt;
  state_.acceleration = (velocity - state_.velocity) / dt;
  previous_displacement_ = state_.displacement;
  state_.displacement = displacement;
  state_.velocity = velocity;
  state_.time += dt;
}

template <int dim>
void BackwardScheme<dim>::restore(const SchemeLevel& level) {
  check_level_size(level.state, *matrices_);
  if (level.previous_displacement.size() != level.state.displacement.size())
    throw std::invalid_argument("backward scheme: the saved level has no previous displacement d^{n-1}");
  state_ = level.state;
  previous_displacement_ = level.previous_displacement;
}

template <int dim>
void BackwardScheme<dim>::step() {
  const StepForm form = step_form();
  if (!solver_) solver_.emplace(effective_matrix(*matrices_, form), motion_->dofs());
  complete_step(solver_->solve(step_load(*matrices_, form), motion_->values(form.time)));
}

template class NewmarkScheme<2>;
template class NewmarkScheme<3>;
template class BackwardScheme<2>;
template class BackwardScheme<3>;

}  // namespace wmbp::structure
