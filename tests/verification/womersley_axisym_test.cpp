// The quick version of the womersley-axisym verification case (CI); the full one is in
// womersley_axisym_full_test.cpp.
#include "verification/womersley_axisym_case.hpp"
#include "verification_test_support.hpp"

namespace wmbp::verification::test {
namespace {

TEST(WomersleyAxisymQuick, FlowRateAmplitudeAndPhase) { expect_passed(womersley_axisym(Effort::quick)); }

}  // namespace
}  // namespace wmbp::verification::test
