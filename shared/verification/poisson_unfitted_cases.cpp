#include "verification/poisson_unfitted_cases.hpp"

#include "cut/fluid_domain.hpp"
#include "levelset/booleans.hpp"
#include "levelset/shapes.hpp"
#include "mesh/gmsh_mesh.hpp"
#include "mesh/structured_mesh.hpp"
#include "verification/convergence.hpp"
#include "verification/fluid_error_norms.hpp"
#include "verification/unfitted_poisson.hpp"

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

namespace wmbp::verification {
namespace {

template <int dim>
struct ManufacturedSolution {
  fem::ScalarField<dim> u;
  fem::GradientField<dim> grad_u;
  fem::ScalarField<dim> source;  ///< -div grad u in the coordinates of the case
};

/// The fluid inside a ball that the structured mesh of a box does not fit.
template <fem::CoordinateSystem Coords>
struct EmbeddedBallCase {
  static constexpr int dim = Coords::dimension;
  std::string name;
  std::string description;
  Point<dim> lower, upper;
  /// Cells along each axis per unit of the refinement parameter n.
  Vector<dim> cells_per_n;
  Point<dim> center;
  double radius;
  ManufacturedSolution<dim> solution;
  std::vector<int> quick_levels;
  std::vector<int> full_levels;
};

struct LevelResult {
  double h;  ///< grid spacing, or the mean cell size of an unstructured mesh [m]
  Index dofs;
  Index cut_cells;
  Index split_cells;
  fem::ErrorNorms errors;
};

/// The fluid of `mesh` outside `body`, with the exact solution as Dirichlet data on Σ_h and on the
/// boundary parts tagged `dirichlet_tags` (the rest natural): its errors over Ω_h, with h [m] for
/// the table.
template <fem::CoordinateSystem Coords>
LevelResult solve_on(const mesh::SimplexMesh<Coords::dimension>& mesh, double h,
                     const levelset::LevelSet<Coords::dimension>& body, const std::vector<int>& dirichlet_tags,
                     const ManufacturedSolution<Coords::dimension>& solution) {
  constexpr int dim = Coords::dimension;
  cut::FluidDomain<dim> domain(mesh);
  domain.update(body);
  UnfittedPoisson<Coords> poisson(domain, {.nitsche = poisson_nitsche_penalty, .ghost = poisson_ghost_penalty});
  poisson.assemble({.source = solution.source,
                    .interface_value = solution.u,
                    .dirichlet_tags = dirichlet_tags,
                    .boundary_value = solution.u});
  const Eigen::VectorXd u_h = poisson.solve();
  cut::FluidQuadrature<dim> accurate(6);
  accurate.rebuild(domain);
  Index split = 0;
  for (Index c = 0; c < mesh.n_cells(); ++c) split += domain.component_count(c) >= 2 ? 1 : 0;
  return {h, domain.n_dofs() - Index(domain.hidden_dofs().size()), domain.n_cut_cells(), split,
          fluid_error_norms<Coords>(domain, accurate, u_h, solution.u, solution.grad_u)};
}

template <fem::CoordinateSystem Coords>
LevelResult solve_level(const EmbeddedBallCase<Coords>& problem, int n) {
  constexpr int dim = Coords::dimension;
  std::array<int, dim> divisions;
  for (int k = 0; k < dim; ++k) divisions[k] = static_cast<int>(std::lround(n * problem.cells_per_n[k]));
  const auto mesh = mesh::structured_simplex_mesh<dim>(problem.lower, problem.upper, divisions);
  // the body is everything outside the ball
  const levelset::Complement<dim> body(std::make_shared<levelset::Ball<dim>>(problem.center, problem.radius));
  return solve_on<Coords>(mesh, (problem.upper[0] - problem.lower[0]) / divisions[0], body, {}, problem.solution);
}

/// The scene of poisson-unfitted-sector: the sector 0 <= θ <= angle, r <= radius, z0 <= z <= z1
/// of a cylinder, the body a ball centred on the plane θ = 0, so that the interface meets that
/// symmetry plane (and stays clear of the other boundaries).
namespace sector {
constexpr double radius = 1.0, z0 = -0.5, z1 = 0.5;  // [m]
constexpr double angle = 2.0 * std::numbers::pi / 3.0;  // [rad]
const Point<3> ball_center(0.55, 0.0, 0.03);             // [m]
constexpr double ball_radius = 0.3;                      // [m]
}  // namespace sector

struct SectorCase {
  std::string name;
  std::string description;
  ManufacturedSolution<3> solution;
  /// R / h of the gmsh meshes.
  std::vector<int> quick_levels;
  std::vector<int> full_levels;
};

/// The sector by gmsh's built-in kernel, its base (bounded by the arc of radius R about the axis)
/// extruded along z, meshed into unstructured tetrahedra of size h; the two planes tagged "symmetry".
std::string sector_geometry(double h) {
  return fmt::format(R"(
Point(1) = {{0, 0, {z0}, {h}}}; Point(2) = {{{r}, 0, {z0}, {h}}}; Point(3) = {{{x3:.17g}, {y3:.17g}, {z0}, {h}}};
Line(1) = {{1, 2}}; Circle(2) = {{2, 1, 3}}; Line(3) = {{3, 1}};
Curve Loop(1) = {{1, 2, 3}}; Plane Surface(1) = {{1}};
out[] = Extrude {{0, 0, {height}}} {{ Surface{{1}}; }};
Physical Surface("bottom") = {{1}}; Physical Surface("top") = {{out[0]}}; Physical Surface("wall") = {{out[3]}};
Physical Surface("symmetry") = {{out[2], out[4]}}; Physical Volume("fluid") = {{out[1]}};
)",
                     fmt::arg("h", h), fmt::arg("r", sector::radius), fmt::arg("z0", sector::z0),
                     fmt::arg("x3", sector::radius * std::cos(sector::angle)),
                     fmt::arg("y3", sector::radius * std::sin(sector::angle)),
                     fmt::arg("height", sector::z1 - sector::z0));
}

/// (|Ω| / cells)^(1/3): the size that the error of an unstructured mesh scales with [m].
double mean_cell_size(const mesh::SimplexMesh<3>& mesh) {
  double volume = 0.0;
  for (Index c = 0; c < mesh.n_cells(); ++c) volume += mesh.cell_measure(c);
  return std::cbrt(volume / double(mesh.n_cells()));
}

LevelResult solve_level(const SectorCase& problem, int n) {
  const auto mesh = mesh::mesh_from_geo<3>(sector_geometry(sector::radius / n));
  const mesh::TagNames& parts = mesh.facet_tag_names();
  // the symmetry planes are left out: ∂u/∂n = 0 is natural
  return solve_on<fem::Cartesian<3>>(mesh, mean_cell_size(mesh),
                                     levelset::Ball<3>(sector::ball_center, sector::ball_radius),
                                     {parts.id("wall"), parts.id("bottom"), parts.id("top")}, problem.solution);
}

/// One line of the convergence table; rates against the previous level, if any.
std::string table_row(const LevelResult& now, const LevelResult* before) {
  const double coarse_h = before ? before->h : 0.0;
  return fmt::format("{:8.5f} {:8d} {:5d} {:6d}  {:12.4e}  {}  {:12.4e}  {}", now.h, now.dofs, now.cut_cells,
                     now.split_cells, now.errors.l2,
                     rate_column(before ? &before->errors.l2 : nullptr, now.errors.l2, coarse_h, now.h),
                     now.errors.h1_seminorm,
                     rate_column(before ? &before->errors.h1_seminorm : nullptr, now.errors.h1_seminorm, coarse_h, now.h));
}

template <class Problem>
verify::Report convergence_report(const Problem& problem, Effort effort) {
  verify::Report report{problem.name, problem.description, {}, {}};
  report.notes.push_back(fmt::format("penalties: Nitsche gamma = {}, ghost gamma_g = {}; P1, XFEM dofs",
                                     poisson_nitsche_penalty, poisson_ghost_penalty));
  report.notes.push_back("       h     dofs   cut  split      L2 error    rate      H1 error    rate");
  std::vector<LevelResult> levels;
  for (const int n : effort == Effort::full ? problem.full_levels : problem.quick_levels) {
    levels.push_back(solve_level(problem, n));
    report.notes.push_back(table_row(levels.back(), levels.size() >= 2 ? &levels[levels.size() - 2] : nullptr));
  }
  const LevelResult& coarse = levels[levels.size() - 2];
  const LevelResult& fine = levels.back();
  report.quantities.push_back({"L2 rate (finest pair)", observed_rate(coarse.errors.l2, fine.errors.l2, coarse.h, fine.h), 2.0,
                               0.15, verify::Criterion::absolute, "", "P1 a priori estimate, O(h^2)"});
  report.quantities.push_back({"H1 rate (finest pair)",
                               observed_rate(coarse.errors.h1_seminorm, fine.errors.h1_seminorm, coarse.h, fine.h), 1.0, 0.15,
                               verify::Criterion::absolute, "", "P1 a priori estimate, O(h)"});
  return report;
}

/// sin(2r) / r, its limit 2 on the axis.
double sin_2r_over_r(double r) { return r > 1e-8 ? std::sin(2 * r) / r : 2.0; }

}  // namespace

verify::Report poisson_unfitted_2d(Effort effort) {
  EmbeddedBallCase<fem::Cartesian<2>> problem{
      "poisson-unfitted-2d",
      "unfitted Poisson (Nitsche + ghost penalty, XFEM P1) inside a circle not fitted by the mesh, against "
      "u = sin(2x + 0.5) cos(1.5y - 0.2)",
      Point<2>(-1.0, -1.0),
      Point<2>(1.0, 1.0),
      Vector<2>(1.0, 1.0),
      Point<2>(0.05, 0.02),
      0.77,
      {[](const Point<2>& x) { return std::sin(2 * x[0] + 0.5) * std::cos(1.5 * x[1] - 0.2); },
       [](const Point<2>& x) {
         return Vector<2>(2 * std::cos(2 * x[0] + 0.5) * std::cos(1.5 * x[1] - 0.2),
                          -1.5 * std::sin(2 * x[0] + 0.5) * std::sin(1.5 * x[1] - 0.2));
       },
       [](const Point<2>& x) { return 6.25 * std::sin(2 * x[0] + 0.5) * std::cos(1.5 * x[1] - 0.2); }},
      {8, 16, 32},
      {8, 16, 32, 64, 128, 256}};
  return convergence_report(problem, effort);
}

verify::Report poisson_unfitted_axisym(Effort effort) {
  // -Δu = -(u_rr + u_r / r + u_zz)
  EmbeddedBallCase<fem::Axisymmetric> problem{
      "poisson-unfitted-axisym",
      "unfitted axisymmetric Poisson (weight 2 pi r, axis natural) inside a sphere centred on the axis, not fitted "
      "by the mesh, against u = cos(2r) sin(1.5z + 0.3)",
      Point<2>(0.0, -1.0),
      Point<2>(1.0, 1.0),
      Vector<2>(0.5, 1.0),
      Point<2>(0.0, 0.03),
      0.77,
      {[](const Point<2>& x) { return std::cos(2 * x[0]) * std::sin(1.5 * x[1] + 0.3); },
       [](const Point<2>& x) {
         return Vector<2>(-2 * std::sin(2 * x[0]) * std::sin(1.5 * x[1] + 0.3),
                          1.5 * std::cos(2 * x[0]) * std::cos(1.5 * x[1] + 0.3));
       },
       [](const Point<2>& x) {
         return (6.25 * std::cos(2 * x[0]) + 2 * sin_2r_over_r(x[0])) * std::sin(1.5 * x[1] + 0.3);
       }},
      {8, 16, 32},
      {8, 16, 32, 64, 128, 256}};
  return convergence_report(problem, effort);
}

verify::Report poisson_unfitted_3d(Effort effort) {
  EmbeddedBallCase<fem::Cartesian<3>> problem{
      "poisson-unfitted-3d",
      "unfitted Poisson (Nitsche + ghost penalty, XFEM P1) inside a sphere not fitted by the mesh, against "
      "u = sin(2x + 0.5) cos(1.5y - 0.2) exp(z / 2)",
      Point<3>(-1.0, -1.0, -1.0),
      Point<3>(1.0, 1.0, 1.0),
      Vector<3>(1.0, 1.0, 1.0),
      Point<3>(0.05, 0.02, -0.03),
      0.77,
      {[](const Point<3>& x) { return std::sin(2 * x[0] + 0.5) * std::cos(1.5 * x[1] - 0.2) * std::exp(0.5 * x[2]); },
       [](const Point<3>& x) {
         const double e = std::exp(0.5 * x[2]);
         return Vector<3>(2 * std::cos(2 * x[0] + 0.5) * std::cos(1.5 * x[1] - 0.2) * e,
                          -1.5 * std::sin(2 * x[0] + 0.5) * std::sin(1.5 * x[1] - 0.2) * e,
                          0.5 * std::sin(2 * x[0] + 0.5) * std::cos(1.5 * x[1] - 0.2) * e);
       },
       [](const Point<3>& x) {
         return 6.0 * std::sin(2 * x[0] + 0.5) * std::cos(1.5 * x[1] - 0.2) * std::exp(0.5 * x[2]);
       }},
      {12, 24},
      {6, 12, 24, 48}};
  return convergence_report(problem, effort);
}

verify::Report poisson_unfitted_sector(Effort effort) {
  // u = g(r, z) + r^3 cos(3θ) e^(z/2): cos(3θ) has ∂_θ = 0 on θ = 0 and θ = 2π/3, so ∂u/∂n = 0 on
  // both planes; r^3 cos(3θ) = x^3 - 3xy^2 is harmonic in (x, y), and g = cos(2r) sin(1.5z + 0.3)
  // is smooth on the axis (even in r), -Δg = (6.25 cos(2r) + 2 sin(2r) / r) sin(1.5z + 0.3)
  const auto cubic = [](const Point<3>& x) { return x[0] * x[0] * x[0] - 3 * x[0] * x[1] * x[1]; };
  SectorCase problem{
      "poisson-unfitted-sector",
      "unfitted Poisson (Nitsche + ghost penalty, XFEM P1) in a 120-degree sector of a cylinder (gmsh tetrahedra, "
      "natural symmetry planes) less a sphere across the plane theta = 0, against "
      "u = cos(2r) sin(1.5z + 0.3) + (x^3 - 3xy^2) exp(z / 2)",
      {[cubic](const Point<3>& x) {
         return std::cos(2 * std::hypot(x[0], x[1])) * std::sin(1.5 * x[2] + 0.3) + cubic(x) * std::exp(0.5 * x[2]);
       },
       [cubic](const Point<3>& x) {
         const double r = std::hypot(x[0], x[1]), e = std::exp(0.5 * x[2]);
         const double radial = -2 * sin_2r_over_r(r) * std::sin(1.5 * x[2] + 0.3);  // (∂g/∂r) / r
         return Vector<3>(radial * x[0] + 3 * (x[0] * x[0] - x[1] * x[1]) * e, radial * x[1] - 6 * x[0] * x[1] * e,
                          1.5 * std::cos(2 * r) * std::cos(1.5 * x[2] + 0.3) + 0.5 * cubic(x) * e);
       },
       [cubic](const Point<3>& x) {
         const double r = std::hypot(x[0], x[1]);
         return (6.25 * std::cos(2 * r) + 2 * sin_2r_over_r(r)) * std::sin(1.5 * x[2] + 0.3) -
                0.25 * cubic(x) * std::exp(0.5 * x[2]);
       }},
      {12, 24},
      {6, 8, 12, 16, 24, 32, 48}};
  verify::Report report = convergence_report(problem, effort);
  report.notes.push_back("h: mean cell size (|Omega| / cells)^(1/3); wall, bottom and top by Nitsche, the planes "
                         "theta = 0, 2 pi / 3 natural");
  return report;
}

}  // namespace wmbp::verification
