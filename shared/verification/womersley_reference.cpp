#include "verification/womersley_reference.hpp"

#include <cmath>
#include <numbers>

namespace wmbp::verification {
namespace {

using Complex = std::complex<double>;
constexpr Complex i_unit{0.0, 1.0};

/// i^{3/2} = e^{3πi/4}.
const Complex i_three_halves = std::polar(1.0, 0.75 * std::numbers::pi);

}  // namespace

Complex bessel_j(int order, Complex z) {
  const Complex half = 0.5 * z, half_squared = half * half;
  Complex term = std::pow(half, order);
  for (int k = 1; k <= order; ++k) term /= double(k);
  Complex sum = term;
  for (int k = 1; k < 200; ++k) {
    term *= -half_squared / (double(k) * double(k + order));
    sum += term;
    if (std::abs(term) <= 1e-17 * std::abs(sum)) break;
  }
  return sum;
}

double WomersleyFlow::womersley_number() const { return radius * std::sqrt(density * omega / viscosity); }

Complex WomersleyFlow::velocity_amplitude(double r) const {
  const Complex lambda = i_three_halves * womersley_number();
  return gradient_amplitude / (i_unit * density * omega) *
         (1.0 - bessel_j(0, lambda * (r / radius)) / bessel_j(0, lambda));
}

Complex WomersleyFlow::flow_rate_amplitude() const {
  const Complex lambda = i_three_halves * womersley_number();
  return gradient_amplitude * std::numbers::pi * radius * radius / (i_unit * density * omega) *
         (1.0 - 2.0 * bessel_j(1, lambda) / (lambda * bessel_j(0, lambda)));
}

double WomersleyFlow::velocity(double r, double time_s) const {
  return (velocity_amplitude(r) * std::exp(i_unit * (omega * time_s))).real();
}

double WomersleyFlow::flow_rate(double time_s) const {
  return (flow_rate_amplitude() * std::exp(i_unit * (omega * time_s))).real();
}

}  // namespace wmbp::verification
