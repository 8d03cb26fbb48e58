// The full mms-moving-2d and mms-moving-axisym verification cases, as `wmbp verify` runs them
// (ctest label `verification`).
#include "verification/mms_moving_cases.hpp"
#include "verification_test_support.hpp"

namespace wmbp::verification::test {
namespace {

TEST(MmsMovingVerification, PlanarRatesWithBdf1AndBdf2) { expect_passed(mms_moving_2d(Effort::full)); }

TEST(MmsMovingVerification, AxisymmetricRatesWithBdf1AndBdf2) { expect_passed(mms_moving_axisym(Effort::full)); }

}  // namespace
}  // namespace wmbp::verification::test
