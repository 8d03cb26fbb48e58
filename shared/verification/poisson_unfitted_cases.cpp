#include "verification/poisson_unfitted_cases.hpp"

#include "cut/fluid_domain.hpp"
#include "levelset/booleans.hpp"
#include "levelset/shapes.hpp"
#include "mesh/structured_mesh.hpp"
#include "verification/convergence.hpp"
#include "verification/fluid_error_norms.hpp"
#include "verification/unfitted_poisson.hpp"

#include <fmt/format.h>

#include <cmath>
#include <memory>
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
  double h;  ///< grid spacing [m]
  Index dofs;
  Index cut_cells;
  Index split_cells;
  fem::ErrorNorms errors;
};

template <fem::CoordinateSystem Coords>
LevelResult solve_level(const EmbeddedBallCase<Coords>& problem, int n) {
  constexpr int dim = Coords::dimension;
  std::array<int, dim> divisions;
  for (int k = 0; k < dim; ++k) divisions[k] = static_cast<int>(std::lround(n * problem.cells_per_n[k]));
  const auto mesh = mesh::structured_simplex_mesh<dim>(problem.lower, problem.upper, divisions);
  cut::FluidDomain<dim> domain(mesh);
  // the body is everything outside the ball
  domain.update(levelset::Complement<dim>(std::make_shared<levelset::Ball<dim>>(problem.center, problem.radius)));
  UnfittedPoisson<Coords> poisson(domain, {.nitsche = poisson_nitsche_penalty, .ghost = poisson_ghost_penalty});
  poisson.assemble({.source = problem.solution.source, .interface_value = problem.solution.u});
  const Eigen::VectorXd u_h = poisson.solve();
  cut::FluidQuadrature<dim> accurate(6);
  accurate.rebuild(domain);
  Index split = 0;
  for (Index c = 0; c < mesh.n_cells(); ++c) split += domain.component_count(c) >= 2 ? 1 : 0;
  return {(problem.upper[0] - problem.lower[0]) / divisions[0], domain.n_dofs() - Index(domain.hidden_dofs().size()),
          domain.n_cut_cells(), split,
          fluid_error_norms<Coords>(domain, accurate, u_h, problem.solution.u, problem.solution.grad_u)};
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

template <fem::CoordinateSystem Coords>
verify::Report convergence_report(const EmbeddedBallCase<Coords>& problem, Effort effort) {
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
  // -Δu = -(u_rr + u_r / r + u_zz); sin(2r) / r is taken as its limit 2 on the axis
  const auto sin_2r_over_r = [](double r) { return r > 1e-8 ? std::sin(2 * r) / r : 2.0; };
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
       [sin_2r_over_r](const Point<2>& x) {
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

}  // namespace wmbp::verification
