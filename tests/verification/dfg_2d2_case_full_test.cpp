// dfg-2d2 as `wmbp verify` runs it (label verification): St, c_D max and c_L max of the periodic
// vortex street against the bounds of benchmarks.yaml.
#include "verification/dfg_2d2_case.hpp"
#include "verification_test_support.hpp"

namespace wmbp::verification::test {
namespace {

TEST(Dfg2d2Full, StrouhalNumberAndPeakCoefficientsWithinTheBenchmarkBounds) { expect_passed(dfg_2d2(Effort::full)); }

}  // namespace
}  // namespace wmbp::verification::test
