// One operating point of the flat design (f = 120 Hz, stroke 1.06 mm, H = 50 mmHg, P_out = 120 mmHg,
// the thesis's screening numerics: 42 steps per period, BDF1 / backward Euler, semi-implicit
// convection, the midpoint geometry; one ramp period) in the axisymmetric model and in the
// 120-degree sector (issue 7, benchmark and cross-check): per run the wall time, the peak memory
// of the process so far, the shares of cutting / flow assembly / coupling / solve, GMRES
// iterations per step (sector), and the whole pump's metrics: the mean outflow of every period,
// the volume balance of the last one and the amplitudes of the membrane sensors over it; then the
// sector's speed ratio to the axisymmetric run and its flow-rate difference.
// Prints figures; asserts nothing. Arguments: periods (3), the sector's mesh refinement (1: the
// default sector mesh), the axisymmetric mesh refinement (1).
// Sample run: build/tests/benchmarks/benchmark_sector_vs_axisym 3 1.0 1.0
#include "axisym/axisymmetric_pump.hpp"
#include "axisym/pump_meshes.hpp"
#include "core/units.hpp"
#include "sector3d/sector_pump.hpp"

#include <fmt/format.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdlib>
#include <string>

namespace {

using namespace wmbp;

const std::filesystem::path designs = std::filesystem::path(WMBP_SOURCE_DIR) / "data/designs";

double peak_memory_gb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1048576.0;  // kB
}

struct RunFigures {
  double wall_s = 0.0, last_period_q_l_min = 0.0;
};

template <class Scene>
RunFigures run(const std::string& label, Scene& scene, const axisym::PumpCase& settings) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<pump::PumpSample> samples{scene.sample()};
  pump::MembraneEnvelope sensors(3);
  double cutting = 0.0, assembly = 0.0, coupling = 0.0, solve = 0.0;
  long gmres = 0;
  int most_gmres = 0;
  const int steps = settings.numerics.steps_per_period * settings.numerics.periods;
  for (int n = 1; n <= steps; ++n) {
    if (n == steps - settings.numerics.steps_per_period + 1) sensors.start();
    const fsi::FsiStepDiagnostics& d = scene.step();
    cutting += d.flow.timings.cutting;
    assembly += d.flow.timings.assembly;
    coupling += d.timings.coupling;
    solve += d.timings.solve;
    gmres += d.gmres_iterations;
    most_gmres = std::max(most_gmres, d.gmres_iterations);
    samples.push_back(scene.sample());
    const auto& s = samples.back().sensor_displacement_m;
    sensors.record(std::vector<double>(s.begin(), s.end()));
    if (n % settings.numerics.steps_per_period == 0)
      fmt::print("{}: period {} done, {:.0f} s, {} unknowns\n", label, n / settings.numerics.steps_per_period,
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), d.n_unknowns);
    std::fflush(stdout);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double period = settings.operating_point.period_s();
  const pump::PeriodBalance balance = pump::last_period_balance(samples, period);
  std::string per_period;
  for (const double q : pump::mean_outlet_flow_per_period(samples, period))
    per_period += fmt::format(" {:.3f}", q / units::l_per_min);
  fmt::print("{}: {} steps in {:.0f} s ({:.2f} s per step; cutting {:.0f} %, flow assembly {:.0f} %, coupling {:.0f} %, "
             "solve {:.0f} %), peak memory so far {:.2f} GB, GMRES iterations per step {:.1f} (max {})\n",
             label, steps, wall, wall / steps, 100 * cutting / wall, 100 * assembly / wall, 100 * coupling / wall,
             100 * solve / wall, peak_memory_gb(), double(gmres) / steps, most_gmres);
  fmt::print("{}: Q per period [l/min]{}; last period Q = {:.3f} l/min, volume imbalance {:.2e} of V_out; amplitudes "
             "[mm] leading edge {:.3f}, midpoint {:.3f}, trailing edge {:.3f}\n",
             label, per_period, balance.mean_outlet_flow_m3_s / units::l_per_min,
             std::abs(balance.imbalance_m3()) / std::abs(balance.outlet_volume_m3),
             0.5e3 * (sensors.upper()[0] - sensors.lower()[0]), 0.5e3 * (sensors.upper()[1] - sensors.lower()[1]),
             0.5e3 * (sensors.upper()[2] - sensors.lower()[2]));
  return {wall, balance.mean_outlet_flow_m3_s / units::l_per_min};
}

}  // namespace

int main(int argc, char** argv) {
  const int periods = argc > 1 ? std::atoi(argv[1]) : 3;
  const double sector_refinement = argc > 2 ? std::atof(argv[2]) : 1.0;
  const double axisym_refinement = argc > 3 ? std::atof(argv[3]) : 1.0;
  const pump::CrossSection section = pump::cross_section(pump::load_design(designs / "flat.yaml"));
  axisym::PumpCase settings;
  settings.operating_point = {.head_Pa = 50.0 * units::mmHg, .frequency_Hz = 120.0, .stroke_m = 1.06e-3,
                              .outlet_pressure_Pa = 120.0 * units::mmHg};
  settings.membrane = structure::ElasticMaterial::membrane();
  settings.numerics.periods = periods;
  settings.numerics.ramp_periods = 1.0;
  settings.fields_every_steps = 0;

  const auto background2 = axisym::background_mesh(section, {.refinement = axisym_refinement});
  const auto membrane2 = axisym::membrane_mesh(section, {.refinement = axisym_refinement});
  fmt::print("axisym: background {} vertices, membrane {} cells (refinement {})\n", background2.n_vertices(),
             membrane2.n_cells(), axisym_refinement);
  axisym::AxisymmetricPump axisymmetric(section, background2, membrane2, settings);
  const RunFigures a = run("axisym", axisymmetric, settings);

  const auto background3 = sector3d::revolved_background_mesh(section, sector3d::sector_angle, {.refinement = sector_refinement});
  const auto membrane3 = sector3d::revolved_membrane_mesh(section, sector3d::sector_angle);
  fmt::print("sector: background {} vertices / {} tetrahedra (refinement {}), membrane {} tetrahedra\n",
             background3.n_vertices(), background3.n_cells(), sector_refinement, membrane3.n_cells());
  sector3d::SectorPump sector(section, background3, membrane3, settings);
  const RunFigures s = run("sector", sector, settings);

  fmt::print("sector / axisym: wall time {:.1f}, last-period Q {:+.1f} % ({:.3f} vs {:.3f} l/min)\n", s.wall_s / a.wall_s,
             100 * (s.last_period_q_l_min / a.last_period_q_l_min - 1), s.last_period_q_l_min, a.last_period_q_l_min);
  return 0;
}
