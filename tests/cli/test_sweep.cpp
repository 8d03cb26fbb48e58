// `wmbp sweep` end to end: the grid of points, each point equal to a direct `wmbp run` of the same
// settings, a failed point beside finished ones, bad --vary input, Ctrl-C, the H-Q curve data.
#include "cli_harness.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;
using namespace cli_testing;
using json = nlohmann::json;
using Row = std::map<std::string, std::string>;

/// The rows of a CSV file without quoted cells, as column -> cell.
std::vector<Row> read_csv(const fs::path& file) {
  std::vector<Row> rows;
  std::istringstream text(slurp(file));
  std::vector<std::string> columns;
  for (std::string line; std::getline(text, line);) {
    std::vector<std::string> cells;
    std::istringstream fields(line);
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    if (line.ends_with(',')) cells.emplace_back();
    if (columns.empty()) {
      columns = cells;
      continue;
    }
    EXPECT_EQ(cells.size(), columns.size()) << line;
    Row row;
    for (std::size_t i = 0; i < std::min(cells.size(), columns.size()); ++i) row[columns[i]] = cells[i];
    rows.push_back(std::move(row));
  }
  return rows;
}

json read_json(const fs::path& file) { return json::parse(slurp(file)); }

// A few cardiac cycles of the failing heart with the pump: a second or so per point.
const std::string lumped_case = source("data/cases/lvad-constant.yaml") + " --set numerics.cycles=3 --set output.plots=false";

TEST(Sweep, EveryPointEqualsADirectRunOfTheSameSettings) {
  const fs::path folder = scratch();
  const fs::path out = folder / "sweep";
  const Result sweep = wmbp("sweep " + lumped_case + " --vary pump.frequency=55,60 -j 2 -o " + out.string(), folder);
  ASSERT_EQ(sweep.exit_code, 0) << sweep.out << sweep.err;

  const std::vector<Row> rows = read_csv(out / "sweep.csv");
  ASSERT_EQ(rows.size(), 2u);
  const std::vector<std::string> frequencies{"55", "60"};
  std::vector<double> flows;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const Row& row = rows[k];
    EXPECT_EQ(row.at("pump.frequency"), frequencies[k]);
    EXPECT_EQ(row.at("status"), "ok");
    EXPECT_EQ(row.at("exit_code"), "0");
    EXPECT_GT(std::stod(row.at("wall_s")), 0.0);
    // The lumped model reports no field-solver flow rate: the fixed column is empty, not invented.
    EXPECT_EQ(row.at("flow_rate_l_min"), "");

    const fs::path point = out / "points" / ("pump.frequency=" + frequencies[k]);
    const json summary = read_json(point / "summary.json");
    EXPECT_NE(slurp(point / "case.used.yaml").find("frequency: " + frequencies[k] + "  # [Hz]"), std::string::npos);
    // The table carries the summary's numbers at full precision.
    EXPECT_EQ(std::stod(row.at("cardiac_output_l_min")), summary["cardiac_output_l_min"].get<double>());

    const fs::path direct = folder / ("direct-" + frequencies[k]);
    const Result run = wmbp("run " + lumped_case + " --set pump.frequency=" + frequencies[k] + " -o " + direct.string(), folder);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const json expected = read_json(direct / "summary.json");
    for (const char* key : {"cardiac_output_l_min", "periodic_residual", "blood_volume_drift_rel"})
      EXPECT_NEAR(summary[key].get<double>(), expected[key].get<double>(), 1e-12 * std::abs(expected[key].get<double>()))
          << key;
    const double flow = summary["pump_flow_l_min"]["mean"].get<double>();
    EXPECT_NEAR(flow, expected["pump_flow_l_min"]["mean"].get<double>(), 1e-12 * std::abs(flow));
    flows.push_back(flow);
  }
  // The pump map scales its flow with f (similarity law, data/pump-maps/README.md): more flow at 60 Hz.
  EXPECT_GT(flows[1], flows[0]);

  const json summary = read_json(out / "summary.json");
  EXPECT_EQ(summary["status"], "ok");
  EXPECT_EQ(summary["points_total"], 2);
  EXPECT_EQ(summary["points_ok"], 2);
  EXPECT_EQ(summary["varied"]["pump.frequency"], json({"55", "60"}));
  EXPECT_TRUE(fs::exists(out / "report.html"));
  EXPECT_FALSE(fs::exists(out / "plots")) << "no H-Q curve when the head is not varied";
}

TEST(Sweep, TwoVariationsGiveTheFullGridFirstKeySlowest) {
  const fs::path folder = scratch();
  const fs::path out = folder / "sweep";
  const Result sweep = wmbp("sweep " + lumped_case + " --vary pump.frequency=55,60 --vary pump.stroke=1.6,1.8 -o " +
                                out.string(), folder);
  ASSERT_EQ(sweep.exit_code, 0) << sweep.out << sweep.err;
  const std::vector<Row> rows = read_csv(out / "sweep.csv");
  ASSERT_EQ(rows.size(), 4u);
  const std::vector<std::pair<std::string, std::string>> grid{{"55", "1.6"}, {"55", "1.8"}, {"60", "1.6"}, {"60", "1.8"}};
  for (std::size_t k = 0; k < grid.size(); ++k) {
    EXPECT_EQ(rows[k].at("pump.frequency"), grid[k].first);
    EXPECT_EQ(rows[k].at("pump.stroke"), grid[k].second);
    EXPECT_TRUE(fs::exists(out / "points" / ("pump.frequency=" + grid[k].first + ",pump.stroke=" + grid[k].second) /
                           "summary.json"));
  }
  // Q ~ f * stroke: at either frequency the longer stroke delivers more.
  for (std::size_t k : {0u, 2u})
    EXPECT_GT(std::stod(rows[k + 1].at("cardiac_output_l_min")), std::stod(rows[k].at("cardiac_output_l_min")));
}

TEST(Sweep, AFailedPointDoesNotStopTheOthersAndTheTableSaysWhichFailed) {
  // Three internal steps between samples are too few for CVODE (as in test_cli.cpp): exit 3.
  const fs::path folder = scratch();
  const fs::path out = folder / "sweep";
  const Result sweep = wmbp("sweep " + source("data/cases/healthy.yaml") + " --set numerics.cycles=3 --set output.plots=false" +
                                " --vary numerics.max_internal_steps=3,100000 -j 1 -o " + out.string(), folder);
  EXPECT_EQ(sweep.exit_code, 3) << sweep.out << sweep.err;
  const std::vector<Row> rows = read_csv(out / "sweep.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("status"), "numerical_failure");
  EXPECT_EQ(rows[0].at("exit_code"), "3");
  EXPECT_EQ(rows[1].at("status"), "ok");
  EXPECT_EQ(rows[1].at("exit_code"), "0");
  const json summary = read_json(out / "summary.json");
  EXPECT_EQ(summary["status"], "points_failed");
  EXPECT_EQ(summary["points_failed"], 1);
  EXPECT_EQ(summary["points_ok"], 1);
}

struct BadVary {
  std::string arguments;
  std::vector<std::string> expected;  ///< fragments of the message
};

void PrintTo(const BadVary& bad, std::ostream* out) { *out << bad.arguments; }

class BadSweepInput : public ::testing::TestWithParam<BadVary> {};

TEST_P(BadSweepInput, ExitsWithCodeTwoAClearMessageAndNothingWritten) {
  const fs::path folder = scratch();
  const fs::path out = folder / "out";
  const Result sweep = wmbp("sweep " + lumped_case + " " + GetParam().arguments + " -o " + out.string(), folder);
  EXPECT_EQ(sweep.exit_code, 2) << sweep.err;
  for (const auto& fragment : GetParam().expected) EXPECT_NE(sweep.err.find(fragment), std::string::npos) << sweep.err;
  EXPECT_FALSE(fs::exists(out)) << "nothing may be written for bad input";
}

INSTANTIATE_TEST_SUITE_P(
    OneTestPerKindOfMistake, BadSweepInput,
    ::testing::Values(
        BadVary{"--vary pump.frequncy=55,60", {"sweep point pump.frequncy=55", "key 'pump.frequncy'", "unknown key"}},
        BadVary{"--vary pump.frequency=55,fast", {"sweep point pump.frequency=fast", "'fast' is not a number", "> 0 [Hz]"}},
        BadVary{"--vary pump.frequency=55 --vary pump.stroke=1.8,-1", {"pump.stroke=-1", "-1 is out of range"}},
        BadVary{"--vary pump.frequency=55,,60", {"--vary pump.frequency=55,,60", "value 2 of the list is empty"}},
        BadVary{"--vary pump.frequency=55,55", {"value '55' is given twice"}},
        BadVary{"--vary pump.frequency", {"--vary pump.frequency", "key.path=value1,value2"}},
        BadVary{"--vary pump.frequency=55 --vary pump.frequency=60", {"key 'pump.frequency'", "varied twice"}},
        BadVary{"--vary pump.frequency=55 --set pump.frequency=60", {"--set pump.frequency=60", "also varied"}},
        BadVary{"--vary name=a/b,a_b", {"would share the folder 'name=a_b'"}}),
    [](const auto& info) { return "mistake_" + std::to_string(info.index); });

TEST(Sweep, ABadReferenceFileStopsTheSweepBeforeAnythingRuns) {
  const fs::path folder = scratch();
  const fs::path out = folder / "out";
  const Result sweep = wmbp("sweep " + source("data/cases/pump/flat-default.yaml") + " --set sweep.reference=" +
                                source("tests/cli/bad-cases/bad-hq-reference.yaml") +
                                " --vary operating_point.H_mmHg=50,60 -o " + out.string(), folder);
  EXPECT_EQ(sweep.exit_code, 2) << sweep.err;
  for (const char* fragment : {"bad-hq-reference.yaml:5", "key 'conditions.frequency_Hz'", "out of range"})
    EXPECT_NE(sweep.err.find(fragment), std::string::npos) << sweep.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(wmbp("check " + source("data/cases/pump/flat-default.yaml") + " --set sweep.reference=" +
                     source("tests/cli/bad-cases/bad-hq-reference.yaml"), folder).exit_code, 2)
      << "wmbp check reads the reference too";
}

/// Starts `wmbp arguments...` without waiting, its output into `folder`.
pid_t start_wmbp(const std::vector<std::string>& arguments, const fs::path& folder) {
  const pid_t pid = fork();
  if (pid == 0) {
    std::freopen((folder / "stdout").c_str(), "w", stdout);
    std::freopen((folder / "stderr").c_str(), "w", stderr);
    std::vector<std::string> texts{WMBP_EXECUTABLE};
    texts.insert(texts.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (auto& text : texts) argv.push_back(text.data());
    argv.push_back(nullptr);
    execv(WMBP_EXECUTABLE, argv.data());
    _exit(127);
  }
  return pid;
}

TEST(Sweep, InterruptStopsTheRunningPointsAndKeepsTheFinishedOnes) {
  // One point at a time: a short point, then one of 100000 cardiac cycles that the interrupt cuts short.
  const fs::path folder = scratch();
  const fs::path out = folder / "sweep";
  const pid_t sweep = start_wmbp({"sweep", source("data/cases/lvad-constant.yaml"), "--set", "output.timeseries=false",
                                  "--set", "output.plots=false", "--vary", "numerics.cycles=2,100000", "-j", "1", "-o",
                                  out.string()},
                                 folder);
  ASSERT_GT(sweep, 0);
  const fs::path second = out / "points" / "numerics.cycles=100000" / "run.log";
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!fs::exists(second) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  ASSERT_TRUE(fs::exists(second)) << slurp(folder / "stdout") << slurp(folder / "stderr");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  kill(sweep, SIGINT);
  int status = 0;
  ASSERT_EQ(waitpid(sweep, &status, 0), sweep);
  ASSERT_TRUE(WIFEXITED(status)) << "the sweep must end by itself after forwarding the interrupt";
  EXPECT_EQ(WEXITSTATUS(status), 130) << slurp(folder / "stdout") << slurp(folder / "stderr");

  const std::vector<Row> rows = read_csv(out / "sweep.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("status"), "ok");
  EXPECT_FALSE(rows[0].at("cardiac_output_l_min").empty());
  EXPECT_EQ(rows[1].at("status"), "interrupted");
  EXPECT_EQ(rows[1].at("exit_code"), "130");  // the point ended by the forwarded SIGINT
  EXPECT_EQ(read_json(out / "summary.json")["status"], "interrupted");
}

/// The flat pump at H = 50 and 60 mmHg, periods of 12 steps (one unless asked) on meshes twice as
/// coarse, at a small stroke (a few seconds a point): the H-Q data path end to end, not the pump's
/// performance.
Result quick_pump_head_sweep(const std::string& options, const fs::path& out, const fs::path& folder,
                             int periods = 1) {
  return wmbp("sweep " + source("data/cases/pump/flat-screening.yaml") + options +
                  " --set numerics.periods=" + std::to_string(periods) +
                  " --set numerics.steps_per_period=12 --set mesh.refinement=0.5"
                  " --set operating_point.stroke_mm=0.5 --vary operating_point.H_mmHg=50,60 -o " + out.string(),
              folder);
}

TEST(Sweep, HeadSweepOfThePumpDrawsItsHqCurveBesideTheInVitroReference) {
  // Five periods: the last period's curve and the later periods' (3-5) mean with its standard error.
  const fs::path folder = scratch();
  const fs::path out = folder / "sweep";
  const Result sweep = quick_pump_head_sweep("", out, folder, 5);
  ASSERT_EQ(sweep.exit_code, 0) << sweep.out << sweep.err;

  const std::vector<Row> rows = read_csv(out / "sweep.csv");
  ASSERT_EQ(rows.size(), 2u);
  const std::vector<Row> curve = read_csv(out / "plots" / "hq-1.csv");
  ASSERT_EQ(curve.size(), 2u);
  const std::vector<Row> later = read_csv(out / "plots" / "hq-1-later-periods.csv");
  ASSERT_EQ(later.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_EQ(rows[k].at("status"), "ok");
    const json summary = read_json(out / "points" / ("operating_point.H_mmHg=" + rows[k].at("operating_point.H_mmHg")) /
                                   "summary.json");
    EXPECT_EQ(std::stod(rows[k].at("flow_rate_l_min")), summary["flow_rate_l_min"].get<double>());
    // W = Q H (the head is the pressure the outflow is pushed against).
    EXPECT_NEAR(std::stod(rows[k].at("hydraulic_power_W")),
                summary["flow_rate_l_min"].get<double>() / 60000.0 * summary["operating_point"]["H_mmHg"].get<double>() *
                    133.322387415,
                1e-9 * std::abs(summary["hydraulic_power_W"].get<double>()) + 1e-15);
    // The in-vitro points were measured at 1.06 mm, not 0.5: no comparison in the table.
    EXPECT_EQ(rows[k].at("Q_reference_l_min"), "");
    EXPECT_EQ(rows[k].at("Q_error_vs_reference"), "");
    EXPECT_EQ(std::stod(curve[k].at("H_mmHg")), summary["operating_point"]["H_mmHg"].get<double>());
    EXPECT_EQ(std::stod(curve[k].at("Q_l_min")), summary["flow_rate_l_min"].get<double>());
    EXPECT_EQ(std::stod(later[k].at("H_mmHg")), summary["operating_point"]["H_mmHg"].get<double>());
    EXPECT_EQ(std::stod(later[k].at("Q_l_min")), summary["flow_rate_later_periods_mean_l_min"].get<double>());
    EXPECT_EQ(std::stod(later[k].at("Q_standard_error_l_min")),
              summary["flow_rate_later_periods_standard_error_l_min"].get<double>());
  }
  // A higher head opposes the outflow more (thesis section 4.2.5): the curve falls from H = 50 to 60.
  EXPECT_LT(std::stod(curve[1].at("Q_l_min")), std::stod(curve[0].at("Q_l_min")));
  // The reference is Table 4.5 of the thesis (data/validation/flat-hq-invitro.yaml).
  const std::vector<Row> reference = read_csv(out / "plots" / "hq-reference.csv");
  ASSERT_EQ(reference.size(), 3u);
  const double heads[] = {50, 55, 60}, flows[] = {1.834, 1.091, 0.352};
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(std::stod(reference[k].at("H_mmHg")), heads[k]);
    EXPECT_EQ(std::stod(reference[k].at("Q_l_min")), flows[k]);
  }
  EXPECT_TRUE(fs::exists(out / "plots" / "hq.svg")) << slurp(out / "plots" / "plots.log");
  EXPECT_NE(slurp(out / "plots" / "plots.gp").find("with xerrorlines"), std::string::npos) << "no error bars drawn";
  const std::string report = slurp(out / "report.html");
  EXPECT_NE(report.find("plots/hq.svg"), std::string::npos);
  EXPECT_NE(report.find("measured at f = 120 Hz, stroke 1.06 mm"), std::string::npos) << "the stroke differs: noted";
}

TEST(Sweep, TheTableComparesEachPointWithTheReferencePointAtItsOperatingPoint) {
  // A reference measured at the points' f and stroke, with a point at H = 50 and none at H = 60.
  const fs::path folder = scratch();
  const fs::path reference = folder / "reference.yaml", out = folder / "sweep";
  std::ofstream(reference) << "name: test-reference\nsource: made up for the test\n"
                              "conditions: {frequency_Hz: 120, stroke_mm: 0.5}\n"
                              "points:\n  - {H_mmHg: 50, Q_l_min: 0.25}\n  - {H_mmHg: 70, Q_l_min: 0.1}\n";
  const Result sweep = quick_pump_head_sweep(" --set sweep.reference=" + reference.string(), out, folder);
  ASSERT_EQ(sweep.exit_code, 0) << sweep.out << sweep.err;
  const std::vector<Row> rows = read_csv(out / "sweep.csv");
  ASSERT_EQ(rows.size(), 2u);
  const double flow = std::stod(rows[0].at("flow_rate_l_min"));
  EXPECT_EQ(std::stod(rows[0].at("Q_reference_l_min")), 0.25);
  EXPECT_NEAR(std::stod(rows[0].at("Q_error_vs_reference")), (flow - 0.25) / 0.25, 1e-12 * std::abs(flow) / 0.25 + 1e-15);
  EXPECT_EQ(rows[1].at("Q_reference_l_min"), "") << "no measured point at H = 60";
  EXPECT_EQ(rows[1].at("Q_error_vs_reference"), "");
}

}  // namespace
