// The README's main job as a verification case (ctest label `verification`, about 6 min on 2 cores):
// the calibrated flat design's H-Q sweep at the in-vitro operating point (120 Hz, 1.06 mm; default
// mesh, 8 periods), `wmbp sweep data/cases/pump/flat-default.yaml --vary operating_point.H_mmHg=50,55,60`:
//   - issue 6 acceptance: Q > 0 at H = 50 mmHg and Q decreasing in H; the volume balance
//     |V_out - V_in - dV_s| below 1e-3 of the swept volume at every point;
//   - the calibration against the in-vitro points (data/validation/flat-hq-invitro.yaml, thesis
//     Table 4.5) holds where axisym/README.md states it: within 15 % at H = 55 (+8 % measured);
//     at H = 50 the 15 % is NOT reached (-17 % measured: the model's H-Q curve is flatter
//     than the bench's), so this test guards the stated -17 % with 20 %, the period-to-period
//     scatter of the settled flow (±3 %) included.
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
  std::map<int, double> flow_l_min, error;
  const auto sweep = nlohmann::json::parse(slurp(output / "summary.json"));
  for (const auto& point : sweep["points"]) {
    const auto run = nlohmann::json::parse(slurp(output / point["folder"].get<std::string>() / "summary.json"));
    const int head = int(std::lround(run["operating_point"]["H_mmHg"].get<double>()));
    flow_l_min[head] = run["flow_rate_l_min"].get<double>();
    error[head] = point["Q_error_vs_reference"].get<double>();
    EXPECT_LT(std::abs(run["volume_balance"]["relative_imbalance"].get<double>()), 1e-3) << "H = " << head;
  }
  ASSERT_EQ(flow_l_min.size(), 3u);
  EXPECT_GT(flow_l_min[50], 0.0);
  EXPECT_GT(flow_l_min[50], flow_l_min[55]);
  EXPECT_GT(flow_l_min[55], flow_l_min[60]);
  EXPECT_LT(std::abs(error[55]), 0.15);
  EXPECT_LT(std::abs(error[50]), 0.20);
  std::printf("Q = %.3f / %.3f / %.3f l/min at H = 50 / 55 / 60 mmHg; against in vitro %+.1f %% / %+.1f %% / %+.1f %%\n",
              flow_l_min[50], flow_l_min[55], flow_l_min[60], 100 * error[50], 100 * error[55], 100 * error[60]);
}

}  // namespace
