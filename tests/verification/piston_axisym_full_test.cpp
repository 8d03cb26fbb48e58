// The full piston-axisym verification case, as `wmbp verify` runs it (ctest label `verification`).
#include "verification/piston_axisym_case.hpp"
#include "verification_test_support.hpp"

namespace wmbp::verification::test {
namespace {

TEST(PistonAxisymVerification, VolumeOutEqualsSweptVolume) { expect_passed(piston_axisym(Effort::full)); }

}  // namespace
}  // namespace wmbp::verification::test
