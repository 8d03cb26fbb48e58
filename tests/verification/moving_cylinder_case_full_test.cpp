// moving-cylinder-smoothness as `wmbp verify` runs it (label verification).
#include "verification/moving_cylinder_case.hpp"
#include "verification_test_support.hpp"

namespace wmbp::verification::test {
namespace {

TEST(MovingCylinderFull, DragHasNoSpikesWhereCellsAreCoveredAndUncovered) {
  expect_passed(moving_cylinder_smoothness(Effort::full));
}

}  // namespace
}  // namespace wmbp::verification::test
