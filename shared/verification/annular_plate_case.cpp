#include "verification/annular_plate_case.hpp"

#include "mesh/structured_mesh.hpp"
#include "structure/elastic_structure.hpp"
#include "verification/annular_plate_reference.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <vector>

namespace wmbp::verification {
namespace {

constexpr double outer_radius = 10e-3;  // a [m]
constexpr double inner_radius = 5e-3;   // b [m]
constexpr double thickness = 0.1e-3;    // h [m]
constexpr int n_modes = 2;
const structure::ElasticMaterial material = structure::ElasticMaterial::membrane();

/// lambda^2 of a circular frequency omega [1/s].
double plate_eigenvalue(double omega) {
  const double flexural_rigidity =
      material.young() * std::pow(thickness, 3) / (12.0 * (1.0 - std::pow(material.poisson(), 2)));
  return omega * outer_radius * outer_radius * std::sqrt(material.density * thickness / flexural_rigidity);
}

struct Level {
  int cells_radial, cells_across, degree;
  mesh::Index dofs;
  std::array<double, n_modes> eigenvalues;  // lambda^2
  int iterations;
};

Level solve_level(int cells_radial, int cells_across, int degree) {
  const auto mesh = mesh::structured_simplex_mesh<2>({inner_radius, 0.0}, {outer_radius, thickness},
                                                     {cells_radial, cells_across});
  const structure::ElasticStructure<2, fem::Axisymmetric> plate(mesh, material, {structure::clamped<2>("right")},
                                                                degree);
  const auto modes = plate.modes(n_modes);
  Level level{cells_radial, cells_across, degree, plate.n_dofs(), {}, modes.iterations};
  for (int n = 0; n < n_modes; ++n) level.eigenvalues[n] = plate_eigenvalue(std::sqrt(modes.eigenvalues[n]));
  return level;
}

}  // namespace

verify::Report annular_plate_axisym(Effort effort) {
  verify::Report report{"annular-plate-axisym",
                        "axisymmetric bending modes of a thin annular plate (b/a = 0.5, a/h = 100, outer edge clamped, "
                        "inner free) as an axisymmetric solid, against the Kirchhoff characteristic equation",
                        {},
                        {}};
  const auto reference = annular_plate_eigenvalues(inner_radius / outer_radius, material.poisson(), PlateEdge::free,
                                                   PlateEdge::clamped, n_modes);
  report.notes.push_back(fmt::format("a = {} mm, b = {} mm, h = {} mm; membrane of thesis Table 4.3 (E = {:.1f} MPa, "
                                     "nu = {:.4f}); Kirchhoff lambda^2 = {:.4f}, {:.4f}",
                                     1e3 * outer_radius, 1e3 * inner_radius, 1e3 * thickness, 1e-6 * material.young(),
                                     material.poisson(), reference[0], reference[1]));
  report.notes.push_back(" cells    P   dofs   lambda1^2   lambda2^2    err 1      err 2    iter");
  const std::vector<std::array<int, 3>> runs =
      effort == Effort::full ? std::vector<std::array<int, 3>>{{50, 1, 2}, {100, 2, 2}, {200, 4, 2}, {200, 4, 1}}
                             : std::vector<std::array<int, 3>>{{100, 2, 2}};
  std::vector<Level> levels;
  for (const auto& [radial, across, degree] : runs) {
    levels.push_back(solve_level(radial, across, degree));
    const Level& level = levels.back();
    report.notes.push_back(fmt::format("{:3d}x{:<2d}  P{}  {:6d}  {:10.4f}  {:10.4f}  {:+.2e}  {:+.2e}  {:3d}", radial,
                                       across, degree, level.dofs, level.eigenvalues[0], level.eigenvalues[1],
                                       level.eigenvalues[0] / reference[0] - 1.0,
                                       level.eigenvalues[1] / reference[1] - 1.0, level.iterations));
  }
  const Level& checked = levels[effort == Effort::full ? 1 : 0];
  for (int n = 0; n < n_modes; ++n)
    report.quantities.push_back({fmt::format("axisymmetric mode {} lambda^2 (P2, 100 x 2 cells)", n + 1),
                                 checked.eigenvalues[n], reference[n], 0.02, verify::Criterion::relative, "",
                                 "Kirchhoff plate, J0/Y0/I0/K0 characteristic equation (Leissa 1969)"});
  return report;
}

}  // namespace wmbp::verification
