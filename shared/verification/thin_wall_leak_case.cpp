#include "verification/thin_wall_leak_case.hpp"

#include "fem/affine_map.hpp"
#include "levelset/booleans.hpp"
#include "levelset/shapes.hpp"
#include "mesh/structured_mesh.hpp"
#include "physics/stationary_flow_solver.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace wmbp::verification {
namespace {

constexpr double inlet_pressure = 10.0;   // P_in [Pa]
constexpr double outlet_pressure = 2.0;   // P_out [Pa]
constexpr double width = 2e-3;            // channel height, tube radius, duct side [m]
constexpr double length = 4.0 * width;    // along the flow [m]
/// Tilt of the wall against the cross-section of the channel [rad].
constexpr double tilt = 0.2;
/// Where the wall's middle plane crosses the channel axis, as a fraction of the length: off the
/// grid lines of every level used.
constexpr double wall_position = 0.437;
/// Wall thickness in cell legs h: below a fifth of the cell size however it is measured.
constexpr double thickness_in_legs = 1.0 / 6.0;
/// Largest flow rate through the ends with the wall, relative to that of the open channel (issue 3).
constexpr double leak_tolerance = 1e-10;
/// The pressure jump is carried exactly up to the round-off of the direct solve.
constexpr double jump_tolerance = 1e-8;
const physics::FluidProperties blood{};

/// A straight channel on the box [0, upper] along the axis flow_axis, its ends named inlet and
/// outlet, its side walls no-slip (in axisymmetry the axis r = 0 is no wall).
template <int dim>
struct Channel {
  std::string name;
  Point<dim> upper;
  std::array<int, dim> divisions_per_level;  ///< cells per axis at n = 1
  int flow_axis;
  std::string inlet, outlet;
  std::vector<std::string> side_walls;
  Vector<dim> wall_normal;  ///< unit normal of the wall, pointing downstream
  double exact_open_flow_rate;  ///< Q of fully developed flow at P_in - P_out [m^3/s] (planar: [m^2/s])
};

double pressure_gradient() { return (inlet_pressure - outlet_pressure) / length; }

Channel<2> planar_channel() {
  return {"planar", {length, width}, {4, 1}, 0, "left", "right", {"bottom", "top"},
          {std::cos(tilt), std::sin(tilt)},
          std::pow(width, 3) * pressure_gradient() / (12.0 * blood.viscosity)};
}

Channel<2> axisymmetric_channel() {
  return {"axisym", {width, length}, {1, 4}, 1, "bottom", "top", {"right"},
          {std::sin(tilt), std::cos(tilt)},
          std::numbers::pi * std::pow(width, 4) * pressure_gradient() / (8.0 * blood.viscosity)};
}

/// Fully developed flow through a square duct of side a: Q = a^4 G / (12 mu) (1 - 192 / pi^5
/// sum_{k odd} tanh(k pi / 2) / k^5) (White, Viscous Fluid Flow, Eq. 3-48).
double square_duct_flow_rate() {
  double sum = 0.0;
  for (int k = 1; k < 200; k += 2) sum += std::tanh(k * std::numbers::pi / 2.0) / std::pow(k, 5);
  return std::pow(width, 4) * pressure_gradient() / (12.0 * blood.viscosity) *
         (1.0 - 192.0 / std::pow(std::numbers::pi, 5) * sum);
}

Channel<3> duct_channel() {
  return {"3D", {length, width, width}, {4, 1, 1}, 0, "left", "right", {"bottom", "top", "front", "back"},
          Vector<3>(std::cos(tilt), std::sin(tilt) * std::cos(0.5), std::sin(tilt) * std::sin(0.5)),
          square_duct_flow_rate()};
}

template <int dim>
physics::FlowProblem<dim> channel_problem(const Channel<dim>& channel, bool with_wall) {
  physics::FlowProblem<dim> problem{.parameters = {.fluid = blood}, .convection = false};
  auto& conditions = problem.boundary_conditions;
  conditions.velocity = {physics::zero_tangential_velocity<dim>(channel.inlet, channel.flow_axis),
                         physics::zero_tangential_velocity<dim>(channel.outlet, channel.flow_axis)};
  for (const std::string& wall : channel.side_walls) conditions.velocity.push_back(physics::no_slip<dim>(wall));
  conditions.traction = {physics::prescribed_pressure<dim>(channel.inlet, inlet_pressure),
                         physics::prescribed_pressure<dim>(channel.outlet, outlet_pressure)};
  if (with_wall) conditions.nitsche = {physics::weak_no_slip<dim>(std::string(physics::embedded_interface))};
  return problem;
}

/// The point where the middle plane of the wall crosses the channel axis [m].
template <int dim>
Point<dim> wall_centre(const Channel<dim>& channel) {
  Point<dim> centre = 0.5 * channel.upper;
  centre[channel.flow_axis] = wall_position * length;
  return centre;
}

/// The slab |n . (x - c)| <= t / 2: the intersection of two half-spaces, an exact signed distance.
template <int dim>
levelset::Intersection<dim> thin_wall(const Channel<dim>& channel, double thickness) {
  const Point<dim> centre = wall_centre(channel);
  const Vector<dim>& n = channel.wall_normal;
  return levelset::Intersection<dim>(std::vector<levelset::LevelSetPtr<dim>>{
      std::make_shared<levelset::HalfSpace<dim>>(centre + 0.5 * thickness * n, n),
      std::make_shared<levelset::HalfSpace<dim>>(centre - 0.5 * thickness * n, -n)});
}

/// Mean pressure over the upstream [0] and downstream [1] face of the wall [Pa]: p_h of the
/// active cell that carries each interface point. The fluid of an active cell lies on one side of
/// the wall, and so does its centroid, which tells the face (neither the position of the point, for
/// the interpolated face of a refined leaf may reach past the middle of the wall, nor the normal,
/// which on the pieces that close gaps between refined neighbours is that of a mesh facet).
template <int dim, fem::CoordinateSystem Coords>
std::array<double, 2> face_pressures(const physics::CutFlowSpace<dim, Coords>& space, const Eigen::VectorXd& solution,
                                     const Point<dim>& wall_centre, const Vector<dim>& wall_normal) {
  const cut::FluidDomain<dim>& domain = space.domain();
  std::array<double, 2> integral{}, area{};
  for (const cut::InterfacePoints<dim>& piece : space.quadrature().interface()) {
    const fem::AffineMap<dim> map(domain.mesh().cell_points(domain.active_cell(piece.active).cell));
    const auto dofs = domain.cell_dofs(piece.active);
    const int face = wall_normal.dot(space.quadrature().fluid_centroid(piece.active) - wall_centre) < 0.0 ? 0 : 1;
    for (int q = 0; q < piece.rule.size(); ++q) {
      const Point<dim> xi = map.to_reference(piece.rule.points[q]);
      double p = (1.0 - xi.sum()) * solution[space.layout().global(dim, dofs[0])];
      for (int i = 0; i < dim; ++i) p += xi[i] * solution[space.layout().global(dim, dofs[i + 1])];
      integral[face] += piece.rule.weights[q] * p;
      area[face] += piece.rule.weights[q];
    }
  }
  return {integral[0] / area[0], integral[1] / area[1]};
}

struct LeakResult {
  std::string channel;
  int n;
  mesh::Index cells;
  mesh::Index cut_cells;
  mesh::Index split_cells;  ///< cells with fluid on both sides of the wall
  mesh::Index extra_dofs;   ///< scalar dofs beyond one per vertex
  double open_flow_rate;    ///< Q_open [m^3/s]
  double exact_open_flow_rate;
  double inflow;   ///< into the inlet with the wall [m^3/s]
  double outflow;  ///< out of the outlet with the wall [m^3/s]
  std::array<double, 2> face_pressure;  ///< upstream, downstream [Pa]
  double seconds;

  double leak() const { return std::max(std::abs(inflow), std::abs(outflow)) / open_flow_rate; }
  double jump_error() const {
    return (face_pressure[0] - face_pressure[1]) / (inlet_pressure - outlet_pressure) - 1.0;
  }
};

template <int dim, fem::CoordinateSystem Coords>
LeakResult solve_channel(const Channel<dim>& channel, int n) {
  const auto start = std::chrono::steady_clock::now();
  std::array<int, dim> divisions;
  for (int i = 0; i < dim; ++i) divisions[i] = n * channel.divisions_per_level[i];
  const auto mesh = mesh::structured_simplex_mesh<dim>(Point<dim>::Zero(), channel.upper, divisions);
  const double leg = width / n;

  physics::StationaryFlowSolver<dim, Coords> open(mesh, channel_problem(channel, false));
  open.run();

  cut::FluidDomain<dim> domain(mesh);
  domain.update(thin_wall(channel, thickness_in_legs * leg));
  physics::CutStationaryFlowSolver<dim, Coords> walled(domain, channel_problem(channel, true));
  walled.run();

  mesh::Index split_cells = 0;
  for (mesh::Index c = 0; c < mesh.n_cells(); ++c) split_cells += domain.component_count(c) >= 2;
  return {channel.name,
          n,
          mesh.n_cells(),
          domain.n_cut_cells(),
          split_cells,
          domain.n_dofs() - mesh.n_vertices(),
          open.flow_rate(channel.outlet),
          channel.exact_open_flow_rate,
          -walled.flow_rate(channel.inlet),
          walled.flow_rate(channel.outlet),
          face_pressures(walled.space(), walled.solution(), wall_centre(channel), channel.wall_normal),
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}

std::string leak_row(const LeakResult& r) {
  return fmt::format("  {:7} {:3d} {:7d} {:5d} {:5d} {:6d}  {:.4e} ({:+.2e})  {:+.2e}  {:+.2e}  {:.6f} {:.6f} "
                     "{:+.2e}  {:6.2f}",
                     r.channel, r.n, r.cells, r.cut_cells, r.split_cells, r.extra_dofs, r.open_flow_rate,
                     r.open_flow_rate / r.exact_open_flow_rate - 1.0, r.inflow / r.open_flow_rate,
                     r.outflow / r.open_flow_rate, r.face_pressure[0], r.face_pressure[1], r.jump_error(), r.seconds);
}

}  // namespace

verify::Report thin_wall_leak(Effort effort) {
  verify::Report report{"thin-wall-leak",
                        "A wall of h/6 embedded across a channel (tilted, off the grid) between two reservoirs at "
                        "different pressures, Stokes: no flux through it and the pressure jump carried, which "
                        "needs one dof copy per side of the wall (dof doubling on split cells)",
                        {},
                        {}};
  const physics::FlowPenalties penalties;
  report.notes.push_back(fmt::format(
      "P_in = {} Pa, P_out = {} Pa, blood mu = {} Pa s; channel {} x {} mm; wall {:.4f} h thick, tilted {} rad, at {} L; "
      "P1-P1, gamma_Sigma = {}, gamma_g = {}, gamma_p = {}",
      inlet_pressure, outlet_pressure, blood.viscosity, 1e3 * length, 1e3 * width, thickness_in_legs, tilt,
      wall_position, penalties.nitsche, penalties.ghost, penalties.pressure_jump));
  report.notes.push_back("  Q_open: open channel, same mesh, fitted solver (rel. error against fully developed flow); "
                         "Q_in, Q_out: with the wall, relative to Q_open; p_up, p_down: mean p_h on the wall faces");
  report.notes.push_back("  channel   n   cells   cut split  extra  Q_open [m^3/s] (error)  Q_in/Q_open  "
                         "Q_out/Q_open  p_up     p_down   jump err  time [s]");
  const bool full = effort == Effort::full;
  std::vector<LeakResult> results;
  for (const int n : full ? std::vector<int>{8, 32} : std::vector<int>{8})
    results.push_back(solve_channel<2, fem::Cartesian<2>>(planar_channel(), n));
  for (const int n : full ? std::vector<int>{8, 32} : std::vector<int>{8})
    results.push_back(solve_channel<2, fem::Axisymmetric>(axisymmetric_channel(), n));
  for (const int n : full ? std::vector<int>{4, 8} : std::vector<int>{3})
    results.push_back(solve_channel<3, fem::Cartesian<3>>(duct_channel(), n));
  for (const LeakResult& r : results) {
    report.notes.push_back(leak_row(r));
    const std::string at = fmt::format(" ({}, n = {})", r.channel, r.n);
    report.quantities.push_back({"flow through the wall / Q_open" + at, r.leak(), leak_tolerance, 0.0,
                                 verify::Criterion::upper_bound, "", "issue 3: < 1e-10 of the open-channel flux"});
    report.quantities.push_back({"pressure jump across the wall" + at, r.face_pressure[0] - r.face_pressure[1],
                                 inlet_pressure - outlet_pressure, jump_tolerance, verify::Criterion::relative, "Pa",
                                 "P_in - P_out (exact discrete solution u = 0, p piecewise constant)"});
  }
  return report;
}

}  // namespace wmbp::verification
