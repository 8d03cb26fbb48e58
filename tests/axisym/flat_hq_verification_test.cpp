// The README's main job as a verification case (ctest label `verification`, about 20 min on 2 cores):
// the calibrated flat design's H-Q sweep at the in-vitro operating point (120 Hz, 1.06 mm; default
// mesh, Newmark + BDF2 with implicit convection, 84 steps per period, 10 periods),
// `wmbp sweep data/cases/pump/flat-default.yaml --vary operating_point.H_mmHg=50,55,60`:
//   - issue 6 acceptance: Q > 0 at H = 50 mmHg and Q decreasing in H; the volume balance
//     |V_out - V_in - dV_s| below 1e-3 of the swept volume at every point;
//   - the calibration against the in-vitro points (data/validation/flat-hq-invitro.yaml, thesis
//     Table 4.5) as axisym/README.md states it: within the 15 % at H = 50 and 55 (-11 % and
//     +11 % measured). The settled flow still scatters from period to period (H = 50: 1.5-2.2 l/min
//     over periods 6-10), so the Q of the last period, which the issue names, is one sample of it;
//     the mean of the later periods is checked against the same points with the same 15 % (+6 % and
//     -3 % measured).
#include "../cli/cli_harness.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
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
  // Q and its error against the in-vitro point at the same H, as the sweep table reports them.
  std::map<int, double> flow_l_min, error, mean_error;
  const auto sweep = nlohmann::json::parse(slurp(output / "summary.json"));
  for (const auto& point : sweep["points"]) {
    const auto run = nlohmann::json::parse(slurp(output / point["folder"].get<std::string>() / "summary.json"));
    const int head = int(std::lround(run["operating_point"]["H_mmHg"].get<double>()));
    flow_l_min[head] = run["flow_rate_l_min"].get<double>();
    error[head] = point["Q_error_vs_reference"].get<double>();
    const double measured = point["Q_reference_l_min"].get<double>();
    mean_error[head] = (run["flow_rate_later_periods_mean_l_min"].get<double>() - measured) / measured;
    EXPECT_LT(std::abs(run["volume_balance"]["relative_imbalance"].get<double>()), 1e-3) << "H = " << head;
  }
  ASSERT_EQ(flow_l_min.size(), 3u);
  EXPECT_GT(flow_l_min[50], 0.0);
  EXPECT_GT(flow_l_min[50], flow_l_min[55]);
  EXPECT_GT(flow_l_min[55], flow_l_min[60]);
  for (const int head : {50, 55}) {
    EXPECT_LT(std::abs(error[head]), 0.15) << "H = " << head;
    EXPECT_LT(std::abs(mean_error[head]), 0.15) << "H = " << head;
  }
  std::printf("Q = %.3f / %.3f / %.3f l/min at H = 50 / 55 / 60 mmHg; against in vitro %+.1f %% / %+.1f %% / %+.1f %%"
              " (later periods' mean %+.1f %% / %+.1f %% / %+.1f %%)\n",
              flow_l_min[50], flow_l_min[55], flow_l_min[60], 100 * error[50], 100 * error[55], 100 * error[60],
              100 * mean_error[50], 100 * mean_error[55], 100 * mean_error[60]);
}

}  // namespace
