#include "verification/moving_cylinder_case.hpp"

#include "levelset/motion_laws.hpp"
#include "levelset/shapes.hpp"
#include "mesh/gmsh_mesh.hpp"
#include "physics/unsteady_flow_solver.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>

namespace wmbp::verification {
namespace {

using Planar = fem::Cartesian<2>;
using std::numbers::pi;

constexpr double diameter = 0.1, speed = 1.0, ramp_time = 0.25;
const Point<2> moving_start(0.35, 0.205), rest_position(0.8, 0.205);
constexpr physics::FluidProperties fluid{.density = 1.0, .viscosity = 5e-3};

/// The channel as .geo text, refined along the cylinder's path.
std::string channel_geometry(int level) {
  const double path = diameter / (5.0 * (1 << level)), far = 4.0 * path;
  return fmt::format(R"(
Point(1) = {{0, 0, 0}}; Point(2) = {{2, 0, 0}}; Point(3) = {{2, 0.41, 0}}; Point(4) = {{0, 0.41, 0}};
Line(1) = {{1, 2}}; Line(2) = {{2, 3}}; Line(3) = {{3, 4}}; Line(4) = {{4, 1}};
Curve Loop(1) = {{1, 2, 3, 4}}; Plane Surface(1) = {{1}};
Physical Curve("walls") = {{1, 3}}; Physical Curve("right") = {{2}}; Physical Curve("left") = {{4}};
Physical Surface("fluid") = {{1}};
Field[1] = Box; Field[1].VIn = {0}; Field[1].VOut = {1}; Field[1].Thickness = 0.1;
Field[1].XMin = 0.2; Field[1].XMax = 1.7; Field[1].YMin = 0.105; Field[1].YMax = 0.305;
Background Field = 1;
Mesh.MeshSizeExtendFromBoundary = 0; Mesh.MeshSizeFromPoints = 0; Mesh.MeshSizeFromCurvature = 0;
)",
                     path, far);
}

/// V(t) = U (1 - cos(pi t / t_r)) / 2 for t < t_r, then U [m/s].
double frame_speed(double t) { return t < ramp_time ? 0.5 * speed * (1.0 - std::cos(pi * t / ramp_time)) : speed; }
/// V'(t) [m/s^2].
double frame_acceleration(double t) {
  return t < ramp_time ? 0.5 * speed * pi / ramp_time * std::sin(pi * t / ramp_time) : 0.0;
}
/// ∫_0^t V [m].
double travelled(double t) {
  return t < ramp_time ? 0.5 * speed * (t - ramp_time / pi * std::sin(pi * t / ramp_time))
                       : speed * (t - 0.5 * ramp_time);
}

/// The cylinder carried through fluid at rest.
struct MovingScene {
  std::shared_ptr<levelset::MovingBody<2>> cylinder = std::make_shared<levelset::MovingBody<2>>(
      std::make_shared<levelset::Ball<2>>(moving_start, 0.5 * diameter),
      levelset::translation_motion<2>([](double t) { return Vector<2>(travelled(t), 0.0); },
                                      [](double t) { return Vector<2>(frame_speed(t), 0.0); }));

  physics::MovingBodies<2> bodies() const {
    return {cylinder, [body = cylinder](double t) { body->set_time(t); }};
  }

  physics::UnsteadyFlowProblem<2> problem() const {
    physics::UnsteadyFlowProblem<2> problem{.parameters = {.fluid = fluid}};
    problem.boundary_conditions = [body = cylinder](double) {
      physics::FlowBoundaryConditions<2> conditions;
      conditions.velocity = {physics::no_slip<2>("walls"), physics::no_slip<2>("right")};
      conditions.nitsche = {physics::moving_wall<2>(*body)};
      return conditions;
    };
    problem.backflow_stabilised = {"left"};
    return problem;
  }
};

/// The cylinder's frame: the far field at -V(t) and the frame's acceleration as a body force.
struct RestScene {
  physics::MovingBodies<2> bodies() const {
    return {std::make_shared<levelset::Ball<2>>(rest_position, 0.5 * diameter), {}};
  }

  physics::UnsteadyFlowProblem<2> problem() const {
    physics::UnsteadyFlowProblem<2> problem{.parameters = {.fluid = fluid}};
    problem.boundary_conditions = [](double t) {
      const physics::VectorField<2> far_field = [v = frame_speed(t)](const Point<2>&) { return Vector<2>(-v, 0.0); };
      physics::FlowBoundaryConditions<2> conditions;
      conditions.velocity = {{"walls", far_field}, {"right", far_field}};
      conditions.nitsche = {physics::weak_no_slip<2>(std::string(physics::embedded_interface))};
      return conditions;
    };
    problem.body_force = [](const Point<2>&, double t) {
      return Vector<2>(-fluid.density * frame_acceleration(t), 0.0);
    };
    problem.backflow_stabilised = {"left"};
    return problem;
  }
};

}  // namespace

MovingCylinderResult solve_moving_cylinder(const MovingCylinderSettings& settings) {
  const auto start = std::chrono::steady_clock::now();
  const auto mesh = mesh::mesh_from_geo<2>(channel_geometry(settings.level));
  const double path_size = diameter / (5.0 * (1 << settings.level));
  MovingCylinderResult result{.settings = settings, .cells = mesh.n_cells(), .time_step = 0.5 * path_size / speed};

  const MovingScene moving;
  const RestScene rest;
  const bool moves = settings.frame == CylinderFrame::moving;
  physics::CutUnsteadyFlowSolver<2, Planar> solver(mesh, moves ? moving.bodies() : rest.bodies(),
                                                   moves ? moving.problem() : rest.problem(),
                                                   {.scheme = physics::TimeScheme::bdf2});
  solver.initialise(0.0);
  result.steps = int(std::lround(settings.end_time / result.time_step));
  for (int n = 1; n <= result.steps; ++n) {
    const physics::StepDiagnostics& step = solver.step(result.time_step);
    if (step.transfer.dropped > 0 || step.transfer.extended + step.transfer.extrapolated > 0)
      ++result.steps_with_cover_changes;
    result.max_extension_layers = std::max(result.max_extension_layers, step.transfer.layers);
    result.drag.append(solver.time(), -solver.boundary_force(physics::embedded_interface)[0]);
  }
  result.high_frequency =
      high_frequency_content(result.drag.since(moving_cylinder_window_start), moving_cylinder_cutoff_hz);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

namespace {

std::string moving_cylinder_row(const MovingCylinderResult& r) {
  return fmt::format("  {:8s} {:5d} {:8d} {:7.5f} {:6d} {:6d} {:6d}  {:.5f}  {:.3e}  {:.3e}  {:7.1f}",
                     r.settings.frame == CylinderFrame::moving ? "moving" : "at rest", r.settings.level, r.cells,
                     r.time_step, r.steps, r.steps_with_cover_changes, r.max_extension_layers, r.high_frequency.mean,
                     r.high_frequency.rms, r.high_frequency.fraction, r.seconds);
}

}  // namespace

verify::Report moving_cylinder_smoothness(Effort effort) {
  verify::Report report{"moving-cylinder-smoothness",
                        "a cut cylinder carried through the background mesh (cells covered and uncovered every few "
                        "steps): no spikes in its drag, compared with the same flow in the cylinder's frame",
                        {},
                        {}};
  const bool full = effort == Effort::full;
  const int level = full ? 1 : 0;
  constexpr double end_time = 0.9;
  report.notes.push_back(fmt::format("Re = 20, BDF2 semi-implicit, cylinder moves h/2 per step; high-frequency "
                                     "content: RMS of the drag above {} Hz over t in [{}, {}] s, over the mean drag",
                                     moving_cylinder_cutoff_hz, moving_cylinder_window_start, end_time));
  report.notes.push_back("  frame    level    cells  dt [s]  steps covers layers  mean drag  HF RMS     "
                         "HF / mean  time [s]");
  const MovingCylinderResult moving = solve_moving_cylinder({level, end_time, CylinderFrame::moving});
  const MovingCylinderResult rest = solve_moving_cylinder({level, end_time, CylinderFrame::at_rest});
  report.notes.push_back(moving_cylinder_row(moving));
  report.notes.push_back(moving_cylinder_row(rest));
  const double ratio = moving.high_frequency.fraction / rest.high_frequency.fraction;
  report.notes.push_back(fmt::format("high-frequency content moving / at rest: {:.3g}", ratio));

  const std::string at = fmt::format(" (level {})", level);
  // the moving cut leaves a step-to-step ripple of about 0.9 % of the drag on both levels (the
  // fixed cut has none); a transfer that lost the history of uncovered dofs would spike by tens of %
  report.quantities.push_back({"drag HF content / mean drag, moving" + at, moving.high_frequency.fraction, 1e-2,
                               0.0, verify::Criterion::upper_bound, "",
                               "no spikes: the ripple stays below 1 % of the mean drag"});
  report.quantities.push_back({"drag HF content / mean drag, at rest" + at, rest.high_frequency.fraction, 1e-5, 0.0,
                               verify::Criterion::upper_bound, "", "a fixed cut: a smooth history"});
  report.quantities.push_back({"mean drag moving vs at rest" + at, moving.high_frequency.mean, rest.high_frequency.mean,
                               0.02, verify::Criterion::relative, "N/m",
                               "Galilean equivalence up to the distance of the channel's ends"});
  return report;
}

}  // namespace wmbp::verification
