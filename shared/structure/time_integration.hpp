#pragma once
/// Time integration of the semi-discrete structure  M d'' + C d' + K d = 0  with prescribed motion on
/// the constrained dofs (thesis Eq. 3.2c, 3.29; C = tau K of a Kelvin–Voigt material, 0 in the
/// thesis; the formulas below are written for C = 0, StepForm adds C). Each scheme factorises its
/// effective matrix once, at the first step(), so a time step is one back substitution.
///
/// NewmarkScheme, average acceleration (beta = 1/4, gamma = 1/2):
///   (M / (beta dt^2) + K) d^{n+1} = M (d^n / (beta dt^2) + v^n / (beta dt) + (1/(2 beta) - 1) a^n),
///   a^{n+1} = (d^{n+1} - d^n) / (beta dt^2) - v^n / (beta dt) - (1/(2 beta) - 1) a^n,
///   v^{n+1} = v^n + dt ((1 - gamma) a^n + gamma a^{n+1});
/// second order, unconditionally stable and, without forcing and with fixed constraints, it
/// conserves E = v^T M v / 2 + d^T K d / 2 exactly.
///
/// BackwardScheme, the thesis's scheme (the structure terms of Eqs. 3.34 and 3.38):
///   (M / dt^2 + K) d^{n+1} = M (2 d^n - d^{n-1}) / dt^2,   v^{n+1} = (d^{n+1} - d^n) / dt;
/// first order and dissipative: E^{n+1} - E^n = -|v^{n+1} - v^n|_M^2 / 2 - |d^{n+1} - d^n|_K^2 / 2
/// with E^n = |v^n|_M^2 / 2 + |d^n|_K^2 / 2. The start uses d^{-1} = d^0 - dt v^0.
///
/// Both schemes write their step as a StepForm, linear in the new displacement, so that a solver
/// that couples the structure to more unknowns or loads (the fluid of a monolithic FSI step, the
/// contact penalty) assembles the same step: it solves its own system with the block
/// effective_matrix() and the load step_load(), then hands d^{n+1} back to complete_step().
#include "structure/constrained_solver.hpp"
#include "structure/dirichlet_motion.hpp"
#include "structure/structure_matrices.hpp"

#include <optional>

namespace wmbp::structure {

struct StructureState {
  double time = 0.0;              ///< t [s]
  Eigen::VectorXd displacement;   ///< d [m]
  Eigen::VectorXd velocity;       ///< d' [m/s]
  Eigen::VectorXd acceleration;   ///< d'' [m/s^2]
};

struct MechanicalEnergy {
  double kinetic;  ///< v^T M v / 2 [J]
  double elastic;  ///< d^T K d / 2 [J]
  double total() const { return kinetic + elastic; }
};

MechanicalEnergy mechanical_energy(const StructureMatrices& matrices, const StructureState& state);

/// One step of a scheme as a linear system in the new displacement d^{n+1}:
///   M d''^{n+1} + C d'^{n+1} + K d^{n+1} = (the loads of the coupled solver),
///   d''^{n+1} = inertia d^{n+1} - history,
///   d'^{n+1} = velocity_coefficient d^{n+1} - velocity_offset,
/// the last line being also how the coupled solver sees the structure velocity (thesis Eq. 3.36).
/// With C = tau K the system is effective_matrix() d^{n+1} = step_load() (+ loads).
struct StepForm {
  double time = 0.0;                 ///< t^{n+1} [s]
  double inertia = 0.0;              ///< [1/s^2]
  Eigen::VectorXd history;           ///< [m/s^2]
  double velocity_coefficient = 0.0; ///< [1/s]
  Eigen::VectorXd velocity_offset;   ///< [m/s]
};

/// inertia M + (1 + tau velocity_coefficient) K.
Eigen::SparseMatrix<double> effective_matrix(const StructureMatrices& matrices, const StepForm& form);
/// M history + tau K velocity_offset.
Eigen::VectorXd step_load(const StructureMatrices& matrices, const StepForm& form);

/// What a scheme needs to go on exactly from a time level (a checkpoint).
struct SchemeLevel {
  StructureState state;
  Eigen::VectorXd previous_displacement;  ///< d^{n-1} [m] (BackwardScheme; empty for Newmark)
};

template <int dim>
class NewmarkScheme {
 public:
  static constexpr double beta = 0.25;
  static constexpr double gamma = 0.5;

  /// Starts from `initial` displacement and velocity (its acceleration is computed from the
  /// equation of motion, M a^0 = -K d^0 - C v^0, and, on the constrained dofs, from the prescribed history). The matrices
  /// and the motion must outlive the scheme. `time_step` dt [s].
  NewmarkScheme(const StructureMatrices& matrices, const DirichletMotion<dim>& motion, double time_step,
                StructureState initial);

  /// Advances by one time step (no load).
  void step();
  /// The next step as a linear system, for a solver that adds loads or couples more unknowns.
  StepForm step_form() const;
  /// Completes the step of step_form() with its solution d^{n+1}.
  void complete_step(const Eigen::VectorXd& displacement);
  const StructureState& state() const { return state_; }
  double time_step() const { return time_step_; }
  /// The current level, for restore().
  SchemeLevel level() const { return {state_, {}}; }
  /// Goes on from a saved level, its acceleration included (not recomputed from the equation of
  /// motion, which the last step's a^{n+1} only satisfies to the scheme's accuracy).
  /// std::invalid_argument if its size is not the structure's.
  void restore(const SchemeLevel& level);

 private:
  const StructureMatrices* matrices_;
  const DirichletMotion<dim>* motion_;
  double time_step_;
  std::optional<ConstrainedSolver> solver_;  ///< of effective_matrix(), made by the first step()
  StructureState state_;
};

template <int dim>
class BackwardScheme {
 public:
  /// Starts from `initial` displacement and velocity; the matrices and the motion must outlive
  /// the scheme. `time_step` dt [s].
  BackwardScheme(const StructureMatrices& matrices, const DirichletMotion<dim>& motion, double time_step,
                 StructureState initial);

  /// Advances by one time step (no load).
  void step();
  /// The next step as a linear system, for a solver that adds loads or couples more unknowns.
  StepForm step_form() const;
  /// Completes the step of step_form() with its solution d^{n+1}.
  void complete_step(const Eigen::VectorXd& displacement);
  const StructureState& state() const { return state_; }
  double time_step() const { return time_step_; }
  /// The current level, d^{n-1} included, for restore().
  SchemeLevel level() const { return {state_, previous_displacement_}; }
  /// Goes on from a saved level; std::invalid_argument if its sizes are not the structure's.
  void restore(const SchemeLevel& level);

 private:
  const StructureMatrices* matrices_;
  const DirichletMotion<dim>* motion_;
  double time_step_;
  std::optional<ConstrainedSolver> solver_;  ///< of effective_matrix(), made by the first step()
  StructureState state_;
  Eigen::VectorXd previous_displacement_;
};

extern template class NewmarkScheme<2>;
extern template class NewmarkScheme<3>;
extern template class BackwardScheme<2>;
extern template class BackwardScheme<3>;

}  // namespace wmbp::structure
