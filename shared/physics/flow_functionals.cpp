#include "physics/flow_functionals.hpp"

#include "physics/flow_boundary_kernels.hpp"

namespace wmbp::physics {
namespace {

/// Calls visit(values, points, local solution) for each cell's piece of a named boundary.
template <FlowSpace Space, class Visit>
void visit_boundary(const Space& space, const Eigen::VectorXd& solution, std::string_view boundary, Visit&& visit) {
  constexpr int dim = Space::dimension;
  space.for_each_boundary_piece(boundary, [&](const auto& values, const auto& points, const auto& rows) {
    visit(values, points, gather<CellUnknowns<dim>>(solution, rows));
  });
}

}  // namespace

template <FlowSpace Space>
double flow_rate(const Space& space, const Eigen::VectorXd& solution, std::string_view boundary) {
  double rate = 0.0;
  visit_boundary(space, solution, boundary, [&](const auto& values, const auto& points, const auto& local) {
    rate += normal_flux(values, std::span(points.normals), local);
  });
  return rate;
}

template <FlowSpace Space>
double nitsche_data_flux(const Space& space, const NitscheCondition<Space::dimension>& condition) {
  double flux = 0.0;
  space.for_each_boundary_piece(condition.boundary, [&](const auto& values, const auto& points, const auto&) {
    flux += data_flux(values, std::span(points.normals), condition.velocity);
  });
  return flux;
}

template <FlowSpace Space>
double mean_pressure(const Space& space, const Eigen::VectorXd& solution, std::string_view boundary) {
  using Unknowns = CellUnknowns<Space::dimension>;
  double pressure_integral = 0.0, measure = 0.0;
  visit_boundary(space, solution, boundary, [&](const auto& values, const auto&, const auto& local) {
    const auto pressure = Unknowns::nodal(local).col(Unknowns::pressure);
    for (int q = 0; q < values.n_points(); ++q) {
      pressure_integral += values.JxW(q) * values.values(q).dot(pressure);
      measure += values.JxW(q);
    }
  });
  return pressure_integral / measure;
}

template <int dim>
Vector<dim> reaction_force(const Eigen::VectorXd& residual, const fem::BlockLayout& layout,
                           std::span<const Index> scalar_dofs) {
  Vector<dim> force = Vector<dim>::Zero();
  for (int c = 0; c < dim; ++c)
    for (const Index i : scalar_dofs) force[c] -= residual[layout.global(c, i)];
  return force;
}

template <int dim, fem::CoordinateSystem Coords>
Vector<dim> nitsche_force(const FlowCellValues<dim, Coords>& values, std::span<const Vector<dim>> normals,
                          double cell_diameter, const FlowParameters& parameters, const VectorField<dim>& velocity,
                          const typename CellUnknowns<dim>::Vector& local, NitscheComponents components) {
  using Unknowns = CellUnknowns<dim>;
  const auto nitsche = nitsche_dirichlet_system(values, normals, cell_diameter, parameters, velocity, components);
  const typename Unknowns::Vector residual = nitsche.matrix * local - nitsche.rhs;
  // Sum over the nodes of each velocity component: the residual tested with v = e_k.
  return Unknowns::nodal(residual).template leftCols<dim>().colwise().sum().transpose();
}

template <FlowSpace Space>
Vector<Space::dimension> nitsche_force(const Space& space, const FlowParameters& parameters,
                                       const Eigen::VectorXd& solution,
                                       const NitscheCondition<Space::dimension>& condition) {
  Vector<Space::dimension> force = Vector<Space::dimension>::Zero();
  visit_boundary(space, solution, condition.boundary, [&](const auto& values, const auto& points, const auto& local) {
    force += nitsche_force(values, std::span(points.normals), space.mesh().cell_diameter(points.cell), parameters,
                           condition.velocity, local, condition.components);
  });
  return force;
}

template Vector<2> reaction_force(const Eigen::VectorXd&, const fem::BlockLayout&, std::span<const Index>);
template Vector<3> reaction_force(const Eigen::VectorXd&, const fem::BlockLayout&, std::span<const Index>);
#define WMBP_INSTANTIATE(dim, Coords)                                                                               \
  template Vector<dim> nitsche_force<dim, Coords>(const FlowCellValues<dim, Coords>&, std::span<const Vector<dim>>, \
                                                  double, const FlowParameters&, const VectorField<dim>&,           \
                                                  const CellUnknowns<dim>::Vector&, NitscheComponents);
WMBP_FOR_EACH_FLOW_GEOMETRY(WMBP_INSTANTIATE)
#undef WMBP_INSTANTIATE
#define WMBP_INSTANTIATE(...)                                                                                   \
  template double flow_rate(const __VA_ARGS__&, const Eigen::VectorXd&, std::string_view);                             \
  template double mean_pressure(const __VA_ARGS__&, const Eigen::VectorXd&, std::string_view);                         \
  template double nitsche_data_flux(const __VA_ARGS__&, const NitscheCondition<__VA_ARGS__::dimension>&);              \
  template Vector<__VA_ARGS__::dimension> nitsche_force(const __VA_ARGS__&, const FlowParameters&, const Eigen::VectorXd&,    \
                                                  const NitscheCondition<__VA_ARGS__::dimension>&);
WMBP_FOR_EACH_FLOW_SPACE(WMBP_INSTANTIATE)
#undef WMBP_INSTANTIATE

}  // namespace wmbp::physics
