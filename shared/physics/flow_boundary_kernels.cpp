#include "physics/flow_boundary_kernels.hpp"

#include "physics/vector_basis.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace wmbp::physics {
namespace {

template <int dim, fem::CoordinateSystem Coords>
void require_normal_per_point(const FlowCellValues<dim, Coords>& values, std::span<const Vector<dim>> normals) {
  if (int(normals.size()) != values.n_points())
    throw std::invalid_argument(fmt::format("{} normals for {} boundary points", normals.size(), values.n_points()));
}

}  // namespace

template <int dim, fem::CoordinateSystem Coords>
typename CellUnknowns<dim>::Vector traction_vector(const FlowCellValues<dim, Coords>& values,
                                                   std::span<const Vector<dim>> normals,
                                                   const TractionField<dim>& traction) {
  require_normal_per_point(values, normals);
  using Unknowns = CellUnknowns<dim>;
  typename Unknowns::Vector local = Unknowns::Vector::Zero();
  for (int q = 0; q < values.n_points(); ++q) {
    const Vector<dim> t = traction(values.point(q), normals[q]);
    for (int c = 0; c < dim; ++c)
      for (int i = 0; i <= dim; ++i) local[Unknowns::index(c, i)] += values.JxW(q) * t[c] * values.value(i, q);
  }
  return local;
}

template <int dim, fem::CoordinateSystem Coords>
LocalSystem<CellUnknowns<dim>> nitsche_dirichlet_system(const FlowCellValues<dim, Coords>& values,
                                                        std::span<const Vector<dim>> normals, double cell_diameter,
                                                        const FlowParameters& parameters,
                                                        const VectorField<dim>& velocity,
                                                        NitscheComponents components) {
  require_normal_per_point(values, normals);
  using Unknowns = CellUnknowns<dim>;
  constexpr int n = dim + 1, pressure = Unknowns::pressure;
  const double mu = parameters.fluid.viscosity;
  const double penalty = parameters.penalties.nitsche * mu / cell_diameter;
  const bool slip = components == NitscheComponents::normal;
  LocalSystem<Unknowns> local;
  VectorBasisAtPoint<dim, Coords> basis;
  std::array<Eigen::Vector3d, dim * n> viscous_traction;  // P 2 mu D(phi_j e_d) n of each basis function
  for (int q = 0; q < values.n_points(); ++q) {
    basis.evaluate(values.values(q), values.gradients(q), values.point(q));
    const auto& phi = values.values(q);
    const Vector<dim>& normal = normals[q];
    const Eigen::Vector3d normal3 = embed(normal);
    // P = I, or n n^T for slip: applied to the traction and to g, and to u and v in the penalty
    const Eigen::Matrix3d projection = slip ? (normal3 * normal3.transpose()).eval() : Eigen::Matrix3d::Identity();
    const Eigen::Vector3d g3 = projection * embed(velocity(values.point(q)));
    const double w = values.JxW(q);
    for (int d = 0; d < dim; ++d)
      for (int j = 0; j < n; ++j) viscous_traction[d * n + j] = projection * (2.0 * mu * basis.strain(d, j) * normal3);
    for (int c = 0; c < dim; ++c)
      for (int i = 0; i < n; ++i) {
        const int row = Unknowns::index(c, i);
        const Eigen::Vector3d& test_traction = viscous_traction[c * n + i];
        for (int d = 0; d < dim; ++d)
          for (int j = 0; j < n; ++j) {
            const double entry = -viscous_traction[d * n + j][c] * phi[i] - test_traction[d] * phi[j] +
                                 penalty * projection(c, d) * phi[i] * phi[j];
            local.matrix(row, Unknowns::index(d, j)) += w * entry;
          }
        for (int j = 0; j < n; ++j) {
          const double coupling = w * phi[j] * phi[i] * normal[c];
          local.matrix(row, Unknowns::index(pressure, j)) += coupling;
          local.matrix(Unknowns::index(pressure, j), row) -= coupling;
        }
        local.rhs[row] += w * (-test_traction.dot(g3) + penalty * g3[c] * phi[i]);
      }
    for (int i = 0; i < n; ++i)
      local.rhs[Unknowns::index(pressure, i)] -= w * phi[i] * g3.template head<dim>().dot(normal);
  }
  return local;
}

template <int dim, fem::CoordinateSystem Coords>
double normal_flux(const FlowCellValues<dim, Coords>& values, std::span<const Vector<dim>> normals,
                   const typename CellUnknowns<dim>::Vector& local) {
  require_normal_per_point(values, normals);
  const auto velocity = CellUnknowns<dim>::nodal(local).template leftCols<dim>();
  double flux = 0.0;
  for (int q = 0; q < values.n_points(); ++q)
    flux += values.JxW(q) * (velocity.transpose() * values.values(q)).dot(normals[q]);
  return flux;
}

template <int dim, fem::CoordinateSystem Coords>
LocalSystem<CellUnknowns<dim>> backflow_system(const FlowCellValues<dim, Coords>& values,
                                               std::span<const Vector<dim>> normals, const FluidProperties& fluid,
                                               const typename CellUnknowns<dim>::Vector& convective, double beta,
                                               Linearisation linearisation) {
  require_normal_per_point(values, normals);
  using Unknowns = CellUnknowns<dim>;
  constexpr int n = dim + 1;
  LocalSystem<Unknowns> local;
  const auto velocity = Unknowns::nodal(convective).template leftCols<dim>();
  for (int q = 0; q < values.n_points(); ++q) {
    const auto& phi = values.values(q);
    const Vector<dim> u = velocity.transpose() * phi;
    const double inflow = std::min(u.dot(normals[q]), 0.0);
    if (inflow == 0.0) continue;
    const double weight = -0.5 * beta * fluid.density * values.JxW(q);
    const Eigen::Matrix<double, n, n> block = weight * inflow * phi * phi.transpose();
    for (int c = 0; c < dim; ++c) local.matrix.template block<n, n>(c * n, c * n) += block;
    if (linearisation == Linearisation::picard) continue;
    for (int c = 0; c < dim; ++c) {
      for (int d = 0; d < dim; ++d)
        local.matrix.template block<n, n>(c * n, d * n) += (weight * u[c] * normals[q][d]) * phi * phi.transpose();
      local.rhs.template segment<n>(c * n) += (weight * inflow * u[c]) * phi;
    }
  }
  return local;
}

template <int dim, fem::CoordinateSystem Coords>
double data_flux(const FlowCellValues<dim, Coords>& values, std::span<const Vector<dim>> normals,
                 const VectorField<dim>& velocity) {
  require_normal_per_point(values, normals);
  double flux = 0.0;
  for (int q = 0; q < values.n_points(); ++q) flux += values.JxW(q) * velocity(values.point(q)).dot(normals[q]);
  return flux;
}

#define WMBP_INSTANTIATE(dim, Coords)                                                                        \
  template LocalSystem<CellUnknowns<dim>> backflow_system<dim, Coords>(                                     \
      const FlowCellValues<dim, Coords>&, std::span<const Vector<dim>>, const FluidProperties&,             \
      const CellUnknowns<dim>::Vector&, double, Linearisation);                                              \
  template double data_flux<dim, Coords>(const FlowCellValues<dim, Coords>&, std::span<const Vector<dim>>,   \
                                         const VectorField<dim>&);                                           \
  template CellUnknowns<dim>::Vector traction_vector<dim, Coords>(                                           \
      const FlowCellValues<dim, Coords>&, std::span<const Vector<dim>>, const TractionField<dim>&);          \
  template LocalSystem<CellUnknowns<dim>> nitsche_dirichlet_system<dim, Coords>(                             \
      const FlowCellValues<dim, Coords>&, std::span<const Vector<dim>>, double, const FlowParameters&,       \
      const VectorField<dim>&, NitscheComponents);                                                           \
  template double normal_flux<dim, Coords>(const FlowCellValues<dim, Coords>&, std::span<const Vector<dim>>, \
                                           const CellUnknowns<dim>::Vector&);
WMBP_FOR_EACH_FLOW_GEOMETRY(WMBP_INSTANTIATE)
#undef WMBP_INSTANTIATE

}  // namespace wmbp::physics
