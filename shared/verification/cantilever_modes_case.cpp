#include "verification/cantilever_modes_case.hpp"

#include "mesh/structured_mesh.hpp"
#include "structure/elastic_structure.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <numbers>
#include <vector>

namespace wmbp::verification {
namespace {

constexpr double length = 20e-3;     // L [m]
constexpr double thickness = 0.2e-3; // t [m]
constexpr std::array<double, 3> beta_L = {1.8751040687, 4.6940911330, 7.8547574382};
const structure::ElasticMaterial material = structure::ElasticMaterial::membrane();

std::array<double, 3> euler_bernoulli_frequencies() {
  const double plane_strain_modulus = material.young() / (1.0 - std::pow(material.poisson(), 2));
  const double radius_of_gyration_squared = thickness * thickness / 12.0;
  std::array<double, 3> frequencies;
  for (int n = 0; n < 3; ++n)
    frequencies[n] = beta_L[n] * beta_L[n] / (2.0 * std::numbers::pi * length * length) *
                     std::sqrt(plane_strain_modulus * radius_of_gyration_squared / material.density);
  return frequencies;
}

struct Level {
  int cells_along, cells_across, degree;
  mesh::Index dofs;
  std::array<double, 3> frequencies;
  double worst_residual;
  int iterations;
};

Level solve_level(int cells_along, int cells_across, int degree) {
  const auto mesh = mesh::structured_simplex_mesh<2>({0.0, 0.0}, {length, thickness}, {cells_along, cells_across});
  const structure::ElasticStructure<2, fem::Cartesian<2>> beam(mesh, material, {structure::clamped<2>("left")}, degree);
  const auto modes = beam.modes(3);
  Level level{cells_along, cells_across, degree, beam.n_dofs(), {}, 0.0, modes.iterations};
  for (int n = 0; n < 3; ++n) {
    level.frequencies[n] = modes.frequency(n);
    level.worst_residual = std::max(level.worst_residual, modes.residuals[n]);
  }
  return level;
}

}  // namespace

verify::Report cantilever_modes(Effort effort) {
  verify::Report report{"cantilever-modes",
                        "first three bending frequencies of a thin plane-strain cantilever (L/t = 100, nu = 0.49) "
                        "against Euler-Bernoulli; P2 passes, P1 locks",
                        {},
                        {}};
  const auto reference = euler_bernoulli_frequencies();
  report.notes.push_back(fmt::format("L = {} mm, t = {} mm, membrane of thesis Table 4.3: E = {:.1f} MPa, nu = {:.4f}, "
                                     "rho = {} kg/m^3; plane strain, clamped at x = 0; subspace iteration",
                                     1e3 * length, 1e3 * thickness, 1e-6 * material.young(), material.poisson(),
                                     material.density));
  report.notes.push_back(fmt::format("Euler-Bernoulli (E' = E/(1-nu^2)): f = {:.3f}, {:.3f}, {:.3f} Hz", reference[0],
                                     reference[1], reference[2]));
  report.notes.push_back(" cells    P   dofs     f1 [Hz]    f2 [Hz]    f3 [Hz]    err f1     err f2     err f3   "
                         "iter  residual");
  const std::vector<std::array<int, 3>> runs =
      effort == Effort::full
          ? std::vector<std::array<int, 3>>{{50, 1, 2}, {100, 2, 2}, {200, 4, 2}, {100, 2, 1}, {200, 4, 1}, {400, 8, 1}}
          : std::vector<std::array<int, 3>>{{100, 2, 2}, {100, 2, 1}};
  std::vector<Level> levels;
  for (const auto& [along, across, degree] : runs) {
    levels.push_back(solve_level(along, across, degree));
    const Level& level = levels.back();
    std::array<double, 3> error;
    for (int n = 0; n < 3; ++n) error[n] = level.frequencies[n] / reference[n] - 1.0;
    report.notes.push_back(fmt::format("{:3d}x{:<2d}  P{}  {:6d}  {:9.3f}  {:9.3f}  {:9.3f}  {:+.2e}  {:+.2e}  {:+.2e}  "
                                       "{:3d}  {:.1e}",
                                       along, across, degree, level.dofs, level.frequencies[0], level.frequencies[1],
                                       level.frequencies[2], error[0], error[1], error[2], level.iterations,
                                       level.worst_residual));
  }
  const Level& p2 = levels[effort == Effort::full ? 1 : 0];
  const Level& p1 = levels[effort == Effort::full ? 3 : 1];
  for (int n = 0; n < 3; ++n)
    report.quantities.push_back({fmt::format("bending frequency f{} (P2, 100 x 2 cells)", n + 1), p2.frequencies[n],
                                 reference[n], 0.01, verify::Criterion::relative, "Hz",
                                 fmt::format("Euler-Bernoulli, beta_{} L = {}", n + 1, beta_L[n])});
  report.notes.push_back(fmt::format("P1 on the same 100 x 2 mesh locks: f1..f3 errors {:+.1f} %, {:+.1f} %, {:+.1f} % "
                                     "(reported, not a pass criterion)",
                                     100.0 * (p1.frequencies[0] / reference[0] - 1.0),
                                     100.0 * (p1.frequencies[1] / reference[1] - 1.0),
                                     100.0 * (p1.frequencies[2] / reference[2] - 1.0)));
  return report;
}

}  // namespace wmbp::verification
