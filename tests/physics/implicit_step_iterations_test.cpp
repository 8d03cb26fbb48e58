// The iterations of an implicit step (iterate_implicit_step, unsteady_flow_solver.hpp) on a scalar
// model with a known root: A(x) x = b with A(x) = arctan(x) / x and b = 1/2, root x* = tan(1/2).
//   - Newton's linearisation, F'(x) = 1 / (1 + x^2), converges quadratically from x0 = 0.8 but
//     diverges from x0 = 3 (x1 = -4.49, x2 = 14.0, ...: Newton on arctan diverges for |x0 - x*|
//     beyond about 1.4), so the step must fall back to Picard's and still reach x*;
//   - Picard's linearisation, A(x_k) x_{k+1} = b, contracts with factor |1 - x*/(b (1 + x*^2))| =
//     0.16 at the root and converges from x0 = 3 (x1 = 1.20, x2 = 0.68, ...): no fallback needed;
//   - a solve that fails during Newton's iterations (as a singular one would) falls back as well;
//   - a budget too small for Picard's linear convergence ends in NumericalFailure.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/errors.hpp"
#include "physics/unsteady_flow_solver.hpp"

namespace wmbp::physics {
namespace {

constexpr double b = 0.5;
const double root = std::tan(b);

/// The "linear solves" of the model: the next iterate from x by the slope of the linearisation
/// at x (factorise) or by the kept slope, as corrected_iterate does with a kept factorisation.
struct ScalarModel {
  double kept_slope;
  /// A solve whose result lies farther out fails as a singular or non-finite solve does.
  double failing_beyond = std::numeric_limits<double>::infinity();

  Eigen::VectorXd operator()(const Eigen::VectorXd& iterate, bool factorise, Linearisation linearisation) {
    const double x = iterate[0];
    const double residual = b - std::atan(x);  // rhs - A(x) x, the same for both linearisations
    if (factorise) kept_slope = linearisation == Linearisation::newton ? 1.0 / (1.0 + x * x) : std::atan(x) / x;
    const double next = x + residual / kept_slope;
    if (std::abs(next) > failing_beyond) throw NumericalFailure(0.0, "the model's solve failed");
    return Eigen::VectorXd::Constant(1, next);
  }
};

NonlinearSolverSettings settings(Linearisation linearisation, int max_iterations = 60) {
  return {.linearisation = linearisation, .max_iterations = max_iterations, .tolerance = 1e-12};
}

ImplicitStepIterations iterate_from(double x0, const NonlinearSolverSettings& s, bool keep_factorisation,
                                    Eigen::VectorXd& solution,
                                    double failing_beyond = std::numeric_limits<double>::infinity()) {
  solution = Eigen::VectorXd::Constant(1, x0);
  ScalarModel model{1.0 / (1.0 + x0 * x0), failing_beyond};  // the first solve's factorisation, Newton's at x0
  return iterate_implicit_step(solution, 1, s, keep_factorisation, 0.0,
                               [&](const Eigen::VectorXd& x, bool f, Linearisation l) { return model(x, f, l); });
}

TEST(ImplicitStepIterations, NewtonFromAGoodGuessConvergesWithoutTheFallback) {
  for (const bool keep : {false, true}) {
    Eigen::VectorXd x;
    const ImplicitStepIterations result = iterate_from(0.8, settings(Linearisation::newton), keep, x);
    EXPECT_FALSE(result.picard_fallback) << "keep " << keep;
    EXPECT_NEAR(x[0], root, 1e-11);
    // Newton quadratically; modified Newton (the slope kept from x0) linearly with the factor
    // 1 - F'(x*)/F'(x0) = -0.263, which passes the 0.3 contraction test: 20 iterations to 1e-12.
    EXPECT_LE(result.solves, keep ? 24 : 7);
  }
}

TEST(ImplicitStepIterations, DivergingNewtonFallsBackToPicardAndReachesTheRoot) {
  for (const bool keep : {false, true}) {
    Eigen::VectorXd x;
    const ImplicitStepIterations result = iterate_from(3.0, settings(Linearisation::newton), keep, x);
    EXPECT_TRUE(result.picard_fallback) << "keep " << keep;
    EXPECT_NEAR(x[0], root, 1e-11) << "keep " << keep;
    // Picard's 0.16 per iteration from |x0 - x*| = 2.5 to 1e-12: about 16 iterations, after the
    // few Newton ones that showed the divergence.
    EXPECT_LE(result.solves, 30);
  }
}

TEST(ImplicitStepIterations, AFailingSolveOfNewtonsIterationsFallsBackToPicardToo) {
  // Newton's first iterate from 3 is -4.49: the solve fails there, Picard's never go beyond 3.
  Eigen::VectorXd x;
  const ImplicitStepIterations result = iterate_from(3.0, settings(Linearisation::newton), false, x, 4.0);
  EXPECT_TRUE(result.picard_fallback);
  EXPECT_NEAR(x[0], root, 1e-11);
}

TEST(ImplicitStepIterations, PicardConvergesFromTheFarGuessByItself) {
  Eigen::VectorXd x;
  const ImplicitStepIterations result = iterate_from(3.0, settings(Linearisation::picard), false, x);
  EXPECT_FALSE(result.picard_fallback);
  EXPECT_NEAR(x[0], root, 1e-11);
}

TEST(ImplicitStepIterations, TooSmallABudgetForPicardIsANumericalFailure) {
  Eigen::VectorXd x;
  EXPECT_THROW(iterate_from(3.0, settings(Linearisation::newton, 6), false, x), NumericalFailure);
  EXPECT_THROW(iterate_from(3.0, settings(Linearisation::picard, 6), false, x), NumericalFailure);
}

}  // namespace
}  // namespace wmbp::physics
