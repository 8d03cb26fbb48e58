// The full versions of the structure verification cases (label verification).
#include "case_support.hpp"
#include "verification/annular_plate_case.hpp"
#include "verification/cantilever_modes_case.hpp"
#include "verification/contact_wall_case.hpp"
#include "verification/energy_newmark_case.hpp"

namespace wmbp::structure::testing {
namespace {

using verification::Effort;

TEST(CantileverModesFull, P2WithinOnePercentOfEulerBernoulli) { expect_passed(verification::cantilever_modes(Effort::full)); }

TEST(AnnularPlateAxisymFull, TwoModesWithinTwoPercentOfKirchhoff) {
  expect_passed(verification::annular_plate_axisym(Effort::full));
}

TEST(EnergyNewmarkFull, NewmarkConservesBackwardDissipates) { expect_passed(verification::energy_newmark(Effort::full)); }

TEST(ContactWallFull, PlateStaysOffTheFlangeWithContactAndCrossesWithout) {
  expect_passed(verification::contact_wall(Effort::full));
}

}  // namespace
}  // namespace wmbp::structure::testing
