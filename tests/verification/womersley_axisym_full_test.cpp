// The full womersley-axisym verification case, as `wmbp verify` runs it (ctest label `verification`).
#include "verification/womersley_axisym_case.hpp"
#include "verification_test_support.hpp"

namespace wmbp::verification::test {
namespace {

TEST(WomersleyAxisymVerification, FlowRateAmplitudeAndPhase) { expect_passed(womersley_axisym(Effort::full)); }

}  // namespace
}  // namespace wmbp::verification::test
