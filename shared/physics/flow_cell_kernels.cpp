#include "physics/flow_cell_kernels.hpp"

#include "physics/vector_basis.hpp"

namespace wmbp::physics {

template <int dim, fem::CoordinateSystem Coords>
typename CellUnknowns<dim>::Matrix stokes_matrix(const FlowCellValues<dim, Coords>& values,
                                                 const FluidProperties& fluid) {
  using Unknowns = CellUnknowns<dim>;
  constexpr int n = dim + 1;
  typename Unknowns::Matrix local = Unknowns::Matrix::Zero();
  VectorBasisAtPoint<dim, Coords> basis;
  for (int q = 0; q < values.n_points(); ++q) {
    basis.evaluate(values.values(q), values.gradients(q), values.point(q));
    const double w = values.JxW(q);
    const auto& phi = values.values(q);
    for (int c = 0; c < dim; ++c)
      for (int i = 0; i < n; ++i) {
        const int row = Unknowns::index(c, i);
        for (int d = 0; d < dim; ++d)
          for (int j = 0; j < n; ++j)
            local(row, Unknowns::index(d, j)) +=
                w * 2.0 * fluid.viscosity * basis.strain(c, i).cwiseProduct(basis.strain(d, j)).sum();
        for (int j = 0; j < n; ++j) {
          const double coupling = w * phi[j] * basis.divergence(c, i);
          local(row, Unknowns::index(Unknowns::pressure, j)) -= coupling;
          local(Unknowns::index(Unknowns::pressure, j), row) += coupling;
        }
      }
  }
  return local;
}

template <int dim, fem::CoordinateSystem Coords>
LocalSystem<CellUnknowns<dim>> convection_system(const FlowCellValues<dim, Coords>& values,
                                                 const FluidProperties& fluid,
                                                 const typename CellUnknowns<dim>::Vector& convective,
                                                 Linearisation linearisation) {
  using Unknowns = CellUnknowns<dim>;
  constexpr int n = dim + 1;
  LocalSystem<Unknowns> local;
  VectorBasisAtPoint<dim, Coords> basis;
  for (int q = 0; q < values.n_points(); ++q) {
    const auto& phi = values.values(q);
    const auto& gradients = values.gradients(q);
    const auto u = velocity_at<dim, Coords>(convective, phi, gradients, values.point(q));
    const double rho_w = fluid.density * values.JxW(q);
    // (u* . grad) phi_j + (div u*) phi_j / 2: the same for every velocity component.
    const Eigen::Matrix<double, n, 1> transport = gradients * u.value + 0.5 * u.divergence * phi;
    for (int c = 0; c < dim; ++c)
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
          local.matrix(Unknowns::index(c, i), Unknowns::index(c, j)) += rho_w * phi[i] * transport[j];
    if (linearisation == Linearisation::picard) continue;
    basis.evaluate(phi, gradients, values.point(q));
    const Vector<dim> convection_of_u_star = u.gradient * u.value + 0.5 * u.divergence * u.value;
    for (int c = 0; c < dim; ++c)
      for (int i = 0; i < n; ++i) {
        const int row = Unknowns::index(c, i);
        for (int d = 0; d < dim; ++d)
          for (int j = 0; j < n; ++j)
            local.matrix(row, Unknowns::index(d, j)) +=
                rho_w * phi[i] * (u.gradient(c, d) * phi[j] + 0.5 * basis.divergence(d, j) * u.value[c]);
        local.rhs[row] += rho_w * phi[i] * convection_of_u_star[c];
      }
  }
  return local;
}

template <int dim, fem::CoordinateSystem Coords>
typename CellUnknowns<dim>::Vector body_force_vector(const FlowCellValues<dim, Coords>& values,
                                                     const VectorField<dim>& force) {
  using Unknowns = CellUnknowns<dim>;
  typename Unknowns::Vector local = Unknowns::Vector::Zero();
  for (int q = 0; q < values.n_points(); ++q) {
    const Vector<dim> f = force(values.point(q));
    for (int c = 0; c < dim; ++c)
      for (int i = 0; i <= dim; ++i) local[Unknowns::index(c, i)] += values.JxW(q) * f[c] * values.value(i, q);
  }
  return local;
}

template <int dim, fem::CoordinateSystem Coords>
typename CellUnknowns<dim>::Matrix mass_matrix(const FlowCellValues<dim, Coords>& values, const FluidProperties& fluid) {
  using Unknowns = CellUnknowns<dim>;
  constexpr int n = dim + 1;
  typename Unknowns::Matrix local = Unknowns::Matrix::Zero();
  for (int q = 0; q < values.n_points(); ++q) {
    const auto& phi = values.values(q);
    const Eigen::Matrix<double, n, n> block = fluid.density * values.JxW(q) * phi * phi.transpose();
    for (int c = 0; c < dim; ++c) local.template block<n, n>(c * n, c * n) += block;
  }
  return local;
}

#define WMBP_INSTANTIATE(dim, Coords)                                                                               \
  template CellUnknowns<dim>::Matrix mass_matrix<dim, Coords>(const FlowCellValues<dim, Coords>&,                   \
                                                              const FluidProperties&);                              \
  template CellUnknowns<dim>::Matrix stokes_matrix<dim, Coords>(const FlowCellValues<dim, Coords>&,                 \
                                                                const FluidProperties&);                            \
  template LocalSystem<CellUnknowns<dim>> convection_system<dim, Coords>(                                           \
      const FlowCellValues<dim, Coords>&, const FluidProperties&, const CellUnknowns<dim>::Vector&, Linearisation); \
  template CellUnknowns<dim>::Vector body_force_vector<dim, Coords>(const FlowCellValues<dim, Coords>&,             \
                                                                    const VectorField<dim>&);
WMBP_FOR_EACH_FLOW_GEOMETRY(WMBP_INSTANTIATE)
#undef WMBP_INSTANTIATE

}  // namespace wmbp::physics
