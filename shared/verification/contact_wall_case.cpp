#include "verification/contact_wall_case.hpp"

#include "core/errors.hpp"
#include "mesh/structured_mesh.hpp"
#include "structure/contact.hpp"
#include "structure/elastic_structure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

namespace wmbp::verification {
namespace {

using std::numbers::pi;

constexpr double inner_radius = 5e-3, outer_radius = 15e-3;  // [m]
constexpr double thickness = 0.5e-3;                         // [m]
constexpr double stroke = 0.8e-3;                            // holder rise A [m]
constexpr double holder_frequency = 60.0;                    // [Hz]
constexpr double rise_time = 0.5 / holder_frequency;         // T_r: the up-stroke [s]
constexpr double inner_gap = 0.3e-3;      // vertical gap to the flange at the inner edge [m]
constexpr double flange_slope = 0.1;      // the flange rises by 1 mm over the 10 mm of the plate
constexpr double inferior_gap = 1e-3;     // [m]
constexpr double fluid_mesh_size = 1e-4;  // h near the flanges [m]

using Plate = structure::ElasticStructure<2, fem::Axisymmetric>;
using Contact = structure::ContactModel<2, fem::Axisymmetric>;

/// Z(t) = A (1 - cos(pi t / T_r)) / 2 up to T_r, then A: the up-stroke of phi(t) (thesis Eq. 3.4).
double holder_height(double t) { return t < rise_time ? 0.5 * stroke * (1.0 - std::cos(pi * t / rise_time)) : stroke; }

std::vector<std::shared_ptr<const structure::ContactWall<2>>> flanges() {
  // the cone z = z_v + r cot(alpha) through (r_in, t + inner_gap), the wall above it
  const double half_angle = 0.5 * pi - std::atan(flange_slope);
  const Point<2> vertex(0.0, thickness + inner_gap - flange_slope * inner_radius);
  return {std::make_shared<structure::ConeWall<2>>("superior flange", vertex, Vector<2>(0.0, 1.0), half_angle),
          std::make_shared<structure::PlaneWall<2>>("inferior flange", Point<2>(0.0, -inferior_gap), Vector<2>(0.0, -1.0))};
}

struct Run {
  double min_gap = 0.0;         ///< min over time of min Delta [m]
  double max_traction = 0.0;    ///< max over time of chi = gamma_c (eps_c - Delta) [Pa]
  double max_force = 0.0;       ///< max over time of the axial force on the plate [N]
  double max_area = 0.0;        ///< max over time of |Gamma^c| [m^2]
  double final_force = 0.0;     ///< axial force at the end [N]
  std::optional<NumericalFailure> failure;
};

Run run(const Plate& plate, const structure::ContactParameters& parameters, int steps) {
  const Contact contact(plate.dofs(), flanges(), parameters, {"top", "bottom", "left"});
  structure::BackwardScheme<2> scheme(plate.matrices(), plate.motion(), rise_time / steps, plate.at_rest(0.0));
  Run result;
  result.min_gap = contact.report(scheme.state().displacement).min_gap;
  try {
    for (int n = 0; n < 3 * steps / 2; ++n) {
      const auto report = structure::advance_with_contact(scheme, plate.matrices(), plate.motion(), contact);
      result.min_gap = std::min(result.min_gap, report.min_gap);
      result.max_traction = std::max(result.max_traction, parameters.stiffness() * report.layer_penetration);
      result.max_force = std::max(result.max_force, -report.force[1]);
      result.max_area = std::max(result.max_area, report.active_area);
      result.final_force = -report.force[1];
    }
  } catch (const NumericalFailure& failure) {
    result.failure = failure;
  }
  return result;
}

}  // namespace

verify::Report contact_wall(Effort effort) {
  verify::Report report{"contact-wall",
                        "relaxed penalty contact: a membrane plate driven against a conic flange in vacuum never "
                        "crosses it with contact, and stops with a NumericalFailure without",
                        {},
                        {}};
  const bool full = effort == Effort::full;
  const int cells_along = full ? 40 : 20, cells_across = full ? 4 : 2, steps = full ? 400 : 200;
  const auto mesh = mesh::structured_simplex_mesh<2>({inner_radius, 0.0}, {outer_radius, thickness},
                                                     {cells_along, cells_across});
  const Plate plate(mesh, structure::ElasticMaterial::membrane(),
                    {structure::translated<2>("right", [](double t) { return Vector<2>(0.0, holder_height(t)); })});
  report.notes.push_back(fmt::format(
      "axisymmetric annular plate r in [{}, {}] mm, t = {} mm, {} x {} cells P2 ({} dofs), membrane material; holder "
      "(outer edge) rises by {} mm in T_r = {:.3f} ms, then holds; first mode of the held plate f1 = {:.0f} Hz; {} "
      "backward steps of dt = T_r/{}; superior flange: cone {} mm above the inner edge, slope {}; inferior flange: "
      "plane {} mm below; h = {} mm",
      1e3 * inner_radius, 1e3 * outer_radius, 1e3 * thickness, cells_along, cells_across, plate.n_dofs(), 1e3 * stroke,
      1e3 * rise_time, plate.modes(1).frequency(0), 3 * steps / 2, steps, 1e3 * inner_gap, flange_slope,
      1e3 * inferior_gap, 1e3 * fluid_mesh_size));

  // Without contact the plate follows the holder almost rigidly (its first mode is far above
  // 60 Hz), so its inner edge reaches the flange when Z(t) = inner_gap.
  const Run without = run(plate, {.penalty = 0.0, .layer = 1e-4, .mesh_size = fluid_mesh_size}, steps);
  const double rigid_crossing = rise_time / pi * std::acos(1.0 - 2.0 * inner_gap / stroke);
  const std::string message = without.failure ? without.failure->what() : "";
  report.notes.push_back(without.failure ? fmt::format("without contact: NumericalFailure at t = {:.4f} ms (rigid plate "
                                                    "reaches the flange at {:.4f} ms): {}",
                                                    1e3 * without.failure->time(), 1e3 * rigid_crossing, message)
                                      : "without contact: no NumericalFailure");
  const bool names_place = message.find("superior flange") != std::string::npos &&
                           message.find("reference position") != std::string::npos &&
                           message.find("beyond the wall") != std::string::npos;
  report.quantities.push_back({"no contact: stopped by a NumericalFailure naming wall, place, depth",
                               without.failure && names_place ? 1.0 : 0.0, 1.0, 0.0, verify::Criterion::absolute, "",
                               "the plate crosses the flange (Delta < 0)"});
  report.quantities.push_back({"no contact: time of the crossing", without.failure ? without.failure->time() : 0.0,
                               rigid_crossing, 0.02, verify::Criterion::relative, "s",
                               "rigid plate: A (1 - cos(pi t / T_r)) / 2 = gap at the inner edge"});

  // The layer holds at most the traction gamma_c0 eps_c / h before the plate reaches the flange;
  // gamma_c0 = 5e3 Pa (5e4 dyne/cm^2) gives 2.5 and 5 kPa with the two thinner layers, below the
  // traction the plate needs there, so only the range read in Pa, [5e4, 5e5], and the pump's
  // default 5e6 (whose capacity a J-shape pump head needs, axisym/README.md) must hold.
  constexpr double weakest_asserted_penalty = 5e4;
  const std::vector<double> penalties = full ? std::vector{5e3, 5e4, 5e5, 5e6} : std::vector{5e4};
  const std::vector<double> layers = full ? std::vector{0.05e-3, 0.1e-3, 0.2e-3} : std::vector{0.1e-3};
  report.notes.push_back("gamma_c0 [Pa] | eps_c [mm] | layer capacity gamma_c0 eps_c / h [kPa] | min Delta [mm] | "
                         "max eps_c - Delta [mm] | max chi [kPa] | max force [N] | final force [N] | max active area [mm^2]");
  for (const double penalty : penalties)
    for (const double layer : layers) {
      const structure::ContactParameters parameters{.penalty = penalty, .layer = layer, .mesh_size = fluid_mesh_size};
      const Run contact = run(plate, parameters, steps);
      const std::string combination = fmt::format("{:.0e} | {:.2f} | {:.1f}", penalty, 1e3 * layer,
                                                  1e-3 * parameters.stiffness() * layer);
      report.notes.push_back(
          contact.failure ? fmt::format("{} | crossed: {}", combination, contact.failure->what())
                          : fmt::format("{} | {:.4f} | {:.4f} | {:.2f} | {:.4e} | {:.4e} | {:.3f}", combination,
                                        1e3 * contact.min_gap, 1e3 * (layer - contact.min_gap),
                                        1e-3 * contact.max_traction, contact.max_force, contact.final_force,
                                        1e6 * contact.max_area));
      if (penalty < weakest_asserted_penalty) continue;
      report.quantities.push_back(
          {fmt::format("gamma_c0 {:.0e} Pa, eps_c {} mm: -min Delta / eps_c (< 0: clear; 1: crossed)", penalty, 1e3 * layer),
           contact.failure ? 1.0 : -contact.min_gap / layer, 0.0, 0.0, verify::Criterion::upper_bound, "",
           "non-penetration Delta > 0 (thesis Eq. 3.11a)"});
    }
  if (full)
    report.notes.push_back("gamma_c0 = 5e3 Pa is reported, not asserted: its layer capacity is below the contact "
                           "traction of this plate unless eps_c = 0.2 mm");
  return report;
}

}  // namespace wmbp::verification
