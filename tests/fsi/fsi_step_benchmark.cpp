// Benchmark of the monolithic FSI step in 2D (issue 5): the thin-membrane channel of the
// thin-membrane-leak case on three meshes, one period each; wall time per step against the size
// of the monolithic system and the share of its parts. Prints figures, asserts nothing on time.
#include "verification/thin_membrane_leak_case.hpp"

#include <fmt/format.h>

#include <cmath>

int main() {
  using namespace wmbp::verification;
  fmt::print("FSI step (2D planar, UMFPACK), membrane channel, 20 steps per period, 1 period\n");
  fmt::print("  cells  unknowns  s/step   geometry  cutting  transfer  flow asm  coupling   solve\n");
  double previous_unknowns = 0.0, previous_time = 0.0;
  for (const int cells : {20, 40, 80, 160}) {
    const ThinMembraneRun run = run_thin_membrane(cells, 20, 1);
    const FsiStepShares& s = run.per_step;
    const double total = s.total();
    fmt::print("  {:5d}  {:8d}  {:6.3f}   {:6.1f}%  {:6.1f}%  {:6.1f}%  {:6.1f}%  {:6.1f}%  {:6.1f}%", run.cells, run.unknowns,
               total, 100 * s.geometry / total, 100 * s.cutting / total, 100 * s.transfer / total,
               100 * s.flow_assembly / total, 100 * s.coupling / total, 100 * s.solve / total);
    if (previous_unknowns > 0.0)
      fmt::print("   time ~ unknowns^{:.2f}", std::log(total / previous_time) / std::log(run.unknowns / previous_unknowns));
    fmt::print("\n");
    previous_unknowns = double(run.unknowns);
    previous_time = total;
  }
}
