#pragma once
/// Linear isotropic elastic material of a structure (thesis §3.1, Hooke's law below Eq. 3.2):
///   sigma(d) = lambda (div d) I + 2 mu D(d),
/// with the Lamé parameters lambda, mu and the density rho. Young's modulus and Poisson's ratio
///   E = mu (3 lambda + 2 mu) / (lambda + mu),  nu = lambda / (2 (lambda + mu)).
/// Optionally viscoelastic of Kelvin–Voigt type, sigma(d) + tau sigma(d'), with the retardation time
/// tau (the thesis's membrane is purely elastic, tau = 0): the damping matrix is C = tau K, every
/// mode of angular frequency omega gets the damping ratio tau omega / 2, and at a driving frequency
/// omega the material's loss factor is eta = tau omega.
namespace wmbp::structure {

struct ElasticMaterial {
  double density = 0.0;  ///< rho [kg/m^3]
  double lambda = 0.0;   ///< first Lamé parameter [Pa]
  double mu = 0.0;       ///< shear modulus, second Lamé parameter [Pa]
  double retardation_time = 0.0;  ///< Kelvin–Voigt tau [s], >= 0

  /// The material of Young's modulus E [Pa], Poisson's ratio nu (< 0.5) and density rho [kg/m^3].
  static ElasticMaterial from_young_poisson(double young, double poisson, double density) {
    return {density, young * poisson / ((1.0 + poisson) * (1.0 - 2.0 * poisson)), young / (2.0 * (1.0 + poisson))};
  }

  /// The flat-design membrane of thesis Table 4.3: rho = 1125 kg/m^3, lambda = 2772 MPa,
  /// mu = 56.6 MPa, i.e. E = 168.7 MPa and nu = 0.490: nearly incompressible.
  static ElasticMaterial membrane() { return {1125.0, 2772e6, 56.6e6}; }

  /// E [Pa].
  double young() const { return mu * (3.0 * lambda + 2.0 * mu) / (lambda + mu); }
  /// nu [1].
  double poisson() const { return lambda / (2.0 * (lambda + mu)); }

  /// The material whose plane-strain forms (Cartesian<2>, where eps_zz = 0) give plane stress
  /// (sigma_zz = 0) for this one: lambda* = 2 lambda mu / (lambda + 2 mu), mu unchanged.
  ElasticMaterial plane_stress() const {
    return {density, 2.0 * lambda * mu / (lambda + 2.0 * mu), mu, retardation_time};
  }
};

}  // namespace wmbp::structure
