// The README's main job as a verification case (ctest label `verification`, about 20 min on 2 cores):
// the calibrated flat design's H-Q sweep at the in-vitro operating point (120 Hz, 1.06 mm; default
// mesh, Newmark + BDF2 with implicit convection, 84 steps per period, 10 periods),
// `wmbp sweep data/cases/pump/flat-default.yaml --vary operating_point.H_mmHg=50,55,60`:
//   - issue 6 acceptance: Q > 0 at H = 50 mmHg and Q decreasing in H; the volume balance
//     |V_out - V_in - dV_s| below 1e-3 of the swept volume at every point;
//   - the calibration against the in-vitro points (data/validation/flat-hq-invitro.yaml, thesis
//     Table 4.5) as axisym/README.md states it: within the 15 % at H = 50 and 55.
// The settled flow is not periodic (H = 50: ±19 % from period to period, axisym/README.md), so the Q
// of the last period, which the issue names, is one sample of it and is printed only; what is
// checked is the mean of the later periods (6-10), with its standard error SE: Q > 0 and falling
// in H, and |mean - measured| <= 15 % of measured + 2 SE (consistent with the 15 % at two
// standard errors).
#include "../cli/cli_harness.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <map>

namespace {

namespace fs = std::filesystem;
using namespace cli_testing;

TEST(FlatHqVerification, CalibratedFlatDesignAgainstTheInVitroPoints) {
  const fs::path folder = scratch(), output = folder / "sweep";
  const Result result = wmbp("sweep " + source("data/cases/pump/flat-default.yaml") +
                                 " --vary operating_point.H_mmHg=50,55,60 --set output.fields_every=0 -o " + output.string(),
                             folder);
  ASSERT_EQ(result.exit_code, 0) << result.err << result.out;
  // Q, the later periods' mean and its standard error, and the in-vitro point at the same H.
  std::map<int, double> last_error, mean_l_min, standard_error_l_min, measured_l_min;
  const auto sweep = nlohmann::json::parse(slurp(output / "summary.json"));
  for (const auto& point : sweep["points"]) {
    const auto run = nlohmann::json::parse(slurp(output / point["folder"].get<std::string>() / "summary.json"));
    const int head = int(std::lround(run["operating_point"]["H_mmHg"].get<double>()));
    last_error[head] = point["Q_error_vs_reference"].get<double>();
    mean_l_min[head] = run["flow_rate_later_periods_mean_l_min"].get<double>();
    standard_error_l_min[head] = run["flow_rate_later_periods_standard_error_l_min"].get<double>();
    measured_l_min[head] = point["Q_reference_l_min"].get<double>();
    EXPECT_LT(std::abs(run["volume_balance"]["relative_imbalance"].get<double>()), 1e-3) << "H = " << head;
  }
  ASSERT_EQ(mean_l_min.size(), 3u);
  EXPECT_GT(mean_l_min[50], 0.0);
  EXPECT_GT(mean_l_min[50], mean_l_min[55]);
  EXPECT_GT(mean_l_min[55], mean_l_min[60]);
  for (const int head : {50, 55})
    EXPECT_LE(std::abs(mean_l_min[head] - measured_l_min[head]),
              0.15 * measured_l_min[head] + 2.0 * standard_error_l_min[head])
        << "H = " << head;
  for (const int head : {50, 55, 60})
    std::printf("H = %d mmHg: later periods' mean Q = %.3f ± %.3f l/min (%+.1f %% against in vitro %.3f); "
                "last period %+.1f %%\n",
                head, mean_l_min[head], standard_error_l_min[head],
                100 * (mean_l_min[head] - measured_l_min[head]) / measured_l_min[head], measured_l_min[head],
                100 * last_error[head]);
}

}  // namespace
