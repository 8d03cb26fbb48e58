// The quick version of the stokes-sector-vs-axisym verification case (CI); the full one is in
// stokes_sector_full_test.cpp.
#include "verification/stokes_sector_case.hpp"
#include "verification_test_support.hpp"

namespace wmbp::verification::test {
namespace {

TEST(StokesSectorQuick, SectorWithSymmetryPlanesEqualsTheAxisymmetricSolution) {
  expect_passed(stokes_sector_vs_axisym(Effort::quick));
}

}  // namespace
}  // namespace wmbp::verification::test
