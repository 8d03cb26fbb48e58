// The quick versions of the structure verification cases (CI).
#include "case_support.hpp"
#include "verification/annular_plate_case.hpp"
#include "verification/cantilever_modes_case.hpp"
#include "verification/contact_wall_case.hpp"
#include "verification/energy_newmark_case.hpp"

namespace wmbp::structure::testing {
namespace {

using verification::Effort;

TEST(CantileverModesQuick, P2WithinOnePercentOfEulerBernoulli) { expect_passed(verification::cantilever_modes(Effort::quick)); }

TEST(AnnularPlateAxisymQuick, TwoModesWithinTwoPercentOfKirchhoff) {
  expect_passed(verification::annular_plate_axisym(Effort::quick));
}

TEST(EnergyNewmarkQuick, NewmarkConservesBackwardDissipates) { expect_passed(verification::energy_newmark(Effort::quick)); }

TEST(ContactWallQuick, PlateStaysOffTheFlangeWithContactAndCrossesWithout) {
  expect_passed(verification::contact_wall(Effort::quick));
}

}  // namespace
}  // namespace wmbp::structure::testing
