#pragma once
/// The Womersley solution (Womersley 1955, J. Physiol. 127:553) of fully developed oscillatory flow
/// in a rigid pipe of radius R driven by the axial pressure gradient −∂p/∂z = Re(A e^{iωt}):
///   u_z(r, t) = Re{ A / (i ρ ω) [1 − J0(Λ r/R) / J0(Λ)] e^{iωt} },
///   Q(t)      = Re{ A π R² / (i ρ ω) [1 − 2 J1(Λ) / (Λ J0(Λ))] e^{iωt} },
/// with Λ = i^{3/2} α and the Womersley number α = R sqrt(ρ ω / μ). It solves the Navier-Stokes
/// equations exactly, since (u . grad) u = 0 for a unidirectional flow independent of z. For α → 0
/// Q tends to the quasi-static Hagen-Poiseuille rate π R⁴ A / (8 μ).
#include <complex>

namespace wmbp::verification {

/// J_n(z) for complex z by its power series (Abramowitz & Stegun 9.1.10),
///   J_n(z) = Σ_k (−1)^k (z/2)^{2k+n} / (k! (k+n)!),
/// which converges for every z; for |z| <= 10 the largest term is below 1e4 times the sum, so the
/// series keeps about twelve digits: ample for α <= 10.
std::complex<double> bessel_j(int order, std::complex<double> z);

struct WomersleyFlow {
  double radius;                            ///< R [m]
  double density;                           ///< rho [kg/m^3]
  double viscosity;                         ///< mu [Pa s]
  double omega;                             ///< angular frequency [rad/s]
  std::complex<double> gradient_amplitude;  ///< A of −∂p/∂z = Re(A e^{iωt}) [Pa/m]

  double womersley_number() const;
  /// The complex amplitude of the axial velocity at radius r [m/s].
  std::complex<double> velocity_amplitude(double r) const;
  /// The complex amplitude of the flow rate [m^3/s].
  std::complex<double> flow_rate_amplitude() const;
  double velocity(double r, double time_s) const;
  double flow_rate(double time_s) const;
};

}  // namespace wmbp::verification
