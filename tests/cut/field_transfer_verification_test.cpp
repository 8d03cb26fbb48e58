// The long versions of the field-transfer tests (ctest label `verification`): the O(h²) extension
// error on finer 2D meshes and in 3D, thin walls carried across many cells, and one period of the
// pump's axial stroke (thesis Eq. 3.4) moving a magnet ring's cross-section through an (r,z) mesh.
// The expectations are those of transfer_test_cases.hpp; the figures are printed.
#include "levelset/motion_laws.hpp"
#include "transfer_test_cases.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace wmbp::cut::test {
namespace {

void expect_rates_near_two(const std::vector<int>& divisions, const std::vector<double>& errors) {
  std::printf("  n = %4d  largest error at extended dofs %.3e\n", divisions[0], errors[0]);
  for (std::size_t k = 1; k < errors.size(); ++k) {
    const double rate = std::log2(errors[k - 1] / errors[k]);
    std::printf("  n = %4d  largest error at extended dofs %.3e  rate %.2f\n", divisions[k], errors[k], rate);
    EXPECT_NEAR(rate, 2.0, 0.2);
  }
}

TEST(CutTransferVerification, ExtensionErrorIsSecondOrderOnFineMeshes2d) {
  const std::vector<int> divisions{64, 128, 256, 512};
  std::printf("2D natural extension of a smooth field:\n");
  expect_rates_near_two(divisions, extension_errors<2>(divisions));
}

TEST(CutTransferVerification, ExtensionErrorIsSecondOrder3d) {
  const std::vector<int> divisions{8, 16, 32};
  std::printf("3D natural extension of a smooth field:\n");
  expect_rates_near_two(divisions, extension_errors<3>(divisions));
}

void print(const char* scene, const TransferStatistics& s) {
  std::printf("%s: kept %d, extended %d, extrapolated %d, unreached %d, hidden %d, dropped %d, layers %d, "
              "contested %d\n",
              scene, s.kept, s.extended, s.extrapolated, s.unreached, s.hidden, s.dropped, s.layers, s.contested);
}

TEST(CutTransferVerification, ThinWallCrossesManyCells2d) {
  // 80 steps of 0.4 t: 5.3 cell diameters
  print("2D wall h/6 thick, 80 steps", expect_sides_kept_apart<2>(32, 80, 0.4));
}

TEST(CutTransferVerification, ThinWallCrossesManyCells3d) {
  // 30 steps of 0.5 t: 2.5 cell diameters
  print("3D wall h/6 thick, 30 steps", expect_sides_kept_apart<3>(8, 30, 0.5));
}

TEST(CutTransferVerification, RingStrokePeriodReturnsKeptValues) {
  // the flat design's magnet ring cross-section in (r,z), Φ = 1.06 mm, f = 120 Hz, 48 steps per
  // period on a mesh of h = 0.125 mm: up to 0.55 h per step
  constexpr double mm = 1e-3, stroke = 1.06 * mm, frequency = 120.0;
  constexpr int steps = 48;
  const auto mesh = mesh::structured_simplex_mesh<2>(Point<2>(15 * mm, 20 * mm), Point<2>(27 * mm, 36 * mm), {96, 128});
  auto ring = std::make_shared<levelset::Box<2>>(Point<2>(19.5 * mm, 24 * mm), Point<2>(22.5 * mm, 32 * mm), 1.0 * mm);
  MovingScene<2> scene(mesh, levelset::MovingBody<2>(ring, levelset::axial_stroke_motion<2>(stroke, frequency)));
  std::vector<double> times(steps + 1);
  for (int k = 0; k <= steps; ++k) times[k] = k / (steps * frequency);
  expect_period_returns_kept_values<2>(scene, times, Vector<2>(1.0, 0.0), 1.0);
  print("ring stroke, last step", scene.transfer().statistics());
  // the Nitsche data after the period: ḋ(T) = π f Φ e_z
  EXPECT_NEAR(scene.body().velocity(Point<2>(21 * mm, 24 * mm)).y(), std::numbers::pi * frequency * stroke, 1e-12);
}

}  // namespace
}  // namespace wmbp::cut::test
