// The full cut-FEM verification cases, as `wmbp verify` runs them (ctest label `verification`).
#include "verification/cut_robustness_case.hpp"
#include "verification/dfg_embedded_case.hpp"
#include "verification/poiseuille_axisym_case.hpp"
#include "verification/stokes_sphere_case.hpp"
#include "verification/thin_wall_leak_case.hpp"
#include "verification/poisson_unfitted_cases.hpp"
#include "verification_test_support.hpp"

namespace wmbp::verification::test {
namespace {

TEST(UnfittedPoissonVerification, Circle) { expect_passed(poisson_unfitted_2d(Effort::full)); }

TEST(UnfittedPoissonVerification, AxisymmetricSphere) { expect_passed(poisson_unfitted_axisym(Effort::full)); }

TEST(UnfittedPoissonVerification, Sphere) { expect_passed(poisson_unfitted_3d(Effort::full)); }

TEST(UnfittedPoissonVerification, SectorWithSymmetryPlanes) { expect_passed(poisson_unfitted_sector(Effort::full)); }

TEST(CutRobustnessVerification, DegenerateAndRandomPlanarCuts) { expect_passed(cut_robustness(Effort::full)); }

TEST(PoiseuilleAxisymVerification, EmbeddedPipeWall) { expect_passed(poiseuille_axisym(Effort::full)); }

TEST(StokesSphereAxisymVerification, DragWithHabermanSayreWallCorrection) { expect_passed(stokes_sphere_axisym(Effort::full)); }

TEST(DfgEmbeddedVerification, DragLiftAndPressureDifference) { expect_passed(dfg_2d1(Effort::full)); }

TEST(ThinWallLeakVerification, NoFluxThroughTheWallAndPressureJumpCarried) { expect_passed(thin_wall_leak(Effort::full)); }

}  // namespace
}  // namespace wmbp::verification::test
