// Velocities of rigidly moving bodies, the Nitsche data of the moving interface: the pump's axial
// stroke (thesis Eq. 3.4) against its analytic velocity, rotations differentiated numerically
// against v = ċ + ω × (x − c), and the transport identity ∂φ/∂t + v · ∇φ = 0 of a rigid motion.
#include "levelset/motion_laws.hpp"
#include "levelset/moving_body.hpp"
#include "levelset/shapes.hpp"
#include "test_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace wmbp::levelset {
namespace {

constexpr double mm = 1e-3;
constexpr double pi = std::numbers::pi;

template <int dim>
void expect_axial_stroke() {
  // operating point of the thesis: Φ = 1.06 mm, f = 120 Hz
  constexpr double stroke = 1.06 * mm, frequency = 120.0;
  auto ring_at_rest = std::make_shared<Ball<dim>>(Point<dim>::Constant(20 * mm), 2 * mm);
  MovingBody<dim> ring(ring_at_rest, axial_stroke_motion<dim>(stroke, frequency));
  const auto points = testing::random_points<dim>(Point<dim>::Constant(15 * mm), Point<dim>::Constant(25 * mm), 50, 7);
  for (const double t : {0.0, 1.0 / 480, 1.3e-3, 1.0 / 240, 5.9e-3}) {
    ring.set_time(t);
    const Vector<dim> axis = Vector<dim>::Unit(dim - 1);
    const Vector<dim> d = stroke / 2 * std::sin(2 * pi * frequency * t) * axis;
    const Vector<dim> v = pi * frequency * stroke * std::cos(2 * pi * frequency * t) * axis;
    EXPECT_NEAR((ring.placement().translation() - d).norm(), 0.0, 1e-18);
    EXPECT_TRUE(ring.placement().linear().isIdentity(0.0));
    for (const auto& x : points) {
      EXPECT_NEAR((ring.velocity(x) - v).norm(), 0.0, 1e-15);
      EXPECT_NEAR(ring.value(x), ring_at_rest->value(x - d), 1e-15);
    }
  }
  // the peak velocity π f Φ = 0.40 m/s at t = 0
  ring.set_time(0.0);
  EXPECT_NEAR(ring.velocity(Point<dim>::Zero())[dim - 1], pi * 120.0 * 1.06e-3, 1e-15);
  EXPECT_THROW(axial_stroke_motion<dim>(stroke, 0.0), std::invalid_argument);
  EXPECT_THROW(axial_stroke_motion<dim>(-stroke, frequency), std::invalid_argument);
}

TEST(LevelSetMotionStroke, AxialStrokeHasItsAnalyticVelocity2d) { expect_axial_stroke<2>(); }
TEST(LevelSetMotionStroke, AxialStrokeHasItsAnalyticVelocity3d) { expect_axial_stroke<3>(); }

TEST(LevelSetMotionStroke, DifferencedStrokeMatchesTheAnalyticRate) {
  // the same law without its rate: the fourth-order difference at the default step
  constexpr double stroke = 1.06 * mm, frequency = 120.0;
  const PrescribedMotion<2> motion = axial_stroke_motion<2>(stroke, frequency);
  const MotionRateLaw<2> differenced = differentiated_motion<2>(motion.placement);
  for (const double t : {0.0, 7e-4, 1.0 / 480, 3.3e-3}) {
    const double exact = motion.rate(t).translation_rate.y();
    EXPECT_NEAR(differenced(t).translation_rate.y(), exact, 1e-11 * pi * frequency * stroke) << t;
    EXPECT_NEAR(differenced(t).translation_rate.x(), 0.0, 1e-15);
    EXPECT_NEAR(differenced(t).spin.norm(), 0.0, 1e-12);
  }
  EXPECT_THROW(differentiated_motion<2>(motion.placement, 0.0), std::invalid_argument);
}

TEST(LevelSetMotionRotation, TurningPlateHasRigidBodyVelocity2d) {
  // a plate turning about the moving point c(t) = (0.3 t, 0.1 sin t) at θ(t) = 2 t + 0.5 t²:
  // v(x) = ċ + θ̇ e_z × (x − c), the placement given without its rate (differenced)
  auto plate = std::make_shared<Box<2>>(Point<2>(-0.4, -0.05), Point<2>(0.4, 0.05));
  const auto centre = [](double t) { return Vector<2>(0.3 * t, 0.1 * std::sin(t)); };
  MovingBody<2> turning(plate, [&](double t) {
    return RigidMotion<2>(Eigen::Translation2d(centre(t)) * Eigen::Rotation2Dd(2 * t + 0.5 * t * t));
  });
  for (const double t : {0.0, 0.4, 1.7}) {
    turning.set_time(t);
    const Vector<2> centre_rate(0.3, 0.1 * std::cos(t));
    const double omega = 2 + t;
    for (const auto& x : testing::random_points<2>({-1, -1}, {1, 1}, 40, 3)) {
      const Vector<2> r = x - centre(t);
      const Vector<2> expected = centre_rate + omega * Vector<2>(-r.y(), r.x());
      EXPECT_LT((turning.velocity(x) - expected).norm(), 1e-9) << t;
    }
    EXPECT_NEAR(turning.rate().spin(1, 0), omega, 1e-9);
  }
}

TEST(LevelSetMotionRotation, TumblingBoxHasRigidBodyVelocity3d) {
  // rotation about a fixed tilted axis a at θ(t) = sin(3t), after a translation (t, t², 0):
  // ω = θ̇ a; the analytic rate given through PrescribedMotion and the differenced one agree
  auto box = std::make_shared<Box<3>>(Point<3>(-0.3, -0.2, -0.1), Point<3>(0.3, 0.2, 0.1), 0.05);
  const Vector<3> axis = Vector<3>(1.0, 2.0, 2.0) / 3.0;
  const MotionLaw<3> placement = [axis](double t) {
    return RigidMotion<3>(Eigen::Translation3d(t, t * t, 0.0) * Eigen::AngleAxisd(std::sin(3 * t), axis));
  };
  const MotionRateLaw<3> rate = [axis](double t) {
    return RigidMotionRate<3>{.translation_rate = Vector<3>(1.0, 2 * t, 0.0),
                              .spin = spin_matrix(Vector<3>(3 * std::cos(3 * t) * axis))};
  };
  MovingBody<3> analytic(box, {placement, rate});
  MovingBody<3> differenced(box, placement);
  for (const double t : {0.0, 0.25, 1.1}) {
    analytic.set_time(t);
    differenced.set_time(t);
    const Vector<3> c(t, t * t, 0.0), omega = 3 * std::cos(3 * t) * axis;
    for (const auto& x : testing::random_points<3>(Point<3>::Constant(-1), Point<3>::Constant(1), 40, 5)) {
      const Vector<3> expected = Vector<3>(1.0, 2 * t, 0.0) + omega.cross(x - c);
      EXPECT_LT((analytic.velocity(x) - expected).norm(), 1e-14);
      EXPECT_LT((differenced.velocity(x) - expected).norm(), 1e-9);
    }
  }
}

TEST(LevelSetMotionRotation, LevelSetIsTransportedByTheVelocity) {
  // a rigid motion carries φ: ∂φ/∂t + v · ∇φ = 0 wherever φ is smooth (here a ball off its centre)
  auto ball = std::make_shared<Ball<3>>(Point<3>(0.2, 0.0, 0.1), 0.3);
  MovingBody<3> body(ball, [](double t) {
    return RigidMotion<3>(Eigen::Translation3d(0.1 * t, 0.0, -0.2 * t) *
                          Eigen::AngleAxisd(1.5 * t, Vector<3>(0.0, 0.6, 0.8)));
  });
  constexpr double t = 0.7, dt = 1e-5;
  const auto points = testing::random_points<3>(Point<3>::Constant(-1), Point<3>::Constant(1), 60, 11);
  std::vector<double> before(points.size()), after(points.size());
  body.set_time(t - dt);
  body.values(points, before);
  body.set_time(t + dt);
  body.values(points, after);
  body.set_time(t);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double time_derivative = (after[i] - before[i]) / (2 * dt);
    EXPECT_NEAR(time_derivative + body.velocity(points[i]).dot(body.gradient(points[i])), 0.0, 1e-8);
  }
}

TEST(LevelSetMotionRotation, RejectsARateThatIsNotASpin) {
  auto ball = std::make_shared<Ball<2>>(Point<2>::Zero(), 1.0);
  const MotionLaw<2> resting = [](double) { return RigidMotion<2>::Identity(); };
  const MotionRateLaw<2> stretching = [](double) {
    return RigidMotionRate<2>{.spin = Eigen::Matrix2d::Identity()};
  };
  EXPECT_THROW(MovingBody<2>(ball, resting, stretching), std::invalid_argument);
}

}  // namespace
}  // namespace wmbp::levelset
