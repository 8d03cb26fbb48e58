#include "verification/annular_plate_reference.hpp"

#include <Eigen/LU>

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace wmbp::verification {
namespace {

using Row = Eigen::RowVector4d;

/// The two rows of edge condition `edge` at x = k r, each scaled by a power of k, acting on the
/// coefficients (A, B, C, E) of J0, Y0, I0, K0. With J0' = -J1, Y0' = -Y1, I0' = I1, K0' = -K1,
/// nabla^2 J0(kr) = -k^2 J0, nabla^2 I0(kr) = k^2 I0 and so on:
///   W' / k                          = (-J1, -Y1, I1, -K1),
///   (W'' + nu W'/r) / (-k^2)        = (J0 - (1-nu) J1/x, Y0 - (1-nu) Y1/x, -(I0 - (1-nu) I1/x), -(K0 + (1-nu) K1/x)),
///   d/dr (nabla^2 W) / k^3          = (J1, Y1, I1, -K1).
std::array<Row, 2> edge_rows(PlateEdge edge, double x, double nu) {
  const double j0 = std::cyl_bessel_j(0.0, x), j1 = std::cyl_bessel_j(1.0, x);
  const double y0 = std::cyl_neumann(0.0, x), y1 = std::cyl_neumann(1.0, x);
  const double i0 = std::cyl_bessel_i(0.0, x), i1 = std::cyl_bessel_i(1.0, x);
  const double k0 = std::cyl_bessel_k(0.0, x), k1 = std::cyl_bessel_k(1.0, x);
  if (edge == PlateEdge::clamped) return {Row(j0, y0, i0, k0), Row(-j1, -y1, i1, -k1)};
  const double c = (1.0 - nu) / x;
  return {Row(j0 - c * j1, y0 - c * y1, -(i0 - c * i1), -(k0 + c * k1)), Row(j1, y1, i1, -k1)};
}

double characteristic_determinant(double ka, double radius_ratio, double nu, PlateEdge inner, PlateEdge outer) {
  Eigen::Matrix4d system;
  const auto at_inner = edge_rows(inner, ka * radius_ratio, nu);
  const auto at_outer = edge_rows(outer, ka, nu);
  system << at_inner[0], at_inner[1], at_outer[0], at_outer[1];
  // The I0 and K0 columns grow and decay like exp(+-k r): rescaling them keeps the determinant's
  // sign (the factors are positive) and its magnitude near one.
  system.col(2) *= std::exp(-ka);
  system.col(3) *= std::exp(ka * radius_ratio);
  return system.determinant();
}

}  // namespace

std::vector<double> annular_plate_eigenvalues(double radius_ratio, double poisson, PlateEdge inner, PlateEdge outer,
                                              int count) {
  if (!(radius_ratio > 0.0 && radius_ratio < 1.0)) throw std::invalid_argument("annular plate: b/a must lie in (0, 1)");
  const auto f = [&](double ka) { return characteristic_determinant(ka, radius_ratio, poisson, inner, outer); };
  std::vector<double> eigenvalues;
  // Consecutive roots are at least of order pi / (1 - b/a) apart in k a; the scan step is far finer.
  const double step = 1e-3 * std::numbers::pi / (1.0 - radius_ratio);
  double low = step, f_low = f(low);
  while (int(eigenvalues.size()) < count) {
    if (low > 1e3) throw std::runtime_error("annular plate: fewer roots than asked below k a = 1000");
    const double high = low + step, f_high = f(high);
    if (std::signbit(f_low) != std::signbit(f_high)) {
      double a = low, b = high, f_a = f_low;
      for (int k = 0; k < 100 && b - a > 1e-14 * b; ++k) {
        const double middle = 0.5 * (a + b), f_middle = f(middle);
        if (std::signbit(f_middle) == std::signbit(f_a)) {
          a = middle;
          f_a = f_middle;
        } else {
          b = middle;
        }
      }
      const double ka = 0.5 * (a + b);
      eigenvalues.push_back(ka * ka);
    }
    low = high;
    f_low = f_high;
  }
  return eigenvalues;
}

}  // namespace wmbp::verification
