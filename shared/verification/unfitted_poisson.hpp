#pragma once
/// The unfitted Poisson problem on a FluidDomain, the verification vehicle of the cut-FEM core:
///   -div grad u = f in Ω_h (the fluid part of the background mesh),
///   u = g on the interface Σ_h, imposed by Nitsche's method (the fluid side of thesis Eq. 3.36),
///   u = g_D on the tagged parts Γ_D of the background boundary, by the same Nitsche terms,
///   grad u . n = q on the rest of the background boundary (zero where q is not given: natural,
///   e.g. the axis r = 0 in axisymmetry or a symmetry plane),
/// discretised with the XFEM P1 dofs of the domain. With Σ = Σ_h ∪ Γ_D (and g = g_D on Γ_D) the
/// bilinear form is
///   a(u, v) = (grad u, grad v)_Ω - (grad u . n, v)_Σ - (u, grad v . n)_Σ + γ/h_K (u, v)_Σ
///           + γ_g Σ_{F in F^g} h_F ([[grad u . n_F]], [[grad v . n_F]])_F,
/// with n the normal out of Ω_h and the ghost penalty of thesis Eq. (3.33) on the facets of cut
/// cells; the right-hand side (f, v)_Ω - (g, grad v . n)_Σ + γ/h_K (g, v)_Σ + (q, v)_{∂Ω \ Γ_D}.
/// The ghost penalty extends the coercivity of the cell terms from the uncut cells to every cut
/// cell, so that the condition number does not depend on how the interface cuts the mesh. All
/// integrals carry the coordinate weight of Coords (2 pi r in axisymmetry).
///
/// Sample use:
///   UnfittedPoisson<fem::Cartesian<2>> poisson(domain, {.nitsche = 20.0, .ghost = 0.1});
///   poisson.assemble({.source = f, .interface_value = g});
///   const Eigen::VectorXd u_h = poisson.solve();
#include "cut/fluid_domain.hpp"
#include "cut/fluid_quadrature.hpp"
#include "fem/coordinates.hpp"
#include "fem/field_functions.hpp"

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <functional>
#include <vector>

namespace wmbp::verification {

using mesh::Index;

/// The penalty parameters [-].
struct PoissonPenalties {
  /// γ of the Nitsche penalty γ/h_K (u - g, v)_Σ, h_K the diameter of the background cell.
  double nitsche = 20.0;
  /// γ_g of the ghost penalty γ_g h_F ([[∂_n u]], [[∂_n v]])_F on F^g; 0 switches it off.
  double ghost = 0.1;
};

template <int dim>
struct PoissonData {
  fem::ScalarField<dim> source;           ///< f [unit of u / m^2]
  fem::ScalarField<dim> interface_value;  ///< g on Σ_h [unit of u]
  /// q(x, n) = grad u . n on the fluid part of the background boundary outside Γ_D, n the outward
  /// normal [unit of u / m]; empty: zero flux everywhere.
  std::function<double(const Point<dim>&, const Vector<dim>&)> boundary_flux;
  /// Facet tags of Γ_D, the background boundary parts with Dirichlet data; empty: none.
  std::vector<int> dirichlet_tags;
  fem::ScalarField<dim> boundary_value;  ///< g_D on Γ_D [unit of u]
};

template <fem::CoordinateSystem Coords>
class UnfittedPoisson {
 public:
  static constexpr int dim = Coords::dimension;

  /// The problem on the current state of `domain` (which must outlive it), with quadrature exact
  /// for degree quadrature_degree on every cell, interface and boundary piece.
  UnfittedPoisson(const cut::FluidDomain<dim>& domain, const PoissonPenalties& penalties, int quadrature_degree = 3);

  /// Assembles matrix and right-hand side; hidden dofs get the equation u = 0.
  void assemble(const PoissonData<dim>& data);

  /// Solves by sparse LU (UMFPACK); throws NumericalFailure for a singular matrix.
  Eigen::VectorXd solve() const;

  const Eigen::SparseMatrix<double>& matrix() const { return matrix_; }
  const Eigen::VectorXd& rhs() const { return rhs_; }
  const cut::FluidQuadrature<dim>& quadrature() const { return quadrature_; }

 private:
  void assemble_cells(const fem::ScalarField<dim>& source);
  void assemble_interface(const fem::ScalarField<dim>& interface_value);
  void assemble_boundary_dirichlet(const PoissonData<dim>& data);
  void assemble_boundary_flux(const PoissonData<dim>& data);
  void assemble_ghost_penalty();

  const cut::FluidDomain<dim>& domain_;
  PoissonPenalties penalties_;
  cut::FluidQuadrature<dim> quadrature_;
  Eigen::SparseMatrix<double> matrix_;
  Eigen::VectorXd rhs_;
};

extern template class UnfittedPoisson<fem::Cartesian<2>>;
extern template class UnfittedPoisson<fem::Axisymmetric>;
extern template class UnfittedPoisson<fem::Cartesian<3>>;

}  // namespace wmbp::verification
