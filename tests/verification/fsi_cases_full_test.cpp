// The full FSI cases of issue 5 (label verification): Turek-Hron FSI1 on levels 0 to 3, level 3
// against the literature bounds (ux_A with the bent beam's foreshortening, in an interval centred on
// its reference), and the thin membrane on three meshes over two periods.
#include "verification/thin_membrane_leak_case.hpp"
#include "verification/turek_hron_fsi1_case.hpp"
#include "verification_test_support.hpp"

namespace wmbp::verification::test {
namespace {

TEST(FsiCasesFull, TurekHronFsi1AgainstTheLiteratureBoundsOnLevel3) { expect_passed(turek_hron_fsi1(Effort::full)); }

TEST(FsiCasesFull, NoFluidCrossesAThinMembrane) { expect_passed(thin_membrane_leak(Effort::full)); }

}  // namespace
}  // namespace wmbp::verification::test
