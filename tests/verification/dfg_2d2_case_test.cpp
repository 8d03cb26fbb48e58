// The quick version of dfg-2d2 (CI): the vortex street starts on the coarsest mesh at about the
// benchmark's Strouhal number.
#include "verification/dfg_2d2_case.hpp"
#include "verification_test_support.hpp"

namespace wmbp::verification::test {
namespace {

TEST(Dfg2d2Quick, VortexSheddingStartsNearTheBenchmarkStrouhalNumber) { expect_passed(dfg_2d2(Effort::quick)); }

}  // namespace
}  // namespace wmbp::verification::test
