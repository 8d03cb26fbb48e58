// The quick version of moving-cylinder-smoothness (CI): on the coarsest mesh, the drag of a cylinder
// carried through the background mesh has no spikes, and its mean matches the cylinder's frame.
#include "verification/moving_cylinder_case.hpp"
#include "verification_test_support.hpp"

namespace wmbp::verification::test {
namespace {

TEST(MovingCylinderQuick, DragHasNoSpikesWhereCellsAreCoveredAndUncovered) {
  expect_passed(moving_cylinder_smoothness(Effort::quick));
}

}  // namespace
}  // namespace wmbp::verification::test
