#include "verification/poiseuille_flowrate_case.hpp"

#include "fem/error_norms.hpp"
#include "mesh/gmsh_mesh.hpp"
#include "physics/inlet_profiles.hpp"
#include "physics/stationary_flow_solver.hpp"
#include "verification/convergence.hpp"
#include "verification/pipe_meridian.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace wmbp::verification {
namespace {

constexpr double radius = 4e-3;                 // R [m]
constexpr double flow_rate = 0.1e-3 / 60.0;     // Q [m^3/s], 0.1 l/min
const physics::FluidProperties blood{};

/// Hagen-Poiseuille flow of the flow rate Q in a pipe along the last coordinate z, whose other
/// coordinates span the section: r in (r, z), (x, y) in 3D. The outlet z = L is at p = 0.
template <int dim>
struct HagenPoiseuille {
  static constexpr int axial = dim - 1;
  double length;  ///< L [m]

  static double mean_velocity() { return flow_rate / (std::numbers::pi * radius * radius); }
  /// G = 8 mu Q / (pi R^4) [Pa/m].
  static double pressure_gradient() { return 8.0 * blood.viscosity * flow_rate / (std::numbers::pi * std::pow(radius, 4)); }
  double pressure_drop() const { return pressure_gradient() * length; }

  static Vector<dim> velocity(const Point<dim>& x) {
    Vector<dim> u = Vector<dim>::Zero();
    u[axial] = 2.0 * mean_velocity() * (1.0 - x.template head<axial>().squaredNorm() / (radius * radius));
    return u;
  }
  static fem::Gradient<dim> gradient(const Point<dim>& x) {
    fem::Gradient<dim> G = fem::Gradient<dim>::Zero();
    G.row(axial).template head<axial>() = -4.0 * mean_velocity() * x.template head<axial>().transpose() / (radius * radius);
    return G;
  }
};

/// The cylinder of radius R along z in [0, L] by gmsh's built-in kernel, cells of size h.
std::string cylinder_geometry(double h, double length) {
  return fmt::format(R"(
Point(1) = {{0, 0, 0, {0}}};
Point(2) = {{{1}, 0, 0, {0}}}; Point(3) = {{0, {1}, 0, {0}}}; Point(4) = {{-{1}, 0, 0, {0}}}; Point(5) = {{0, -{1}, 0, {0}}};
Circle(1) = {{2, 1, 3}}; Circle(2) = {{3, 1, 4}}; Circle(3) = {{4, 1, 5}}; Circle(4) = {{5, 1, 2}};
Curve Loop(1) = {{1, 2, 3, 4}}; Plane Surface(1) = {{1}};
out[] = Extrude {{0, 0, {2}}} {{ Surface{{1}}; }};
Physical Surface("inlet") = {{1}}; Physical Surface("outlet") = {{out[0]}};
Physical Surface("wall") = {{out[2], out[3], out[4], out[5]}}; Physical Volume("fluid") = {{out[1]}};
)",
                     h, radius, length);
}

/// The pipe's scene in one coordinate system: its length and its mesh of cells of size h.
template <fem::CoordinateSystem Coords>
struct Pipe;

template <>
struct Pipe<fem::Axisymmetric> {
  static constexpr double length = 16e-3;  // L [m]
  static mesh::SimplexMesh<2> mesh(int n) { return mesh::mesh_from_geo<2>(pipe_meridian_geometry(n, radius, length)); }
};

template <>
struct Pipe<fem::Cartesian<3>> {
  static constexpr double length = 8e-3;  // L [m]
  static mesh::SimplexMesh<3> mesh(int n) { return mesh::mesh_from_geo<3>(cylinder_geometry(radius / n, length)); }
};

template <int dim, fem::CoordinateSystem Coords>
physics::FlowProblem<dim> pipe_problem(const mesh::SimplexMesh<dim>& mesh) {
  physics::FlowProblem<dim> problem{.parameters = {.fluid = blood}, .convection = true};
  auto& conditions = problem.boundary_conditions;
  // fully developed flow satisfies sigma n = -p n at the outlet once its tangential velocity is
  // held at zero (the stress form carries the tangential traction mu du_z/dr)
  conditions.velocity = {physics::flow_rate_inlet<dim, Coords>(mesh, "inlet", flow_rate),
                         physics::zero_tangential_velocity<dim>("outlet", HagenPoiseuille<dim>::axial),
                         physics::no_slip<dim>("wall")};
  conditions.traction = {physics::prescribed_pressure<dim>("outlet", 0.0)};
  return problem;
}

struct LevelResult {
  int cells_across;  ///< R / h
  double h;          ///< mean cell size (|Omega_h| / cells)^(1/dim) [m]
  mesh::Index unknowns;
  double inflow_error;   ///< Q_in / Q - 1
  double outflow_error;  ///< Q_out / Q - 1
  double velocity_l2;    ///< ||u - u_h||_L2 / ||u||_L2
  double pressure_drop_error;  ///< (p_in - p_out) / (8 mu L Q / (pi R^4)) - 1
  int newton_iterations;
  double seconds;  ///< wall time of meshing and solving [s]
};

/// ||u - u_h||_L2 / ||u||_L2 over all velocity components, in the measure of the coordinates.
template <int dim, fem::CoordinateSystem Coords>
double relative_velocity_l2_error(const physics::StationaryFlowSolver<dim, Coords>& solver) {
  const fem::DofMap<dim>& dofs = solver.space().dofs();
  const auto distance = [&](const auto& component_values) {
    double squared = 0.0;
    for (int c = 0; c < dim; ++c) {
      const auto errors = fem::error_norms<dim, 1, Coords>(
          dofs, component_values(c), [&](const Point<dim>& x) { return HagenPoiseuille<dim>::velocity(x)[c]; },
          [&](const Point<dim>& x) { return Vector<dim>(HagenPoiseuille<dim>::gradient(x).row(c).transpose()); }, 4);
      squared += errors.l2 * errors.l2;
    }
    return std::sqrt(squared);
  };
  return distance([&](int c) { return solver.component(c); }) /
         distance([&](int) { return Eigen::VectorXd::Zero(dofs.n_dofs()).eval(); });
}

/// (|Omega_h| / cells)^(1/dim): the size that the error of an unstructured mesh scales with [m].
template <int dim>
double mean_cell_size(const mesh::SimplexMesh<dim>& mesh) {
  double measure = 0.0;
  for (mesh::Index c = 0; c < mesh.n_cells(); ++c) measure += mesh.cell_measure(c);
  return std::pow(measure / mesh.n_cells(), 1.0 / dim);
}

template <fem::CoordinateSystem Coords>
LevelResult solve_level(int cells_across) {
  constexpr int dim = Coords::dimension;
  const auto start = std::chrono::steady_clock::now();
  const HagenPoiseuille<dim> exact{Pipe<Coords>::length};
  const auto mesh = Pipe<Coords>::mesh(cells_across);
  physics::StationaryFlowSolver<dim, Coords> solver(mesh, pipe_problem<dim, Coords>(mesh));
  solver.run();
  return {cells_across,
          mean_cell_size(mesh),
          solver.space().layout().n_dofs(),
          -solver.flow_rate("inlet") / flow_rate - 1.0,
          solver.flow_rate("outlet") / flow_rate - 1.0,
          relative_velocity_l2_error(solver),
          (solver.mean_pressure("inlet") - solver.mean_pressure("outlet")) / exact.pressure_drop() - 1.0,
          int(solver.history().relative_updates.size()),
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}

/// The pressure drop's tolerance C (R / h)^-order on the finest mesh, from its measured convergence:
/// on the structured meridians it converges at order 2 with |error| = 0.27 (R / h)^-2 (n = 4 to
/// 64), and C is twice that constant; on the non-nested unstructured cylinders it converges
/// erratically (errors 15, 3.5, 2.0, 0.23, -0.77 % at n = 3, 4, 6, 8, 12), below the first-order
/// envelope 0.14 (R / h)^-1 from n = 4 on, and C is about twice that.
template <fem::CoordinateSystem Coords>
struct PressureDropTolerance;
template <>
struct PressureDropTolerance<fem::Axisymmetric> {
  static constexpr double constant = 0.5;
  static constexpr int order = 2;
};
template <>
struct PressureDropTolerance<fem::Cartesian<3>> {
  static constexpr double constant = 0.25;
  static constexpr int order = 1;
};

template <fem::CoordinateSystem Coords>
verify::Report poiseuille_flowrate(const std::string& name, const std::string& description,
                                   const std::vector<int>& cells_across) {
  constexpr int dim = Coords::dimension;
  verify::Report report{name, description, {}, {}};
  const HagenPoiseuille<dim> exact{Pipe<Coords>::length};
  const double U = HagenPoiseuille<dim>::mean_velocity();
  report.notes.push_back(fmt::format(
      "R = {} mm, L = {} mm, Q = {:.4g} ml/s, U = {:.4g} m/s, Re = rho U 2R / mu = {:.1f}, blood mu = {} Pa s; "
      "exact pressure drop 8 mu L Q / (pi R^4) = {:.5g} Pa; gmsh meshes with n cells across R; rates in h = (|Omega_h| / cells)^(1/dim)",
      1e3 * radius, 1e3 * exact.length, 1e6 * flow_rate, U, blood.density * U * 2.0 * radius / blood.viscosity,
      blood.viscosity, exact.pressure_drop()));
  report.notes.push_back(
      "   n   unknowns  Q_in error  Q_out error  |u - u_h|/|u|  rate   dp error    rate  Newton  time [s]");
  std::vector<LevelResult> levels;
  for (const int n : cells_across) {
    levels.push_back(solve_level<Coords>(n));
    const LevelResult& now = levels.back();
    const LevelResult* before = levels.size() >= 2 ? &levels[levels.size() - 2] : nullptr;
    const double dp_error = std::abs(now.pressure_drop_error);
    const double before_dp_error = before ? std::abs(before->pressure_drop_error) : 0.0;
    report.notes.push_back(fmt::format(
        "{:4d}  {:8d}  {:+.2e}   {:+.2e}    {:.4e}   {}  {:+.3e}  {}  {:4d}   {:6.2f}", n, now.unknowns,
        now.inflow_error, now.outflow_error, now.velocity_l2,
        rate_column(before ? &before->velocity_l2 : nullptr, now.velocity_l2, before ? before->h : 0.0, now.h),
        now.pressure_drop_error, rate_column(before ? &before_dp_error : nullptr, dp_error, before ? before->h : 0.0, now.h),
        now.newton_iterations, now.seconds));
  }
  const LevelResult& coarse = levels[levels.size() - 2];
  const LevelResult& fine = levels.back();
  report.quantities.push_back({"velocity L2 rate (finest pair)",
                               observed_rate(coarse.velocity_l2, fine.velocity_l2, coarse.h, fine.h), 2.0, 0.3,
                               verify::Criterion::absolute, "", "P1 a priori estimate, O(h^2), h = (|Omega_h| / cells)^(1/dim)"});
  double worst_inflow = 0.0, worst_outflow = 0.0;
  for (const LevelResult& level : levels) {
    worst_inflow = std::max(worst_inflow, std::abs(level.inflow_error));
    worst_outflow = std::max(worst_outflow, std::abs(level.outflow_error));
  }
  report.quantities.push_back({"max over meshes |Q_in / Q - 1|", worst_inflow, 1e-12, 0.0, verify::Criterion::upper_bound,
                               "", "flux-matched profile: its P1 interpolant carries Q (physics::flow_rate_inlet)"});
  report.quantities.push_back({"max over meshes |Q_out / Q - 1|", worst_outflow, 1e-10, 0.0,
                               verify::Criterion::upper_bound, "", "discrete continuity tested with q_h = 1"});
  using Tolerance = PressureDropTolerance<Coords>;
  const double tolerance = Tolerance::constant / std::pow(double(fine.cells_across), Tolerance::order);
  report.quantities.push_back({fmt::format("pressure drop p_in - p_out, n = {}", fine.cells_across),
                               (1.0 + fine.pressure_drop_error) * exact.pressure_drop(), exact.pressure_drop(), tolerance,
                               verify::Criterion::relative, "Pa",
                               fmt::format("8 mu L Q / (pi R^4), tolerance {} (R / h)^-{} from the measured convergence",
                                           Tolerance::constant, Tolerance::order)});
  return report;
}

}  // namespace

verify::Report poiseuille_flowrate_axisym(Effort effort) {
  return poiseuille_flowrate<fem::Axisymmetric>(
      "poiseuille-flowrate-axisym", "fitted axisymmetric pipe with a flow-rate inlet: Hagen-Poiseuille profile, rate 2, mass balance, pressure drop",
      effort == Effort::full ? std::vector<int>{4, 8, 16, 32, 64} : std::vector<int>{4, 8, 16});
}

verify::Report poiseuille_flowrate_3d(Effort effort) {
  return poiseuille_flowrate<fem::Cartesian<3>>(
      "poiseuille-flowrate-3d", "fitted 3D pipe with a flow-rate inlet: Hagen-Poiseuille profile, rate 2, mass balance, pressure drop",
      effort == Effort::full ? std::vector<int>{3, 4, 6, 8, 12} : std::vector<int>{3, 4, 6});
}

}  // namespace wmbp::verification
