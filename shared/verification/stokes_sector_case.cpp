#include "verification/stokes_sector_case.hpp"

#include "levelset/shapes.hpp"
#include "mesh/cell_locator.hpp"
#include "mesh/gmsh_mesh.hpp"
#include "physics/flow_probes.hpp"
#include "physics/stationary_flow_solver.hpp"
#include "verification/convergence.hpp"
#include "verification/pipe_meridian.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <numbers>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace wmbp::verification {
namespace {

constexpr double radius = 2e-3;                // R [m]
constexpr double length = 3.0 * radius;        // L [m]
constexpr double sphere_radius = radius / 2;   // a [m]
constexpr double pressure_drop = 1.0;          // dp = p_inlet - p_outlet [Pa]
constexpr std::array<std::string_view, 2> cut_planes{"cut_plane_start", "cut_plane_end"};
const physics::FluidProperties blood{};

/// Stokes flow driven by dp through the pipe along the last coordinate past the embedded sphere,
/// with symmetry planes (Eq. 3.8) on `slip_planes`. At the inlet and outlet the tangential velocity
/// is zero and the traction -p n: a condition of the continuous problem that the axisymmetric and
/// the 3D solver share, whether or not the flow is fully developed there.
template <int dim>
physics::FlowProblem<dim> sphere_in_pipe(std::span<const std::string_view> slip_planes) {
  constexpr int axial = dim - 1;
  physics::FlowProblem<dim> problem{.parameters = {.fluid = blood}, .convection = false};
  auto& conditions = problem.boundary_conditions;
  conditions.velocity = {physics::zero_tangential_velocity<dim>("inlet", axial),
                         physics::zero_tangential_velocity<dim>("outlet", axial), physics::no_slip<dim>("wall")};
  conditions.traction = {physics::prescribed_pressure<dim>("inlet", pressure_drop),
                         physics::prescribed_pressure<dim>("outlet", 0.0)};
  conditions.nitsche = {physics::weak_no_slip<dim>(std::string(physics::embedded_interface))};
  for (const std::string_view plane : slip_planes)
    conditions.nitsche.push_back(physics::weak_slip<dim>(std::string(plane)));
  return problem;
}

/// The sphere on the axis at mid-length, in (r, z) or in 3D.
template <int dim>
levelset::Ball<dim> sphere() {
  Point<dim> centre = Point<dim>::Zero();
  centre[dim - 1] = length / 2;
  return {centre, sphere_radius};
}

template <int dim>
const cut::FluidDomain<dim>& cut_by_sphere(cut::FluidDomain<dim>& domain) {
  domain.update(sphere<dim>());
  return domain;
}

/// The pipe in 3D: the 120-degree sector that the pump's sector solver uses, with its cut planes,
/// or the whole pipe, whose solution shows the error of the 3D discretisation without cut planes.
enum class Revolution { sector, whole };

/// Copies of the 3D domain in the full revolution.
int copies(Revolution revolution) { return revolution == Revolution::sector ? 3 : 1; }

/// The symmetry planes of the 3D domain.
std::span<const std::string_view> symmetry_planes(Revolution revolution) {
  if (revolution == Revolution::sector) return cut_planes;
  return {};
}

/// The 3D pipe by OpenCASCADE, unstructured tetrahedra of size h: the sector 0 <= theta <= 2 pi / 3
/// is the meridian in the plane y = 0 revolved about z. The faces are told apart by their bounding
/// boxes: the ends are thin in z, the cut planes y = 0 and theta = 2 pi / 3 in y and in x.
std::string pipe_geometry(double h, Revolution revolution) {
  const bool sector = revolution == Revolution::sector;
  std::string geo = fmt::format("SetFactory(\"OpenCASCADE\");\nMesh.MeshSizeMax = {}; Mesh.MeshSizeFromCurvature = 0;\n"
                                "R = {}; L = {}; e = 1e-3 * R;\n",
                                h, radius, length);
  geo += sector ? R"(Point(1) = {0, 0, 0}; Point(2) = {R, 0, 0}; Point(3) = {R, 0, L}; Point(4) = {0, 0, L};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Extrude {{0, 0, 1}, {0, 0, 0}, 2 * Pi / 3} { Surface{1}; }
)"
                : "Cylinder(1) = {0, 0, 0, 0, 0, L, R};\n";
  geo += R"(inlet[] = Surface In BoundingBox{-2 * R, -2 * R, -e, 2 * R, 2 * R, e};
outlet[] = Surface In BoundingBox{-2 * R, -2 * R, L - e, 2 * R, 2 * R, L + e};
Physical Surface("inlet") = {inlet[]}; Physical Surface("outlet") = {outlet[]};
wall[] = Surface{:}; wall[] -= {inlet[], outlet[]};
)";
  if (sector)
    geo += R"(start[] = Surface In BoundingBox{-e, -e, -e, R + e, e, L + e};
end[] = Surface In BoundingBox{-R / 2 - e, -e, -e, e, R * Sin(2 * Pi / 3) + e, L + e};
Physical Surface("cut_plane_start") = {start[]}; Physical Surface("cut_plane_end") = {end[]};
wall[] -= {start[], end[]};
)";
  return geo + "Physical Surface(\"wall\") = {wall[]}; Physical Volume(\"fluid\") = {Volume{:}};\n";
}

using AxisymmetricSolver = physics::CutStationaryFlowSolver<2, fem::Axisymmetric>;
using Solver3d = physics::CutStationaryFlowSolver<3, fem::Cartesian<3>>;

/// The axisymmetric solution on a meridian grid of m cells across R, read at points of the 3D pipe.
class AxisymmetricReference {
 public:
  explicit AxisymmetricReference(int m)
      : cells_across_(m),
        mesh_(mesh::mesh_from_geo<2>(pipe_meridian_geometry(m, radius, length))),
        domain_(mesh_),
        solver_(cut_by_sphere(domain_), sphere_in_pipe<2>({})),
        cells_(mesh_) {
    solver_.run();
  }

  int cells_across() const { return cells_across_; }
  const AxisymmetricSolver& solver() const { return solver_; }

  /// The velocity at points x of the 3D pipe [m/s]: (u_r, u_z) at (|x_1, x_2|, x_3), u_r along the
  /// radial direction of x. Zero where (r, z) lies outside the meridian's fluid, which is the
  /// velocity of the sphere and of the wall (the discrete interfaces and wall differ by O(h^2)).
  std::vector<Vector<3>> velocity_at(std::span<const Point<3>> points) const {
    std::vector<Point<2>> meridian;
    for (const Point<3>& x : points) meridian.push_back({std::hypot(x[0], x[1]), x[2]});
    const physics::ProbedFlow<physics::CutFlowSpace<2, fem::Axisymmetric>> flow{solver_.space(), cells_,
                                                                                solver_.solution(), blood.viscosity};
    const auto samples = physics::sample_flow(flow, std::span<const Point<2>>(meridian));
    std::vector<Vector<3>> velocities(points.size(), Vector<3>::Zero());
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (!samples[i].in_fluid) continue;
      const double r = meridian[i][0];
      const double radial = r > 0.0 ? samples[i].velocity[0] / r : 0.0;
      velocities[i] = Vector<3>(radial * points[i][0], radial * points[i][1], samples[i].velocity[1]);
    }
    return velocities;
  }

 private:
  int cells_across_;
  mesh::SimplexMesh<2> mesh_;
  cut::FluidDomain<2> domain_;
  AxisymmetricSolver solver_;
  mesh::CellLocator<2> cells_;
};

/// u_h at the points of the values, from the local unknowns of a cell.
template <class Values>
Vector<3> velocity_at_point(const Values& values, int q, const physics::CellUnknowns<3>::Vector& local) {
  return physics::CellUnknowns<3>::nodal(local).leftCols<3>().transpose() * values.values(q);
}

/// ||u_h - u_ref||_L2 / ||u_ref||_L2 over the fluid domain of the 3D solution, with the space's own
/// cell quadrature (the measure the assembly integrates with).
double relative_velocity_difference(const Solver3d& flow, const AxisymmetricReference& reference) {
  using Unknowns = physics::CellUnknowns<3>;
  std::vector<Point<3>> points;
  std::vector<double> weights;
  std::vector<Vector<3>> velocities;
  flow.space().for_each_cell([&](const auto& values, const auto& rows) {
    const Unknowns::Vector local = physics::gather<Unknowns>(flow.solution(), rows);
    for (int q = 0; q < values.n_points(); ++q) {
      points.push_back(values.point(q));
      weights.push_back(values.JxW(q));
      velocities.push_back(velocity_at_point(values, q, local));
    }
  });
  const std::vector<Vector<3>> exact = reference.velocity_at(points);
  double difference = 0.0, norm = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    difference += weights[i] * (velocities[i] - exact[i]).squaredNorm();
    norm += weights[i] * exact[i].squaredNorm();
  }
  return std::sqrt(difference / norm);
}

/// ||u_h . n||_L2 / ||u_h||_L2 over the fluid parts of both cut planes.
double relative_normal_velocity_on_cut_planes(const Solver3d& sector) {
  using Unknowns = physics::CellUnknowns<3>;
  double normal = 0.0, norm = 0.0;
  for (const std::string_view plane : cut_planes)
    sector.space().for_each_boundary_piece(plane, [&](const auto& values, const auto& piece, const auto& rows) {
      const Unknowns::Vector local = physics::gather<Unknowns>(sector.solution(), rows);
      for (int q = 0; q < values.n_points(); ++q) {
        const Vector<3> u = velocity_at_point(values, q, local);
        normal += values.JxW(q) * std::pow(u.dot(piece.normals[q]), 2);
        norm += values.JxW(q) * u.squaredNorm();
      }
    });
  return std::sqrt(normal / norm);
}

struct PipeLevel {
  int cells_across;  ///< R / h of the gmsh size
  double h;          ///< mean cell size (|Omega_bg| / cells)^(1/3) of the background mesh [m]
  mesh::Index cells;
  mesh::Index unknowns;
  double velocity_difference;  ///< ||u_3d - u_axisym||_L2 / ||u_axisym||_L2
  double drag;                 ///< force on the sphere along z, of the full revolution [N]
  double flow_rate;            ///< outlet flow rate of the full revolution [m^3/s]
  double normal_velocity;      ///< ||u . n||_L2 / ||u||_L2 on the cut planes (sector only)
  double seconds;              ///< wall time of meshing, solving and comparing [s]
};

PipeLevel solve_pipe(int n, Revolution revolution, const AxisymmetricReference& reference) {
  const auto start = std::chrono::steady_clock::now();
  const bool sector = revolution == Revolution::sector;
  const auto mesh = mesh::mesh_from_geo<3>(pipe_geometry(radius / n, revolution));
  cut::FluidDomain<3> domain(mesh);
  Solver3d solver(cut_by_sphere(domain), sphere_in_pipe<3>(symmetry_planes(revolution)));
  solver.run();
  double volume = 0.0;
  for (mesh::Index c = 0; c < mesh.n_cells(); ++c) volume += mesh.cell_measure(c);
  return {n,
          std::cbrt(volume / mesh.n_cells()),
          mesh.n_cells(),
          solver.space().layout().n_dofs(),
          relative_velocity_difference(solver, reference),
          copies(revolution) * solver.boundary_force(physics::embedded_interface)[2],
          copies(revolution) * solver.flow_rate("outlet"),
          sector ? relative_normal_velocity_on_cut_planes(solver) : 0.0,
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
}

/// Tolerances C (R / h)^-2 on the finest sector mesh, with C twice the constant of the measured
/// convergence (full sequence, n = 12, 16, 24): 3 x drag / drag_axisym - 1 = 4.8, 5.6, 5.9 n^-2;
/// 3 x Q / Q_axisym - 1 = -9.5, -11.0, -11.5 n^-2; |u . n| / |u| on the cut planes = 0.39, 0.41,
/// 0.45 n^-2.
constexpr double drag_constant = 12.0, flow_rate_constant = 24.0, normal_velocity_constant = 1.0;

}  // namespace

verify::Report stokes_sector_vs_axisym(Effort effort) {
  const bool full = effort == Effort::full;
  verify::Report report{"stokes-sector-vs-axisym",
                        "120-degree sector with weak symmetry planes (Eq. 3.8) against the axisymmetric solution: "
                        "pressure-driven Stokes flow in a pipe past an embedded sphere, velocity L2 at rate 2, drag "
                        "and flow rate x 3, u . n on the cut planes",
                        {},
                        {}};
  const auto reference_start = std::chrono::steady_clock::now();
  const AxisymmetricReference reference(full ? 128 : 48);
  const double reference_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - reference_start).count();
  const double reference_drag = reference.solver().boundary_force(physics::embedded_interface)[1];
  const double reference_flow_rate = reference.solver().flow_rate("outlet");
  report.notes.push_back(fmt::format(
      "R = {} mm, L = {} mm, sphere a = {} mm at mid-length, dp = {} Pa, Stokes, mu = {} Pa s; axisymmetric "
      "reference on {} x {} cells ({} unknowns, {:.1f} s): drag {:.6e} N, flow rate {:.6e} m^3/s; sector meshes of "
      "gmsh size R / n, rates in h = (|Omega_bg| / cells)^(1/3)",
      1e3 * radius, 1e3 * length, 1e3 * sphere_radius, pressure_drop, blood.viscosity, reference.cells_across(),
      int(std::lround(reference.cells_across() * length / radius)), reference.solver().space().layout().n_dofs(),
      reference_seconds, reference_drag, reference_flow_rate));
  report.notes.push_back(
      "   n    cells  unknowns  |u - u_axi|/|u_axi|  rate  3 drag/drag_axi - 1  rate  3 Q/Q_axi - 1  rate  "
      "|u.n|/|u| cut planes  rate  time [s]");
  const auto drag_error = [&](const PipeLevel& level) { return level.drag / reference_drag - 1.0; };
  const auto flow_rate_error = [&](const PipeLevel& level) { return level.flow_rate / reference_flow_rate - 1.0; };
  std::vector<PipeLevel> levels;
  for (const int n : full ? std::vector<int>{6, 8, 12, 16, 24} : std::vector<int>{6, 8, 12}) {
    levels.push_back(solve_pipe(n, Revolution::sector, reference));
    const PipeLevel& now = levels.back();
    const PipeLevel* before = levels.size() >= 2 ? &levels[levels.size() - 2] : nullptr;
    const auto rate = [&](auto error_of) {
      const double now_error = std::abs(error_of(now));
      const double before_error = before ? std::abs(error_of(*before)) : 0.0;
      return rate_column(before ? &before_error : nullptr, now_error, before ? before->h : 0.0, now.h);
    };
    report.notes.push_back(fmt::format(
        "{:4d}  {:7d}  {:8d}       {:.4e}     {}       {:+.3e}     {}    {:+.3e}  {}           {:.3e}    {}  {:7.2f}",
        now.cells_across, now.cells, now.unknowns, now.velocity_difference,
        rate([](const PipeLevel& level) { return level.velocity_difference; }), drag_error(now), rate(drag_error),
        flow_rate_error(now), rate(flow_rate_error), now.normal_velocity,
        rate([](const PipeLevel& level) { return level.normal_velocity; }), now.seconds));
  }
  const PipeLevel& coarse = levels[levels.size() - 2];
  const PipeLevel& fine = levels.back();
  // the whole pipe of one sector mesh size, without cut planes: the error that 3D P1 makes anyway;
  // the largest size of the sequence that costs seconds
  const int whole_pipe_cells_across = full ? 12 : 8;
  const PipeLevel& matching_sector = *std::ranges::find(levels, whole_pipe_cells_across, &PipeLevel::cells_across);
  const PipeLevel whole = solve_pipe(whole_pipe_cells_across, Revolution::whole, reference);
  report.notes.push_back(fmt::format(
      "whole pipe (no cut planes), n = {}: {} cells, {} unknowns, |u - u_axi|/|u_axi| = {:.4e}, drag {:+.3e}, "
      "Q {:+.3e}, {:.2f} s",
      whole.cells_across, whole.cells, whole.unknowns, whole.velocity_difference, drag_error(whole),
      flow_rate_error(whole), whole.seconds));

  report.quantities.push_back(
      {"velocity L2 rate of the sector against the axisymmetric solution (finest pair)",
       observed_rate(coarse.velocity_difference, fine.velocity_difference, coarse.h, fine.h), 2.0, 0.4,
       verify::Criterion::absolute, "", "P1 a priori estimate, O(h^2), h = (|Omega_bg| / cells)^(1/3)"});
  const double n_squared = double(fine.cells_across) * fine.cells_across;
  report.quantities.push_back({fmt::format("3 x drag on the sphere in the sector, n = {}", fine.cells_across),
                               fine.drag, reference_drag, drag_constant / n_squared, verify::Criterion::relative, "N",
                               fmt::format("axisymmetric drag, tolerance {} (R / h)^-2 from the measured convergence",
                                           drag_constant)});
  report.quantities.push_back({fmt::format("3 x flow rate through the sector, n = {}", fine.cells_across),
                               fine.flow_rate, reference_flow_rate, flow_rate_constant / n_squared,
                               verify::Criterion::relative, "m^3/s",
                               fmt::format("axisymmetric flow rate, tolerance {} (R / h)^-2 from the measured "
                                           "convergence",
                                           flow_rate_constant)});
  report.quantities.push_back({fmt::format("|u . n| / |u| (L2) on the cut planes, n = {}", fine.cells_across),
                               fine.normal_velocity, normal_velocity_constant / n_squared, 0.0,
                               verify::Criterion::upper_bound, "",
                               fmt::format("u . n = 0 (Eq. 3.8), bound {} (R / h)^-2 from the measured convergence",
                                           normal_velocity_constant)});
  report.quantities.push_back({fmt::format("sector / whole-pipe velocity L2 difference, n = {}", whole.cells_across),
                               matching_sector.velocity_difference / whole.velocity_difference, 1.2, 0.0,
                               verify::Criterion::upper_bound, "",
                               "the cut planes add no error of their own to that of 3D P1 (up to the scatter of "
                               "unstructured meshes)"});
  return report;
}

}  // namespace wmbp::verification
