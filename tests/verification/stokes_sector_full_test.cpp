// The full stokes-sector-vs-axisym verification case, as `wmbp verify` runs it (ctest label `verification`).
#include "verification/stokes_sector_case.hpp"
#include "verification_test_support.hpp"

namespace wmbp::verification::test {
namespace {

TEST(StokesSectorVerification, SectorWithSymmetryPlanesEqualsTheAxisymmetricSolution) {
  expect_passed(stokes_sector_vs_axisym(Effort::full));
}

}  // namespace
}  // namespace wmbp::verification::test
