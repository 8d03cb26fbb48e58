// The quick version of the piston-axisym verification case (CI); the full one is in
// piston_axisym_full_test.cpp.
#include "verification/piston_axisym_case.hpp"
#include "verification_test_support.hpp"

namespace wmbp::verification::test {
namespace {

TEST(PistonAxisymQuick, VolumeOutEqualsSweptVolume) { expect_passed(piston_axisym(Effort::quick)); }

}  // namespace
}  // namespace wmbp::verification::test
