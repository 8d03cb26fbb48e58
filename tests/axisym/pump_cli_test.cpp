// `wmbp run` on the axisymmetric pump end to end (flat design, a mesh coarser than the default
// (mesh.refinement 0.6) for test time, one period):
//   - a run at a stroke that keeps the membrane clear of the flanges exits 0 and writes
//     summary.json (flow rate, hydraulic power W = Q H, volume balance), timeseries.csv (one row per
//     time level), envelope.csv (the points along the membrane), case.used.yaml and report.html,
//     and fields.pvd listing the fluid and membrane .vtu of every third level (output.fields_every),
//     at the times of those levels, all of which exist;
//   - with contact off at a 3 mm stroke (the holder alone moves 1.5 mm, beyond the 1.36 mm gap at the
//     membrane tip) the membrane crosses a flange: exit 3, the diagnostic names the wall, and the
//     time series up to the failure is kept, as is a fields.pvd listing the levels written before it;
//   - the mean outflow of every period is in summary.json, the last one being the run's Q, with the
//     mean, range and standard error of the later half of the periods, and a note says when the
//     last two differ by more than 5 % (five coarse periods from rest);
//   - implicit convection (numerics.convection newton, picard or modified_newton) solves each step's
//     nonlinear system: all give the same flow, Newton in fewer solves per step than Picard (reported
//     in summary.json);
//   - a bad value exits 2 before anything is written.
#include "../cli/cli_harness.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <vector>

namespace {

namespace fs = std::filesystem;
using namespace cli_testing;

const std::string flat_case = source("data/cases/pump/flat-screening.yaml") + " --set mesh.refinement=0.6";

struct PvdDataSet {
  double time_s;
  int part;
  std::string file;
};

std::vector<PvdDataSet> pvd_datasets(const fs::path& pvd) {
  const std::string text = slurp(pvd);
  const std::regex dataset(R"re(<DataSet timestep="([^"]+)" group="" part="(\d)" file="([^"]+)")re");
  std::vector<PvdDataSet> datasets;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), dataset); it != std::sregex_iterator(); ++it)
    datasets.push_back({std::stod((*it)[1]), std::stoi((*it)[2]), (*it)[3]});
  return datasets;
}

int rows(const fs::path& csv) {
  const std::string text = slurp(csv);
  return int(std::count(text.begin(), text.end(), '\n')) - 1;  // without the header
}

TEST(PumpRun, ReportsTheFlowOfEveryPeriodAndWhetherItIsPeriodic) {
  // Five coarse periods from rest (12 steps each), the stroke ramped up over the first four, so
  // that the flow is still changing at the end: the per-period flows, the last of which is the
  // run's Q, the mean, range and standard error of the later half (periods 3 to 5: s / sqrt(3)
  // times sqrt((1 + rho) / (1 - rho)), rho their lag-1 autocorrelation clipped to [0, 0.9]), and,
  // the last two more than 5 % apart, the note that the flow is not periodic with that mean and error.
  const fs::path folder = scratch(), output = folder / "out";
  const Result result = wmbp("run " + source("data/cases/pump/flat-screening.yaml") +
                                 " --set mesh.refinement=0.5 --set numerics.periods=5 --set numerics.steps_per_period=12"
                                 " --set numerics.ramp_periods=4 --set output.fields_every=0 -o " + output.string(),
                             folder);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto summary = nlohmann::json::parse(slurp(output / "summary.json"));
  const auto& per_period = summary["flow_rate_per_period_l_min"];
  ASSERT_EQ(per_period.size(), 5u);
  const std::vector<double> later_flow{per_period[2].get<double>(), per_period[3].get<double>(),
                                       per_period[4].get<double>()};
  const double last = later_flow[2], before = later_flow[1];
  EXPECT_EQ(last, summary["flow_rate_l_min"].get<double>());
  const double mean = (later_flow[0] + later_flow[1] + later_flow[2]) / 3.0;
  EXPECT_NEAR(summary["flow_rate_later_periods_mean_l_min"].get<double>(), mean, 1e-12 * std::abs(mean));
  const auto& later = summary["flow_rate_later_periods"];
  EXPECT_EQ(later["periods"], nlohmann::json({3, 5}));
  EXPECT_EQ(later["min_l_min"].get<double>(), *std::min_element(later_flow.begin(), later_flow.end()));
  EXPECT_EQ(later["max_l_min"].get<double>(), *std::max_element(later_flow.begin(), later_flow.end()));
  const double d0 = later_flow[0] - mean, d1 = later_flow[1] - mean, d2 = later_flow[2] - mean;
  const double squares = d0 * d0 + d1 * d1 + d2 * d2;
  const double rho = std::clamp((d0 * d1 + d1 * d2) / squares, 0.0, 0.9);
  EXPECT_NEAR(later["lag1_autocorrelation"].get<double>(), rho, 1e-12);
  EXPECT_NEAR(summary["flow_rate_later_periods_standard_error_l_min"].get<double>(),
              std::sqrt(squares / 2.0 / 3.0 * (1.0 + rho) / (1.0 - rho)), 1e-12 * std::sqrt(squares));
  ASSERT_GT(std::abs(last - before), 0.05 * std::abs(last)) << "the ramped flow should still be changing";
  const std::string mean_and_error =
      fmt::format("The flow is not periodic: Q = {:.3f} l/min over the last period, {:.3f} over the one before "
                  "(more than 5 % apart). Over periods 3-5 Q = {:.3f} ± {:.3f} l/min (standard error)",
                  last, before, mean, summary["flow_rate_later_periods_standard_error_l_min"].get<double>());
  EXPECT_NE(result.out.find(mean_and_error), std::string::npos) << result.out;
}

TEST(PumpRun, ImplicitConvectionGivesTheSameFlowByNewtonPicardOrModifiedNewton) {
  const auto run = [](const std::string& convection) {
    const fs::path folder = scratch(), output = folder / "out";
    const Result result =
        wmbp("run " + source("data/cases/pump/flat-screening.yaml") +
                 " --set mesh.refinement=0.5 --set numerics.periods=1 --set numerics.steps_per_period=12"
                 " --set operating_point.stroke_mm=0.5 --set output.fields_every=0 --set numerics.convection_tolerance=1e-10"
                 " --set numerics.convection=" + convection + " -o " + output.string(),
             folder);
    EXPECT_EQ(result.exit_code, 0) << result.err;
    return nlohmann::json::parse(slurp(output / "summary.json"));
  };
  const auto semi = run("semi_implicit"), newton = run("newton"), picard = run("picard"),
             modified = run("modified_newton");
  const auto solves = [](const nlohmann::json& summary) { return summary["linear_solves_per_step"]["mean"].get<double>(); };
  EXPECT_EQ(solves(semi), 1.0);
  EXPECT_LT(solves(newton), solves(picard));
  const double q_newton = newton["flow_rate_l_min"].get<double>();
  for (const nlohmann::json* other : {&picard, &modified})
    EXPECT_NEAR((*other)["flow_rate_l_min"].get<double>(), q_newton, 1e-7 * std::abs(q_newton));
  // the implicit step is another scheme: its flow differs from the semi-implicit one by O(dt)
  EXPECT_GT(std::abs(semi["flow_rate_l_min"].get<double>() - q_newton), 1e-4 * std::abs(q_newton));
}

TEST(PumpRun, WritesTheMetricsOfOnePeriod) {
  const fs::path folder = scratch(), output = folder / "out";
  const Result result = wmbp("run " + flat_case + " --set numerics.periods=1 --set operating_point.stroke_mm=0.5 -o " +
                                 output.string(), folder);
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto summary = nlohmann::json::parse(slurp(output / "summary.json"));
  EXPECT_EQ(summary["status"], "ok");
  const double flow = summary["flow_rate_l_min"].get<double>();
  EXPECT_TRUE(std::isfinite(flow));
  // W = Q H with Q in m^3/s and H = 50 mmHg in Pa.
  EXPECT_NEAR(summary["hydraulic_power_W"].get<double>(), flow * 1e-3 / 60.0 * 50.0 * 133.322387415, 1e-12);
  EXPECT_LT(summary["volume_balance"]["relative_imbalance"].get<double>(), 1e-3);
  EXPECT_EQ(summary["steps"], 42);
  EXPECT_EQ(rows(output / "timeseries.csv"), 43);
  EXPECT_EQ(rows(output / "envelope.csv"), 41);
  for (const char* file : {"case.used.yaml", "report.html"}) EXPECT_TRUE(fs::exists(output / file)) << file;
  EXPECT_NE(result.out.find("l/min"), std::string::npos) << result.out;

  // Levels 0, 3, ..., 42 at t = n T / 42 (T = 1/120 s), fluid (part 0) then membrane (part 1).
  const auto datasets = pvd_datasets(output / "fields.pvd");
  ASSERT_EQ(datasets.size(), 30u);
  EXPECT_EQ(summary["fields"]["levels"], 15);
  for (std::size_t k = 0; k < datasets.size(); ++k) {
    const int step = 3 * int(k / 2);
    EXPECT_NEAR(datasets[k].time_s, step / 42.0 / 120.0, 1e-15) << k;
    EXPECT_EQ(datasets[k].part, int(k % 2));
    char file[64];
    std::snprintf(file, sizeof file, "fields/%s_%06d.vtu", k % 2 ? "membrane" : "fluid", step);
    EXPECT_EQ(datasets[k].file, file);
    EXPECT_TRUE(fs::exists(output / datasets[k].file)) << datasets[k].file;
    EXPECT_NE(slurp(output / datasets[k].file).find("<VTKFile type=\"UnstructuredGrid\""), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(output / "fields.pvd.tmp"));
}

TEST(PumpRun, MembraneCrossingAFlangeWithoutContactStopsWithExit3) {
  const fs::path folder = scratch(), output = folder / "out";
  const Result result = wmbp("run " + flat_case + " --set numerics.periods=1 --set contact.enabled=false "
                             "--set operating_point.stroke_mm=3 -o " +
                                 output.string(), folder);
  ASSERT_EQ(result.exit_code, 3) << result.err << result.out;
  const auto summary = nlohmann::json::parse(slurp(output / "summary.json"));
  EXPECT_EQ(summary["status"], "numerical_failure");
  EXPECT_NE(summary["diagnostic"].get<std::string>().find("crossed the wall"), std::string::npos);
  EXPECT_GT(rows(output / "timeseries.csv"), 5);
  EXPECT_EQ(rows(output / "timeseries.csv"), summary["steps"].get<int>() + 1);
  const auto datasets = pvd_datasets(output / "fields.pvd");
  EXPECT_EQ(datasets.size(), 2u * (summary["steps"].get<int>() / 3 + 1));
  for (const auto& dataset : datasets) EXPECT_TRUE(fs::exists(output / dataset.file)) << dataset.file;
}

TEST(PumpRun, BadValueExits2AndWritesNothing) {
  const fs::path folder = scratch(), output = folder / "out";
  const Result result = wmbp("run " + flat_case + " --set operating_point.f_Hz=-5 -o " + output.string(), folder);
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("operating_point.f_Hz"), std::string::npos) << result.err;
  EXPECT_FALSE(fs::exists(output));
}

}  // namespace
