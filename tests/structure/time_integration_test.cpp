// Time integration of the structure: a standing compression wave driven by a moving boundary
// (prescribed motion of one end, sliding supports on the sides) against its exact solution, with
// Newmark's second and the backward scheme's first order in time; energy conservation of Newmark
// and monotone dissipation of the backward scheme in axisymmetry and 3D; a scheme restored from the
// level() of another goes on exactly as the one that never stopped (a checkpoint).
#include "mesh/structured_mesh.hpp"
#include "structure/elastic_structure.hpp"
#include "support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

namespace wmbp::structure::testing {
namespace {

const ElasticMaterial material = ElasticMaterial::from_young_poisson(1.0e6, 0.3, 1000.0);

/// A strip [0, L] x [0, H] with u_y = 0 on the sides y = 0, H, u_x = 0 at x = 0 and
/// u_x = A sin(omega t) at x = L: a 1D compression wave in a Kelvin–Voigt material of retardation
/// time tau, rho u_tt = (lambda + 2 mu) (u_xx + tau u_xxt), whose periodic solution is
///   u_x(x, t) = Re[-i A sin(kappa x) / sin(kappa L) e^{i omega t}],
///   kappa = (omega / c) / sqrt(1 + i omega tau),  c = sqrt((lambda + 2 mu) / rho)
/// (real kappa = k and u_x = A sin(k x) / sin(k L) sin(omega t) when tau = 0), started from its own
/// initial state.
struct DrivenStrip {
  static constexpr double length = 1.0, height = 0.1, amplitude = 1e-3;
  double wave_speed = std::sqrt((material.lambda + 2.0 * material.mu) / material.density);
  double omega;
  double tau;
  std::complex<double> kappa;

  /// kL = omega L / c; the default 1.5 is below the first resonance pi.
  explicit DrivenStrip(double kL = 1.5, double retardation_time = 0.0)
      : omega(kL * wave_speed / length),
        tau(retardation_time),
        kappa(omega / wave_speed / std::sqrt(std::complex<double>(1.0, omega * tau))) {}

  std::complex<double> shape(double x) const {
    return std::complex<double>(0.0, -amplitude) * std::sin(kappa * x) / std::sin(kappa * length);
  }
  double exact(double x, double t) const { return std::real(shape(x) * std::polar(1.0, omega * t)); }
  double exact_velocity(double x, double t) const {
    return std::real(std::complex<double>(0.0, omega) * shape(x) * std::polar(1.0, omega * t));
  }
};

/// The strip on its mesh, its right end driven, starting with the exact solution's state.
struct DrivenStripStructure {
  DrivenStrip strip;
  mesh::SimplexMesh<2> mesh = mesh::structured_simplex_mesh<2>({0.0, 0.0}, {strip.length, strip.height}, {40, 2});
  ElasticStructure<2> structure;

  explicit DrivenStripStructure(DrivenStrip driven = DrivenStrip())
      : strip(driven),
        structure(mesh, viscoelastic(strip.tau),
                  {held<2>("left", {true, false}), held<2>("bottom", {false, true}), held<2>("top", {false, true}),
                   PrescribedMotion<2>{"right", {true, false}, [omega = strip.omega](const Point<2>&, double t) {
                                         return Vector<2>(DrivenStrip::amplitude * std::sin(omega * t), 0.0);
                                       }}}) {}

  static ElasticMaterial viscoelastic(double tau) {
    ElasticMaterial damped = material;
    damped.retardation_time = tau;
    return damped;
  }
  StructureState initial_state() const {
    StructureState initial = structure.at_rest(0.0);
    initial.displacement = interpolate_displacement<2>(structure.dofs(), [&](const Point<2>& x) {
      return Vector<2>(strip.exact(x[0], 0.0), 0.0);
    });
    initial.velocity = interpolate_displacement<2>(structure.dofs(), [&](const Point<2>& x) {
      return Vector<2>(strip.exact_velocity(x[0], 0.0), 0.0);
    });
    return initial;
  }
};

template <template <int> class Scheme>
double driven_strip_error(int steps_per_period, DrivenStrip strip_driven = DrivenStrip()) {
  const DrivenStripStructure scene(strip_driven);
  const DrivenStrip& strip = scene.strip;
  const double omega = strip.omega;
  const ElasticStructure<2>& structure = scene.structure;
  const StructureState initial = scene.initial_state();
  const double period = 2.0 * std::numbers::pi / omega;
  Scheme<2> scheme(structure.matrices(), structure.motion(), period / steps_per_period, initial);
  // a quarter period: the displacement is at its maximum
  for (int n = 0; n < steps_per_period / 4; ++n) scheme.step();
  const Eigen::VectorXd exact = interpolate_displacement<2>(structure.dofs(), [&](const Point<2>& x) {
    return Vector<2>(strip.exact(x[0], scheme.state().time), 0.0);
  });
  return (scheme.state().displacement - exact).template lpNorm<Eigen::Infinity>() / exact.template lpNorm<Eigen::Infinity>();
}

TEST(StructureTimeIntegration, NewmarkIsSecondOrderWithMovingBoundary) {
  const double coarse = driven_strip_error<NewmarkScheme>(32), fine = driven_strip_error<NewmarkScheme>(64);
  std::printf("Newmark driven strip: error %.3e (T/32), %.3e (T/64)\n", coarse, fine);
  EXPECT_LT(fine, 5e-3);
  EXPECT_NEAR(std::log2(coarse / fine), 2.0, 0.15);
}

TEST(StructureTimeIntegration, KelvinVoigtDampingNearResonanceWithNewmarkAndTheBackwardScheme) {
  // kL = 3 is close to the first resonance pi, where a loss factor omega tau = 0.2 halves the
  // amplitude of the elastic strip: the damping C = tau K must enter with its exact weight.
  const DrivenStrip damped(3.0, 0.2 / DrivenStrip(3.0).omega), elastic(3.0);
  EXPECT_LT(std::abs(damped.shape(damped.length / 2)), 0.6 * std::abs(elastic.shape(elastic.length / 2)));
  const double coarse = driven_strip_error<NewmarkScheme>(64, damped), fine = driven_strip_error<NewmarkScheme>(128, damped);
  const double backward_coarse = driven_strip_error<BackwardScheme>(256, damped),
               backward_fine = driven_strip_error<BackwardScheme>(512, damped);
  std::printf("damped strip near resonance: Newmark error %.3e (T/64), %.3e (T/128); backward %.3e (T/256), %.3e (T/512)\n",
              coarse, fine, backward_coarse, backward_fine);
  EXPECT_LT(fine, 5e-3);
  EXPECT_NEAR(std::log2(coarse / fine), 2.0, 0.2);
  EXPECT_NEAR(std::log2(backward_coarse / backward_fine), 1.0, 0.2);
}

TEST(StructureTimeIntegration, BackwardSchemeIsFirstOrderWithMovingBoundary) {
  const double coarse = driven_strip_error<BackwardScheme>(128), fine = driven_strip_error<BackwardScheme>(256);
  std::printf("backward driven strip: error %.3e (T/128), %.3e (T/256)\n", coarse, fine);
  EXPECT_NEAR(std::log2(coarse / fine), 1.0, 0.15);
}

/// The driven strip stepped 8 times, and stepped 4 times, saved, restored into a scheme started
/// elsewhere (at rest) and stepped 4 more: the largest difference of d, v, a relative to |d|.
template <template <int> class Scheme>
double restored_strip_difference() {
  const DrivenStripStructure scene;
  const DrivenStrip& strip = scene.strip;
  const double omega = strip.omega;
  const ElasticStructure<2>& structure = scene.structure;
  const StructureState initial = scene.initial_state();
  const double dt = 2.0 * std::numbers::pi / omega / 32;
  Scheme<2> through(structure.matrices(), structure.motion(), dt, initial);
  Scheme<2> stopped(structure.matrices(), structure.motion(), dt, initial);
  for (int n = 0; n < 8; ++n) through.step();
  for (int n = 0; n < 4; ++n) stopped.step();
  Scheme<2> resumed(structure.matrices(), structure.motion(), dt, structure.at_rest(0.0));
  resumed.restore(stopped.level());
  for (int n = 0; n < 4; ++n) resumed.step();
  const StructureState &a = through.state(), &b = resumed.state();
  EXPECT_DOUBLE_EQ(a.time, b.time);
  const double scale = a.displacement.norm();
  return std::max({(a.displacement - b.displacement).norm() / scale, (a.velocity - b.velocity).norm() * dt / scale,
                   (a.acceleration - b.acceleration).norm() * dt * dt / scale});
}

TEST(StructureTimeIntegration, RestoredSchemesGoOnAsTheOnesThatNeverStopped) {
  EXPECT_LT(restored_strip_difference<NewmarkScheme>(), 1e-13);
  EXPECT_LT(restored_strip_difference<BackwardScheme>(), 1e-13);
  const DrivenStrip strip;
  const auto mesh = mesh::structured_simplex_mesh<2>({0.0, 0.0}, {strip.length, strip.height}, {4, 1});
  const ElasticStructure<2> small(mesh, material, {held<2>("left", {true, true})});
  BackwardScheme<2> backward(small.matrices(), small.motion(), 1e-3, small.at_rest(0.0));
  SchemeLevel without_previous = backward.level();
  without_previous.previous_displacement.resize(0);
  EXPECT_THROW(backward.restore(without_previous), std::invalid_argument);
}

TEST(StructureTimeIntegration, SlowHolderMotionCarriesTheAxisymmetricPlateRigidly) {
  // an annular plate driven at its outer edge by the holder motion phi(t) = Phi/2 sin(2 pi f t) e_z
  // (thesis Eq. 3.4) far below its first resonance follows rigidly, up to O((f / f_1)^2)
  const auto mesh = mesh::structured_simplex_mesh<2>({5e-3, 0.0}, {10e-3, 1e-3}, {10, 2});
  const double half_stroke = 0.5e-3;
  const ElasticStructure<2, fem::Axisymmetric> clamped_plate(mesh, material, {clamped<2>("right")});
  const double frequency = clamped_plate.modes(1).frequency(0) / 50.0;
  const double omega = 2.0 * std::numbers::pi * frequency;
  const ElasticStructure<2, fem::Axisymmetric> plate(
      mesh, material, {translated<2>("right", [=](double t) { return Vector<2>(0.0, half_stroke * std::sin(omega * t)); })});
  auto initial = plate.at_rest(0.0);
  initial.velocity = interpolate_displacement<2>(plate.dofs(), [=](const Point<2>&) { return Vector<2>(0.0, half_stroke * omega); });
  NewmarkScheme<2> newmark(plate.matrices(), plate.motion(), 0.25 / frequency / 100, initial);
  for (int n = 0; n < 100; ++n) newmark.step();
  EXPECT_NEAR(newmark.state().time * frequency, 0.25, 1e-12);
  const Eigen::VectorXd rigid = interpolate_displacement<2>(plate.dofs(), [=](const Point<2>&) { return Vector<2>(0.0, half_stroke); });
  EXPECT_LT((newmark.state().displacement - rigid).lpNorm<Eigen::Infinity>(), 1e-2 * half_stroke);
}

/// Energy after each of `steps` steps from rest with the initial displacement `initial`.
template <template <int> class Scheme, int dim, class Coords>
std::vector<double> energy_history(const ElasticStructure<dim, Coords>& structure,
                                   const std::function<Vector<dim>(const Point<dim>&)>& initial, int steps) {
  auto state = structure.at_rest(0.0);
  state.displacement = interpolate_displacement<dim>(structure.dofs(), initial);
  for (const Index dof : structure.motion().dofs()) state.displacement[dof] = 0.0;
  const double period = 1.0 / structure.modes(1).frequency(0);
  Scheme<dim> scheme(structure.matrices(), structure.motion(), period / 20, state);
  std::vector<double> energy{mechanical_energy(structure.matrices(), scheme.state()).total()};
  for (int n = 0; n < steps; ++n) {
    scheme.step();
    energy.push_back(mechanical_energy(structure.matrices(), scheme.state()).total());
  }
  return energy;
}

template <int dim, class Coords>
void expect_newmark_conserves_and_backward_dissipates(const ElasticStructure<dim, Coords>& structure,
                                                      const std::function<Vector<dim>(const Point<dim>&)>& initial) {
  const auto newmark = energy_history<NewmarkScheme>(structure, initial, 200);
  for (const double energy : newmark) EXPECT_NEAR(energy / newmark.front(), 1.0, 1e-10);
  const auto backward = energy_history<BackwardScheme>(structure, initial, 200);
  for (std::size_t n = 1; n < backward.size(); ++n) EXPECT_LE(backward[n], backward[n - 1] * (1.0 + 1e-13));
  EXPECT_LT(backward.back(), 0.9 * backward.front());
}

TEST(StructureTimeIntegration, EnergyAxisymmetricRing) {
  // a thick ring r in [0.5, 1], z in [0, 0.4], clamped at its bottom, with a P1 mesh too
  const auto mesh = mesh::structured_simplex_mesh<2>({0.5, 0.0}, {1.0, 0.4}, {5, 4});
  for (const int degree : {1, 2}) {
    const ElasticStructure<2, fem::Axisymmetric> ring(mesh, material, {clamped<2>("bottom")}, degree);
    expect_newmark_conserves_and_backward_dissipates<2, fem::Axisymmetric>(
        ring, [](const Point<2>& x) { return Vector<2>(1e-3 * x[1] * x[1], 2e-3 * x[0] * x[1]); });
  }
}

TEST(StructureTimeIntegration, EnergyAxisymmetricDiscOnTheAxis) {
  // a disc touching the axis, u_r = 0 held there, clamped at its rim
  const auto mesh = mesh::structured_simplex_mesh<2>({0.0, 0.0}, {1.0, 0.2}, {6, 2});
  const ElasticStructure<2, fem::Axisymmetric> disc(mesh, material, {clamped<2>("right")});
  expect_newmark_conserves_and_backward_dissipates<2, fem::Axisymmetric>(
      disc, [](const Point<2>& x) { return Vector<2>(1e-3 * x[0], 1e-3 * (1.0 - x[0] * x[0])); });
}

TEST(StructureTimeIntegration, EnergySpatialBlock) {
  const auto mesh = mesh::structured_simplex_mesh<3>({0.0, 0.0, 0.0}, {1.0, 0.3, 0.3}, {4, 1, 1});
  const ElasticStructure<3> block(mesh, material, {clamped<3>("left")});
  expect_newmark_conserves_and_backward_dissipates<3, fem::Cartesian<3>>(
      block, [](const Point<3>& x) { return Vector<3>(0.0, 1e-3 * x[0] * x[0], 5e-4 * x[0]); });
}

}  // namespace
}  // namespace wmbp::structure::testing
