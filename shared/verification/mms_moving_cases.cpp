#include "verification/mms_moving_cases.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <tuple>
#include <vector>

#include "levelset/motion_laws.hpp"
#include "levelset/shapes.hpp"
#include "mesh/structured_mesh.hpp"
#include "physics/unsteady_flow_solver.hpp"
#include "verification/convergence.hpp"
#include "verification/flow_error_norms.hpp"

namespace wmbp::verification {
namespace {

constexpr double pi = std::numbers::pi;
constexpr double end_time = 0.5;
constexpr double amplitude = 0.15;  // of the body's translation along x (2D) or z (axisym)
const physics::FluidProperties fluid{.density = 1.0, .viscosity = 0.1};

double g(double t) { return 1.0 + 0.5 * std::sin(2.0 * pi * t); }
double g_rate(double t) { return pi * std::cos(2.0 * pi * t); }

/// Exact fields of a manufactured flow as functions of (x, t).
struct Manufactured {
  std::function<Vector<2>(const Point<2>&, double)> velocity;
  std::function<fem::Gradient<2>(const Point<2>&, double)> gradient;
  std::function<double(const Point<2>&, double)> pressure;
  std::function<Vector<2>(const Point<2>&, double)> force;
};

/// The Taylor-Green-like field of the planar case: D(U) = π cos πx cos πy diag(1, −1),
/// (U . grad) U = (π/2) (sin 2πx, sin 2πy), ΔU = −2π² U.
Manufactured planar_flow() {
  const double rho = fluid.density, mu = fluid.viscosity;
  const auto shape = [](const Point<2>& x) {
    return Vector<2>(std::sin(pi * x[0]) * std::cos(pi * x[1]), -std::cos(pi * x[0]) * std::sin(pi * x[1]));
  };
  Manufactured m;
  m.velocity = [=](const Point<2>& x, double t) { return (g(t) * shape(x)).eval(); };
  m.gradient = [](const Point<2>& x, double t) {
    const double sx = std::sin(pi * x[0]), cx = std::cos(pi * x[0]), sy = std::sin(pi * x[1]), cy = std::cos(pi * x[1]);
    fem::Gradient<2> G;
    G << pi * cx * cy, -pi * sx * sy, pi * sx * sy, -pi * cx * cy;
    return (g(t) * G).eval();
  };
  m.pressure = [](const Point<2>& x, double t) { return g(t) * std::cos(pi * x[0]) * std::cos(pi * x[1]); };
  m.force = [=](const Point<2>& x, double t) {
    const Vector<2> U = shape(x);
    const Vector<2> convection = 0.5 * pi * Vector<2>(std::sin(2 * pi * x[0]), std::sin(2 * pi * x[1]));
    const Vector<2> pressure_gradient =
        -pi * Vector<2>(std::sin(pi * x[0]) * std::cos(pi * x[1]), std::cos(pi * x[0]) * std::sin(pi * x[1]));
    return (rho * (g_rate(t) * U + g(t) * g(t) * convection) + mu * 2.0 * pi * pi * g(t) * U + g(t) * pressure_gradient)
        .eval();
  };
  return m;
}

/// The axisymmetric field u = g (−r C, (2/π) S), C = cos πz, S = sin πz (Stokes stream function
/// ψ = g r² S / π): div u = ∂_r u_r + u_r / r + ∂_z u_z = 0; the momentum equation in (r, z) with
/// the vector Laplacian Δu_r − u_r / r² = g π² r C and Δu_z = −2 g π S.
Manufactured axisymmetric_flow() {
  const double rho = fluid.density, mu = fluid.viscosity;
  Manufactured m;
  m.velocity = [](const Point<2>& x, double t) {
    return Vector<2>(-g(t) * x[0] * std::cos(pi * x[1]), 2.0 * g(t) * std::sin(pi * x[1]) / pi);
  };
  m.gradient = [](const Point<2>& x, double t) {
    const double C = std::cos(pi * x[1]), S = std::sin(pi * x[1]);
    fem::Gradient<2> G;
    G << -C, pi * x[0] * S, 0.0, 2.0 * C;
    return (g(t) * G).eval();
  };
  m.pressure = [](const Point<2>& x, double t) { return g(t) * std::cos(pi * x[0]) * std::cos(pi * x[1]); };
  m.force = [=](const Point<2>& x, double t) {
    const double r = x[0], C = std::cos(pi * x[1]), S = std::sin(pi * x[1]);
    const double a = g(t), da = g_rate(t);
    const double f_r = rho * (-da * r * C + a * a * r * (C * C + 2.0 * S * S)) - a * pi * std::sin(pi * r) * C -
                       mu * a * pi * pi * r * C;
    const double f_z =
        rho * (2.0 * da * S / pi + 4.0 * a * a * S * C / pi) - a * pi * std::cos(pi * r) * S + mu * 2.0 * a * pi * S;
    return Vector<2>(f_r, f_z);
  };
  return m;
}

/// σ(u, p) n of the exact fields in the (r, z) or (x, y) plane.
physics::TractionField<2> exact_traction(const Manufactured& m, double t) {
  return [=](const Point<2>& x, const Vector<2>& n) {
    const fem::Gradient<2> G = m.gradient(x, t);
    const Eigen::Matrix2d stress =
        fluid.viscosity * (G + G.transpose()) - m.pressure(x, t) * Eigen::Matrix2d::Identity();
    return (stress * n).eval();
  };
}

struct Scene {
  Manufactured flow;
  Point<2> body_center;
  double body_radius;
  int moving_axis;                        ///< the body translates along this axis
  std::vector<std::string> strong_sides;  ///< u = u_exact strongly
  std::string traction_side;
};

struct Level {
  double h;
  mesh::Index unknowns;
  double velocity_l2;
  mesh::Index extended;
};

template <class Coords>
Level solve(const Scene& scene, int n, physics::TimeScheme scheme) {
  const double h = 1.0 / n, dt = h / 4.0;
  const auto mesh = mesh::structured_simplex_mesh<2>({0.0, 0.0}, {1.0, 1.0}, {n, n});
  const int axis = scene.moving_axis;
  auto body = std::make_shared<levelset::MovingBody<2>>(
      std::make_shared<levelset::Ball<2>>(scene.body_center, scene.body_radius),
      levelset::translation_motion<2>(
          [axis](double t) { return (amplitude * std::sin(2.0 * pi * t) * Vector<2>::Unit(axis)).eval(); },
          [axis](double t) { return (amplitude * 2.0 * pi * std::cos(2.0 * pi * t) * Vector<2>::Unit(axis)).eval(); }));
  const Manufactured& m = scene.flow;
  physics::UnsteadyFlowProblem<2> problem{.parameters = {.fluid = fluid}};
  problem.boundary_conditions = [&scene, &m](double t) {
    physics::FlowBoundaryConditions<2> conditions;
    const physics::VectorField<2> exact = [&m, t](const Point<2>& x) { return m.velocity(x, t); };
    for (const std::string& side : scene.strong_sides) conditions.velocity.push_back({side, exact});
    conditions.traction = {{scene.traction_side, exact_traction(m, t)}};
    conditions.nitsche = {{std::string(physics::embedded_interface), exact}};
    return conditions;
  };
  problem.body_force = m.force;
  physics::CutUnsteadyFlowSolver<2, Coords> solver(mesh, {body, [body](double t) { body->set_time(t); }}, problem,
                                                   {.scheme = scheme});
  solver.initialise(0.0, [&m](const Point<2>& x) { return m.velocity(x, 0.0); });
  const int steps = int(std::lround(end_time / dt));
  mesh::Index extended = 0;
  for (int k = 0; k < steps; ++k) extended += solver.step(dt).transfer.extended;
  cut::FluidQuadrature<2> accurate(6);
  accurate.rebuild(solver.domain());
  const ExactVelocity<2> exact{[&m](const Point<2>& x) { return m.velocity(x, end_time); },
                               [&m](const Point<2>& x) { return m.gradient(x, end_time); }};
  return {h, solver.space().layout().n_dofs(),
          velocity_error_norms<Coords>(solver.space(), accurate, solver.solution(), exact).l2, extended};
}

template <class Coords>
verify::Report convergence_report(verify::Report report, const Scene& scene, Effort effort) {
  const std::vector<int> divisions = effort == Effort::full ? std::vector<int>{8, 16, 32} : std::vector<int>{8, 16};
  report.notes.push_back("scheme     n  dt      unknowns  extended dofs  |u - u_h|_L2(t=0.5)  rate");
  for (const auto& [scheme, name, bound] :
       {std::tuple{physics::TimeScheme::bdf1, "BDF1", 0.9}, std::tuple{physics::TimeScheme::bdf2, "BDF2", 1.8}}) {
    std::vector<Level> levels;
    for (const int n : divisions) {
      levels.push_back(solve<Coords>(scene, n, scheme));
      const Level& now = levels.back();
      const Level* before = levels.size() >= 2 ? &levels[levels.size() - 2] : nullptr;
      report.notes.push_back(fmt::format(
          "{}  {:4d}  1/{:<4d}  {:8d}  {:13d}  {:.4e}           {}", name, n, 4 * n, now.unknowns, now.extended,
          now.velocity_l2,
          rate_column(before ? &before->velocity_l2 : nullptr, now.velocity_l2, before ? before->h : 0.0, now.h)));
    }
    const Level& coarse = levels[levels.size() - 2];
    const Level& fine = levels.back();
    // verify::Criterion has no lower bound: rate >= bound is bound / rate <= 1
    const double rate = observed_rate(coarse.velocity_l2, fine.velocity_l2, coarse.h, fine.h);
    report.notes.push_back(fmt::format("{} observed rate (finest pair) {:.3f}, required >= {}", name, rate, bound));
    report.quantities.push_back(
        {fmt::format("{} velocity L2 rate >= {} (h, dt = h/4 refined together): {} / rate", name, bound, bound),
         rate > 0.0 ? bound / rate : std::numeric_limits<double>::infinity(), 1.0, 0.0, verify::Criterion::upper_bound,
         "", name == std::string("BDF1") ? "O(h^2 + dt): rate 1 with dt ~ h" : "O(h^2 + dt^2): rate 2"});
  }
  return report;
}

}  // namespace

verify::Report mms_moving_2d(Effort effort) {
  const Scene scene{planar_flow(), {0.5, 0.5}, 0.2, 0, {"left", "bottom", "top"}, "right"};
  return convergence_report<fem::Cartesian<2>>(
      {"mms-moving-2d",
       "unsteady cut-FEM flow: manufactured Navier-Stokes solution outside a disc moving through the mesh, "
       "velocity L2 rates with BDF1 and BDF2",
       {},
       {"unit square, disc of radius 0.2 at (0.5 + 0.15 sin 2 pi t, 0.5), rho = 1, mu = 0.1, t = 0..0.5"}},
      scene, effort);
}

verify::Report mms_moving_axisym(Effort effort) {
  const Scene scene{axisymmetric_flow(), {0.0, 0.5}, 0.25, 1, {"right", "bottom"}, "top"};
  return convergence_report<fem::Axisymmetric>(
      {"mms-moving-axisym",
       "unsteady cut-FEM flow: manufactured axisymmetric Navier-Stokes solution outside a sphere moving along "
       "the axis, velocity L2 rates with BDF1 and BDF2",
       {},
       {"(r, z) in the unit square, sphere of radius 0.25 at z = 0.5 + 0.15 sin 2 pi t on the axis, rho = 1, "
        "mu = 0.1, t = 0..0.5"}},
      scene, effort);
}

}  // namespace wmbp::verification
