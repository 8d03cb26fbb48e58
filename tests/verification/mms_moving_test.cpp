// The quick versions of the mms-moving-2d and mms-moving-axisym verification cases (CI); the full
// ones are in mms_moving_full_test.cpp.
#include "verification/mms_moving_cases.hpp"
#include "verification_test_support.hpp"

namespace wmbp::verification::test {
namespace {

TEST(MmsMovingQuick, PlanarRatesWithBdf1AndBdf2) { expect_passed(mms_moving_2d(Effort::quick)); }

TEST(MmsMovingQuick, AxisymmetricRatesWithBdf1AndBdf2) { expect_passed(mms_moving_axisym(Effort::quick)); }

}  // namespace
}  // namespace wmbp::verification::test
