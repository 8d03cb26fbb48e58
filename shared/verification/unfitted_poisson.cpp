#include "verification/unfitted_poisson.hpp"

#include "cut/fluid_sparsity.hpp"
#include "fem/cell_values.hpp"
#include "fem/direct_solver.hpp"
#include "fem/facet_values.hpp"

#include <algorithm>

namespace wmbp::verification {
namespace {

template <int dim>
fem::BlockLayout scalar_layout(const cut::FluidDomain<dim>& domain) {
  return {domain.n_dofs(), 1};
}

template <int dim>
bool is_dirichlet(const PoissonData<dim>& data, int tag) {
  return std::ranges::find(data.dirichlet_tags, tag) != data.dirichlet_tags.end();
}

/// Nitsche's terms of u = g, thesis Eq. (3.36) on the fluid side, at the points of `values`
/// (reinitialised on a piece of Σ_h or Γ_D), outward(q) the unit normal out of Ω_h at point q:
/// added to the cell's matrix and load.
template <int dim, fem::CoordinateSystem Coords, class Outward>
void add_nitsche_terms(const fem::CellValues<dim, 1, Coords>& values, double penalty, Outward outward,
                       const fem::ScalarField<dim>& g, Eigen::Matrix<double, dim + 1, dim + 1>& local,
                       Eigen::Matrix<double, dim + 1, 1>& load) {
  for (int q = 0; q < values.n_points(); ++q) {
    const Eigen::Matrix<double, dim + 1, 1> normal_derivatives = values.gradients(q) * outward(q);
    const auto& phi = values.values(q);
    local += values.JxW(q) * (penalty * phi * phi.transpose() - phi * normal_derivatives.transpose() -
                              normal_derivatives * phi.transpose());
    load += values.JxW(q) * g(values.point(q)) * (penalty * phi - normal_derivatives);
  }
}

}  // namespace

template <fem::CoordinateSystem Coords>
UnfittedPoisson<Coords>::UnfittedPoisson(const cut::FluidDomain<dim>& domain, const PoissonPenalties& penalties,
                                         int quadrature_degree)
    : domain_(domain), penalties_(penalties), quadrature_(quadrature_degree) {
  quadrature_.rebuild(domain_);
  fem::SparsityBuilder pattern(domain_.n_dofs());
  cut::couple_active_cells(pattern, domain_, scalar_layout(domain_));
  cut::couple_fluid_facets(pattern, domain_, scalar_layout(domain_), cut::FluidFacetSet::ghost_penalty);
  matrix_ = pattern.build();
}

template <fem::CoordinateSystem Coords>
void UnfittedPoisson<Coords>::assemble(const PoissonData<dim>& data) {
  matrix_.coeffs().setZero();
  rhs_ = Eigen::VectorXd::Zero(domain_.n_dofs());
  assemble_cells(data.source);
  assemble_interface(data.interface_value);
  assemble_boundary_dirichlet(data);
  assemble_boundary_flux(data);
  if (penalties_.ghost > 0.0) assemble_ghost_penalty();
  cut::pin_hidden_dofs(matrix_, rhs_, domain_, scalar_layout(domain_));
}

template <fem::CoordinateSystem Coords>
void UnfittedPoisson<Coords>::assemble_cells(const fem::ScalarField<dim>& source) {
  fem::CellValues<dim, 1, Coords> values(quadrature_.degree());
  fem::MatrixAssembler assembler(matrix_);
  for (cut::ActiveIndex a = 0; a < domain_.n_active(); ++a) {
    quadrature_.reinit_on_fluid(values, a);
    Eigen::Matrix<double, dim + 1, dim + 1> local = Eigen::Matrix<double, dim + 1, dim + 1>::Zero();
    Eigen::Matrix<double, dim + 1, 1> load = Eigen::Matrix<double, dim + 1, 1>::Zero();
    for (int q = 0; q < values.n_points(); ++q) {
      local += values.JxW(q) * values.gradients(q) * values.gradients(q).transpose();
      load += values.JxW(q) * source(values.point(q)) * values.values(q);
    }
    assembler.add(domain_.cell_dofs(a), local);
    fem::add_local_vector(rhs_, domain_.cell_dofs(a), load);
  }
}

template <fem::CoordinateSystem Coords>
void UnfittedPoisson<Coords>::assemble_interface(const fem::ScalarField<dim>& interface_value) {
  fem::CellValues<dim, 1, Coords> values(quadrature_.degree());
  fem::MatrixAssembler assembler(matrix_);
  for (const cut::InterfacePoints<dim>& piece : quadrature_.interface()) {
    const Index cell = domain_.active_cell(piece.active).cell;
    values.reinit(domain_.mesh(), cell, piece.rule);
    // Nitsche, thesis Eq. (3.36) on the fluid side: penalty γ/h_K with h_K of the background cell
    const double penalty = penalties_.nitsche / domain_.mesh().cell_diameter(cell);
    Eigen::Matrix<double, dim + 1, dim + 1> local = Eigen::Matrix<double, dim + 1, dim + 1>::Zero();
    Eigen::Matrix<double, dim + 1, 1> load = Eigen::Matrix<double, dim + 1, 1>::Zero();
    add_nitsche_terms(values, penalty, [&](int q) -> Vector<dim> { return -piece.normals[q]; }, interface_value, local,
                      load);
    assembler.add(domain_.cell_dofs(piece.active), local);
    fem::add_local_vector(rhs_, domain_.cell_dofs(piece.active), load);
  }
}

template <fem::CoordinateSystem Coords>
void UnfittedPoisson<Coords>::assemble_boundary_dirichlet(const PoissonData<dim>& data) {
  if (data.dirichlet_tags.empty()) return;
  fem::CellValues<dim, 1, Coords> values(quadrature_.degree());
  fem::MatrixAssembler assembler(matrix_);
  for (const cut::BoundaryPiece<dim>& piece : quadrature_.boundary()) {
    if (!is_dirichlet(data, piece.tag)) continue;
    const Index cell = domain_.active_cell(piece.active).cell;
    values.reinit(domain_.mesh(), cell, piece.rule);
    // γ/h_K as on Σ_h; the parts of cut cells on Γ_D rely on the ghost penalty as there
    const double penalty = penalties_.nitsche / domain_.mesh().cell_diameter(cell);
    Eigen::Matrix<double, dim + 1, dim + 1> local = Eigen::Matrix<double, dim + 1, dim + 1>::Zero();
    Eigen::Matrix<double, dim + 1, 1> load = Eigen::Matrix<double, dim + 1, 1>::Zero();
    add_nitsche_terms(values, penalty, [&](int) { return piece.outward_normal; }, data.boundary_value, local, load);
    assembler.add(domain_.cell_dofs(piece.active), local);
    fem::add_local_vector(rhs_, domain_.cell_dofs(piece.active), load);
  }
}

template <fem::CoordinateSystem Coords>
void UnfittedPoisson<Coords>::assemble_boundary_flux(const PoissonData<dim>& data) {
  if (!data.boundary_flux) return;
  fem::CellValues<dim, 1, Coords> values(quadrature_.degree());
  for (const cut::BoundaryPiece<dim>& piece : quadrature_.boundary()) {
    if (is_dirichlet(data, piece.tag)) continue;
    values.reinit(domain_.mesh(), domain_.active_cell(piece.active).cell, piece.rule);
    Eigen::Matrix<double, dim + 1, 1> load = Eigen::Matrix<double, dim + 1, 1>::Zero();
    for (int q = 0; q < values.n_points(); ++q)
      load += values.JxW(q) * data.boundary_flux(values.point(q), piece.outward_normal) * values.values(q);
    fem::add_local_vector(rhs_, domain_.cell_dofs(piece.active), load);
  }
}

template <fem::CoordinateSystem Coords>
void UnfittedPoisson<Coords>::assemble_ghost_penalty() {
  using Values = fem::FacetValues<dim, 1, Coords>;
  Values values(quadrature_.degree());
  fem::MatrixAssembler assembler(matrix_);
  for (const cut::FluidFacet& facet : domain_.facets()) {
    if (!facet.ghost) continue;
    // thesis Eq. (3.33) on the whole facet: the jump of the normal derivative of the two cells'
    // polynomials, which for P1 is constant on the facet
    values.reinit(domain_.mesh(), facet.facet);
    Eigen::Matrix<double, Values::n_joint, 1> jumps;
    Eigen::Matrix<double, Values::n_joint, Values::n_joint> local =
        Eigen::Matrix<double, Values::n_joint, Values::n_joint>::Zero();
    for (int q = 0; q < values.n_points(); ++q) {
      for (int i = 0; i < Values::n_joint; ++i) jumps[i] = values.normal_gradient_jump(i, q);
      local += values.JxW(q) * jumps * jumps.transpose();
    }
    assembler.add(domain_.joint_dofs(facet), penalties_.ghost * values.diameter() * local);
  }
}

template <fem::CoordinateSystem Coords>
Eigen::VectorXd UnfittedPoisson<Coords>::solve() const {
  fem::DirectSolver solver;
  solver.factorize(matrix_);
  return solver.solve(rhs_);
}

template class UnfittedPoisson<fem::Cartesian<2>>;
template class UnfittedPoisson<fem::Axisymmetric>;
template class UnfittedPoisson<fem::Cartesian<3>>;

}  // namespace wmbp::verification
