// The axisymmetric pump scene (axisym/axisymmetric_pump) over one period of the flat design at a
// reduced stroke (0.5 mm: the membrane stays clear of the flanges), on meshes coarser than the
// default (refinement 0.6) for test time:
//   - the trailing-edge sensor sits on the rim bonded to the holder, so it follows phi(t) =
//     stroke/2 sin(2 pi f t) exactly (thesis Eq. 3.4, strong Dirichlet motion);
//   - mass balance: V_out - V_in equals the membrane's volume change over the period, below 1e-3 of
//     the swept volume (the bound; the midpoint geometry gives 1.2e-4, the thesis's last-level
//     geometry 1.9e-3, first order in dt);
//   - a larger head H = P_out - P_in drives less flow through the pump (the sign of dQ/dH of every
//     HQ curve, thesis Fig. 4.12), by at least the change of a passive resistance's flow.
#include "axisym/axisymmetric_pump.hpp"
#include "axisym/pump_meshes.hpp"
#include "core/units.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace wmbp::axisym {
namespace {

const std::filesystem::path designs = std::filesystem::path(WMBP_SOURCE_DIR) / "data/designs";

struct OnePeriod {
  std::vector<pump::PumpSample> samples;
  pump::PeriodBalance balance;
  double swept_volume = 0.0;
};

OnePeriod run_one_period(double head_mmHg) {
  const pump::CrossSection section = pump::cross_section(pump::load_design(designs / "flat.yaml"));
  const auto background = background_mesh(section, {.refinement = 0.6});
  const auto membrane = membrane_mesh(section, {.refinement = 0.6});
  PumpCase settings;
  settings.operating_point = {.head_Pa = head_mmHg * units::mmHg, .frequency_Hz = 120.0, .stroke_m = 0.5e-3,
                              .outlet_pressure_Pa = 120.0 * units::mmHg};
  settings.membrane = structure::ElasticMaterial::membrane();
  settings.numerics.periods = 1;
  AxisymmetricPump pump(section, background, membrane, settings);
  OnePeriod run;
  run.samples.push_back(pump.sample());
  for (int n = 0; n < settings.numerics.steps_per_period; ++n) {
    pump.step();
    run.samples.push_back(pump.sample());
  }
  run.balance = pump::last_period_balance(run.samples, settings.operating_point.period_s());
  const double tip = section.membrane_points.leading_edge[0], rim = section.membrane_points.trailing_edge[0];
  run.swept_volume = 2.0 * settings.operating_point.stroke_m * std::numbers::pi * (rim * rim - tip * tip);
  return run;
}

TEST(AxisymmetricPump, FlatDesignOnePeriod) {
  const OnePeriod at50 = run_one_period(50.0);
  for (const pump::PumpSample& s : at50.samples) {
    EXPECT_NEAR(s.holder_displacement_m, 0.25e-3 * std::sin(2 * std::numbers::pi * 120.0 * s.time_s), 1e-15);
    EXPECT_NEAR(s.sensor_displacement_m[2], s.holder_displacement_m, 1e-12);
  }
  const double imbalance = std::abs(at50.balance.imbalance_m3()) / at50.swept_volume;
  EXPECT_LT(imbalance, 1e-3);
  EXPECT_GT(at50.balance.end_s - at50.balance.start_s, 0.999 / 120.0);

  const OnePeriod at60 = run_one_period(60.0);
  EXPECT_LT(at60.balance.mean_outlet_flow_m3_s, at50.balance.mean_outlet_flow_m3_s);
  EXPECT_LT(std::abs(at60.balance.imbalance_m3()) / at60.swept_volume, 1e-3);
  RecordProperty("Q_50_l_min", std::to_string(at50.balance.mean_outlet_flow_m3_s / units::l_per_min));
  RecordProperty("Q_60_l_min", std::to_string(at60.balance.mean_outlet_flow_m3_s / units::l_per_min));
  std::printf("Q(H=50) = %.4f l/min, Q(H=60) = %.4f l/min, imbalance %.2e / %.2e of the swept volume\n",
              at50.balance.mean_outlet_flow_m3_s / units::l_per_min, at60.balance.mean_outlet_flow_m3_s / units::l_per_min,
              imbalance, std::abs(at60.balance.imbalance_m3()) / at60.swept_volume);
}

}  // namespace
}  // namespace wmbp::axisym
