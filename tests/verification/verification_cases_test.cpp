// The quick versions of the cut-FEM verification cases (CI): the same checks as `wmbp verify` on
// shorter refinement sequences and sweeps.
#include "verification/cut_robustness_case.hpp"
#include "verification/dfg_embedded_case.hpp"
#include "verification/poiseuille_axisym_case.hpp"
#include "verification/stokes_sphere_case.hpp"
#include "verification/thin_wall_leak_case.hpp"
#include "verification/poisson_unfitted_cases.hpp"
#include "verification_test_support.hpp"

namespace wmbp::verification::test {
namespace {

TEST(UnfittedPoissonQuick, CircleConvergesAtP1Rates) { expect_passed(poisson_unfitted_2d(Effort::quick)); }

TEST(UnfittedPoissonQuick, AxisymmetricSphereConvergesAtP1Rates) {
  expect_passed(poisson_unfitted_axisym(Effort::quick));
}

TEST(UnfittedPoissonQuick, SphereConvergesAtP1Rates) { expect_passed(poisson_unfitted_3d(Effort::quick)); }

TEST(UnfittedPoissonQuick, SectorWithSymmetryPlanesConvergesAtP1Rates) {
  expect_passed(poisson_unfitted_sector(Effort::quick));
}

TEST(CutRobustnessQuick, DegenerateAndRandomPlanarCuts) { expect_passed(cut_robustness(Effort::quick)); }

TEST(PoiseuilleAxisymQuick, EmbeddedPipeWallFlowRateAndSecondOrder) {
  expect_passed(poiseuille_axisym(Effort::quick));
}

TEST(StokesSphereAxisymQuick, DragWithHabermanSayreWallCorrection) { expect_passed(stokes_sphere_axisym(Effort::quick)); }

TEST(DfgEmbeddedQuick, DragLiftAndPressureDifference) { expect_passed(dfg_2d1(Effort::quick)); }

TEST(ThinWallLeakQuick, NoFluxThroughTheWallAndPressureJumpCarried) { expect_passed(thin_wall_leak(Effort::quick)); }

}  // namespace
}  // namespace wmbp::verification::test
