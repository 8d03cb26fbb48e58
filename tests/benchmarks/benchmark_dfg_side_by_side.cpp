// DFG 2D-1 (Re = 20) side by side (issue 3): wmbp's embedded cut-FEM solver (P1-P1 CIP, the cylinder
// cut out of a background mesh that does not fit it; shared/verification/dfg_embedded_case.hpp) and
// the FreeFEM++ peer dfg_2d1.edp (Taylor-Hood P2-P1 on a mesh fitted to the cylinder), each run
// here in turn, FreeFEM++ as a child process. The meshes are paired by the resolution of the
// cylinder: level l of wmbp has cells of D / (10 2^l) there, FreeFEM's `-n n` puts boundary points
// 1 / (8 n) apart on it, so n = 1.25 2^l / D. Wall times are those of the whole run of each (mesh,
// cut, assembly, solves; FreeFEM's start-up included). Prints, per pair, the c_D error reached and
// the wall time of both, and their ratios (wmbp / FreeFEM); asserts nothing.
// Sample run: ctest --test-dir build -L benchmark -R benchmark_dfg_side_by_side -V
#include "verification/dfg_embedded_case.hpp"

#include <fmt/format.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <regex>
#include <string>

namespace {

using namespace wmbp;
using Clock = std::chrono::steady_clock;

struct PeerResult {
  long unknowns;
  double drag_coefficient;
  double pressure_difference;
  double seconds;  ///< wall time of the child process [s]
};

/// Runs `FreeFem++ dfg_2d1.edp -n n` and reads its result line "n=.. ndof=.. cD=.. cL=.. dp=.. ...".
std::optional<PeerResult> run_freefem(int n) {
  const std::string command =
      fmt::format("'{}' -nw '{}/tests/benchmarks/dfg_2d1.edp' -n {} 2>&1", WMBP_FREEFEM, WMBP_SOURCE_DIR, n);
  const auto start = Clock::now();
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return std::nullopt;
  std::string output;
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), int(buffer.size()), pipe)) output += buffer.data();
  const int status = pclose(pipe);
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  std::smatch match;
  static const std::regex result_line(R"(\nn=\d+ ndof=(\d+) cD=(\S+) cL=\S+ dp=(\S+))");
  if (status != 0 || !std::regex_search(output, match, result_line)) {
    fmt::print("FreeFEM++ -n {} failed (status {}):\n{}\n", n, status, output);
    return std::nullopt;
  }
  return PeerResult{std::stol(match[1]), std::stod(match[2]), std::stod(match[3]), seconds};
}

}  // namespace

int main() {
  using verification::DfgReference;
  constexpr double diameter = 0.1;
  fmt::print("DFG 2D-1 side by side: wmbp embedded P1-P1 (cut, unfitted) vs FreeFEM++ fitted P2-P1 ({})\n",
             WMBP_FREEFEM);
  fmt::print("{:>5} {:>9} {:>10} {:>10} {:>9} | {:>4} {:>9} {:>10} {:>10} {:>9} | {:>10} {:>10}\n", "level",
             "unknowns", "c_D err", "dp err", "time [s]", "n", "unknowns", "c_D err", "dp err", "time [s]",
             "c_D ratio", "time ratio");
  for (int level = 0; level <= 2; ++level) {
    const verification::EmbeddedDfgResult ours = verification::solve_embedded_dfg(level);
    const int n = int(std::lround(1.25 * (1 << level) / diameter));
    const std::optional<PeerResult> peer = run_freefem(n);
    const double drag_error = ours.drag_coefficient / DfgReference::drag_coefficient - 1.0;
    const double dp_error = ours.pressure_difference / DfgReference::pressure_difference - 1.0;
    if (!peer) {
      fmt::print("{:>5} {:>9} {:>+10.2e} {:>+10.2e} {:>9.2f} | FreeFEM++ did not run\n", level, ours.unknowns,
                 drag_error, dp_error, ours.seconds);
      continue;
    }
    const double peer_drag_error = peer->drag_coefficient / DfgReference::drag_coefficient - 1.0;
    const double peer_dp_error = peer->pressure_difference / DfgReference::pressure_difference - 1.0;
    fmt::print("{:>5} {:>9} {:>+10.2e} {:>+10.2e} {:>9.2f} | {:>4} {:>9} {:>+10.2e} {:>+10.2e} {:>9.2f} | {:>10.2f} "
               "{:>10.2f}\n",
               level, ours.unknowns, drag_error, dp_error, ours.seconds, n, peer->unknowns, peer_drag_error,
               peer_dp_error, peer->seconds, std::abs(drag_error / peer_drag_error), ours.seconds / peer->seconds);
    std::fflush(stdout);
  }
  fmt::print("c_D ratio = |c_D error of wmbp| / |c_D error of FreeFEM++|; time ratio = wmbp / FreeFEM++ wall time\n");
}
