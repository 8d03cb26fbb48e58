// The quick versions of the FSI cases of issue 5 (CI): Turek-Hron FSI1 on the coarsest mesh (bounds
// widened by 10 %) and the thin membrane on two meshes over one period.
#include "verification/thin_membrane_leak_case.hpp"
#include "verification/turek_hron_fsi1_case.hpp"
#include "verification_test_support.hpp"

namespace wmbp::verification::test {
namespace {

TEST(FsiCasesQuick, TurekHronFsi1OnTheCoarseMesh) { expect_passed(turek_hron_fsi1(Effort::quick)); }

TEST(FsiCasesQuick, NoFluidCrossesAThinMembrane) { expect_passed(thin_membrane_leak(Effort::quick)); }

}  // namespace
}  // namespace wmbp::verification::test
