#include "structure/contact.hpp"

#include "core/errors.hpp"
#include "fem/affine_map.hpp"
#include "fem/facet_values.hpp"
#include "fem/sparse_assembly.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace wmbp::structure {

template <int dim>
PlaneWall<dim>::PlaneWall(std::string name, const Point<dim>& point, const Vector<dim>& normal)
    : ContactWall<dim>(std::move(name)), point_(point), normal_(normal.normalized()) {
  if (!(normal.norm() > 0.0)) throw std::invalid_argument("plane wall '" + this->name() + "': zero normal");
}

template <int dim>
WallGap<dim> PlaneWall<dim>::gap(const Point<dim>& x) const {
  return {(point_ - x).dot(normal_), normal_};
}

template <int dim>
ConeWall<dim>::ConeWall(std::string name, const Point<dim>& vertex, const Vector<dim>& axis, double half_angle)
    : ContactWall<dim>(std::move(name)),
      vertex_(vertex),
      axis_(axis.normalized()),
      cos_angle_(std::cos(half_angle)),
      sin_angle_(std::sin(half_angle)) {
  if (!(axis.norm() > 0.0)) throw std::invalid_argument("cone wall '" + this->name() + "': zero axis");
  if (!(half_angle > 0.0 && half_angle < std::numbers::pi))
    throw std::invalid_argument(fmt::format("cone wall '{}': half-angle {} rad outside (0, pi)", this->name(), half_angle));
}

template <int dim>
WallGap<dim> ConeWall<dim>::gap(const Point<dim>& x) const {
  const Vector<dim> relative = x - vertex_;
  const Vector<dim> radial = relative - relative.dot(axis_) * axis_;
  // On the axis every meridian plane is nearest; any one gives the same gap.
  const Vector<dim> radial_direction = radial.norm() > 0.0 ? Vector<dim>(radial.normalized()) : Vector<dim>(axis_.unitOrthogonal());
  const Vector<dim> outward = cos_angle_ * radial_direction - sin_angle_ * axis_;  // m of Eq. (3.43)
  return {relative.dot(outward), -outward};
}

namespace {

/// The point of segment [a, b] nearest to x.
template <int dim>
Point<dim> nearest_on_segment(const Point<dim>& x, const Point<dim>& a, const Point<dim>& b) {
  const Vector<dim> edge = b - a;
  return a + std::clamp((x - a).dot(edge) / edge.squaredNorm(), 0.0, 1.0) * edge;
}

/// The point of the facet (a segment in 2D, a triangle in 3D) nearest to x: the projection onto
/// its plane if it falls inside, else the nearest point of its edges.
template <int dim>
Point<dim> nearest_on_facet(const Point<dim>& x, const std::array<Point<dim>, dim>& facet) {
  if constexpr (dim == 2) {
    return nearest_on_segment<2>(x, facet[0], facet[1]);
  } else {
    const Eigen::Matrix<double, 3, 2> edges = mesh::simplex_edge_matrix(facet);
    const Eigen::Vector2d local = (edges.transpose() * edges).ldlt().solve(edges.transpose() * (x - facet[0]));
    if (local.minCoeff() >= 0.0 && local.sum() <= 1.0) return facet[0] + edges * local;
    Point<3> nearest = nearest_on_segment<3>(x, facet[0], facet[1]);
    for (const auto& [a, b] : {std::pair{facet[1], facet[2]}, std::pair{facet[2], facet[0]}})
      if (const Point<3> candidate = nearest_on_segment<3>(x, a, b); (candidate - x).squaredNorm() < (nearest - x).squaredNorm())
        nearest = candidate;
    return nearest;
  }
}

/// The facets of `boundaries` (tag names), or the whole boundary if empty, ascending and unique.
template <int dim>
std::vector<Index> candidate_facets(const mesh::SimplexMesh<dim>& mesh, const std::vector<std::string>& boundaries) {
  if (boundaries.empty()) return {mesh.boundary_facets().begin(), mesh.boundary_facets().end()};
  std::vector<Index> facets;
  for (const std::string& name : boundaries) {
    const std::vector<Index> tagged = mesh.facets_with_tag(name);
    facets.insert(facets.end(), tagged.begin(), tagged.end());
  }
  std::ranges::sort(facets);
  facets.erase(std::unique(facets.begin(), facets.end()), facets.end());
  return facets;
}

}  // namespace

template <int dim>
FacetWall<dim>::FacetWall(std::string name, const mesh::SimplexMesh<dim>& background, std::string_view tag)
    : ContactWall<dim>(std::move(name)) {
  for (const Index facet : background.facets_with_tag(tag)) {
    const auto& cells = background.facet(facet);
    const fem::AffineMap<dim> map(background.cell_points(cells.cells[0]));
    facets_.push_back(background.facet_points(facet));
    normals_.push_back(map.outward_normal(cells.local_index[0]));
  }
  if (facets_.empty()) throw std::invalid_argument(fmt::format("facet wall '{}': no facet tagged '{}'", this->name(), tag));
}

template <int dim>
WallGap<dim> FacetWall<dim>::gap(const Point<dim>& x) const {
  std::size_t closest = 0;
  Point<dim> nearest = nearest_on_facet<dim>(x, facets_[0]);
  for (std::size_t f = 1; f < facets_.size(); ++f)
    if (const Point<dim> candidate = nearest_on_facet<dim>(x, facets_[f]); (candidate - x).squaredNorm() < (nearest - x).squaredNorm()) {
      nearest = candidate;
      closest = f;
    }
  const Vector<dim> to_wall = nearest - x;
  const double side = to_wall.dot(normals_[closest]) < 0.0 ? -1.0 : 1.0;
  const double distance = to_wall.norm();
  // On the facet itself its normal; elsewhere the direction of the nearest point, towards the wall.
  if (distance <= 1e-12 * (facets_[closest][1] - facets_[closest][0]).norm()) return {0.0, normals_[closest]};
  return {side * distance, side * to_wall / distance};
}

template <int dim, fem::CoordinateSystem Coords>
ContactModel<dim, Coords>::ContactModel(const fem::DofMap<dim>& dofs,
                                        std::vector<std::shared_ptr<const ContactWall<dim>>> walls,
                                        const ContactParameters& parameters, const std::vector<std::string>& boundaries)
    : dofs_(&dofs), walls_(std::move(walls)), parameters_(parameters) {
  if (!(parameters.mesh_size > 0.0))
    throw std::invalid_argument(fmt::format("contact: mesh size h = {} m must be positive", parameters.mesh_size));
  if (!(parameters.layer > 0.0))
    throw std::invalid_argument(fmt::format("contact: layer eps_c = {} m must be positive", parameters.layer));
  if (!(parameters.penalty >= 0.0))
    throw std::invalid_argument(fmt::format("contact: penalty gamma_c0 = {} Pa must be >= 0", parameters.penalty));
  const std::vector<Index> facets = candidate_facets(dofs.mesh(), boundaries);
  if (dofs.degree() == 1) collect_points<1>(facets);
  else collect_points<2>(facets);
  collect_nodes(facets);

  const std::size_t n_points = quadrature_points_.size() + nodes_.size();
  gaps_.reserve(n_points * walls_.size());
  for (const SurfacePoint& point : quadrature_points_)
    for (const auto& wall : walls_) gaps_.push_back(wall->gap(point.position));
  for (const Point<dim>& position : node_positions_)
    for (const auto& wall : walls_) gaps_.push_back(wall->gap(position));

  // C_h couples the dofs of the cells along the candidate boundary.
  const auto layout = displacement_layout(dofs);
  fem::SparsityBuilder pattern(layout.n_dofs());
  for (const Index facet : facets)
    pattern.couple(layout.all_components(dofs.cell_dofs(dofs.mesh().facet(facet).cells[0])));
  pattern_ = pattern.build();
}

template <int dim, fem::CoordinateSystem Coords>
void ContactModel<dim, Coords>::collect_nodes(std::span<const Index> facets) {
  const auto& mesh = dofs_->mesh();
  for (const Index facet : facets) {
    const auto cell_dofs = dofs_->cell_dofs(mesh.facet(facet).cells[0]);
    for (const int i : dofs_->facet_local_dofs(mesh.facet(facet).local_index[0])) nodes_.push_back(cell_dofs[i]);
  }
  std::ranges::sort(nodes_);
  nodes_.erase(std::unique(nodes_.begin(), nodes_.end()), nodes_.end());
  const auto coordinates = dofs_->dof_coordinates();
  for (const Index node : nodes_) node_positions_.push_back(coordinates[node]);
}

template <int dim, fem::CoordinateSystem Coords>
template <int degree>
void ContactModel<dim, Coords>::collect_points(std::span<const Index> facets) {
  // Exact for the mass-like C_h on a plane wall, with one more degree for the weight r.
  fem::FacetValues<dim, degree, Coords> values(2 * degree + 1);
  for (const Index facet : facets) {
    values.reinit(dofs_->mesh(), facet);
    for (int q = 0; q < values.n_points(); ++q)
      quadrature_points_.push_back({values.point(q), values.JxW(q), values.cell(0), values.side(0).values(q)});
    facet_offsets_.push_back(quadrature_points_.size());
  }
}

template <int dim, fem::CoordinateSystem Coords>
Vector<dim> ContactModel<dim, Coords>::displacement_at(std::size_t p, const Eigen::VectorXd& displacement) const {
  const auto layout = displacement_layout(*dofs_);
  Vector<dim> d = Vector<dim>::Zero();
  if (p >= quadrature_points_.size()) {
    const Index node = nodes_[p - quadrature_points_.size()];
    for (int c = 0; c < dim; ++c) d[c] = displacement[layout.global(c, node)];
    return d;
  }
  const SurfacePoint& point = quadrature_points_[p];
  const auto cell_dofs = dofs_->cell_dofs(point.cell);
  for (int c = 0; c < dim; ++c)
    for (Index i = 0; i < point.basis.size(); ++i) d[c] += point.basis[i] * displacement[layout.global(c, cell_dofs[i])];
  return d;
}

template <int dim, fem::CoordinateSystem Coords>
double ContactModel<dim, Coords>::current_gap(std::size_t p, std::size_t w, const Eigen::VectorXd& displacement) const {
  const WallGap<dim>& initial = gaps_[p * walls_.size() + w];
  return initial.gap - displacement_at(p, displacement).dot(initial.normal);  // Eq. (3.42)
}

template <int dim, fem::CoordinateSystem Coords>
ContactSystem ContactModel<dim, Coords>::assemble(const Eigen::VectorXd& displacement,
                                                  const Eigen::VectorXd& predicted) const {
  const auto layout = displacement_layout(*dofs_);
  ContactSystem system{pattern_, Eigen::VectorXd::Zero(layout.n_dofs())};
  if (parameters_.penalty == 0.0) return system;
  fem::MatrixAssembler assembler(system.matrix);
  const double stiffness = parameters_.stiffness();
  const int n_basis = dofs_->dofs_per_cell();
  Eigen::MatrixXd local_matrix(dim * n_basis, dim * n_basis);
  Eigen::VectorXd local_load(dim * n_basis), normal_basis(dim * n_basis);
  for (std::size_t facet = 0; facet + 1 < facet_offsets_.size(); ++facet) {
    local_matrix.setZero();
    local_load.setZero();
    bool active = false;
    for (std::size_t p = facet_offsets_[facet]; p < facet_offsets_[facet + 1]; ++p)
      for (std::size_t w = 0; w < walls_.size(); ++w) {
        if (std::min(current_gap(p, w, displacement), current_gap(p, w, predicted)) >= parameters_.layer)
          continue;  // outside Gamma^c
        active = true;
        const SurfacePoint& point = quadrature_points_[p];
        const WallGap<dim>& wall = gaps_[p * walls_.size() + w];
        // (phi_i e_c) . n_w in the local vector order c * n_basis + i
        for (int c = 0; c < dim; ++c) normal_basis.segment(c * n_basis, n_basis) = wall.normal[c] * point.basis;
        const double weight = stiffness * point.JxW;
        local_matrix.noalias() += weight * normal_basis * normal_basis.transpose();         // Eq. (3.44)
        local_load.noalias() += weight * (wall.gap - parameters_.layer) * normal_basis;   // Eq. (3.45)
      }
    if (!active) continue;
    const auto cell_dofs = layout.all_components(dofs_->cell_dofs(quadrature_points_[facet_offsets_[facet]].cell));
    assembler.add(cell_dofs, local_matrix);
    fem::add_local_vector(system.load, cell_dofs, local_load);
  }
  return system;
}

template <int dim, fem::CoordinateSystem Coords>
const Point<dim>& ContactModel<dim, Coords>::position(std::size_t p) const {
  return p < quadrature_points_.size() ? quadrature_points_[p].position : node_positions_[p - quadrature_points_.size()];
}

template <int dim, fem::CoordinateSystem Coords>
auto ContactModel<dim, Coords>::closest(const Eigen::VectorXd& displacement) const -> Closest {
  Closest closest;
  for (std::size_t p = 0; p < quadrature_points_.size() + nodes_.size(); ++p)
    for (std::size_t w = 0; w < walls_.size(); ++w)
      if (const double gap = current_gap(p, w, displacement); gap < closest.gap) closest = {gap, p, w};
  return closest;
}

template <int dim, fem::CoordinateSystem Coords>
ContactReport<dim> ContactModel<dim, Coords>::report(const Eigen::VectorXd& displacement) const {
  ContactReport<dim> report;
  const double stiffness = parameters_.stiffness();
  for (std::size_t p = 0; p < quadrature_points_.size(); ++p) {
    bool active = false;
    for (std::size_t w = 0; w < walls_.size(); ++w) {
      const double gap = current_gap(p, w, displacement);
      if (gap >= parameters_.layer) continue;
      active = true;
      const double traction = stiffness * (parameters_.layer - gap);  // chi, Eq. (3.14)
      report.force -= quadrature_points_[p].JxW * traction * gaps_[p * walls_.size() + w].normal;
    }
    if (active) report.active_area += quadrature_points_[p].JxW;
  }
  const Closest nearest = closest(displacement);
  report.min_gap = nearest.gap;
  report.layer_penetration = std::max(0.0, parameters_.layer - nearest.gap);
  if (!walls_.empty()) {
    report.closest_point = position(nearest.point);
    report.closest_wall = walls_[nearest.wall]->name();
  }
  return report;
}

namespace {

template <int dim>
std::string millimetres(const Point<dim>& x) {
  std::vector<double> components(x.data(), x.data() + dim);
  for (double& component : components) component *= 1e3;
  return fmt::format("({:.4f}) mm", fmt::join(components, ", "));
}

}  // namespace

template <int dim, fem::CoordinateSystem Coords>
void ContactModel<dim, Coords>::check_penetration(const Eigen::VectorXd& displacement, double time) const {
  const Closest nearest = closest(displacement);
  if (nearest.gap >= 0.0) return;
  const Point<dim>& reference = position(nearest.point);
  const Point<dim> current = reference + displacement_at(nearest.point, displacement);
  // NumericalFailure prefixes the time. The penalty spring pushes back with at most its layer
  // capacity gamma_c eps_c before the wall is reached: a drive that presses harder goes through.
  const std::string capacity =
      parameters_.penalty > 0.0 ? fmt::format(" (the contact layer holds at most gamma_c0 eps_c / h = {:.4g} kPa of "
                                              "traction; a larger gamma_c0 holds more)",
                                              1e-3 * parameters_.stiffness() * parameters_.layer)
                                : std::string();
  throw NumericalFailure(time, fmt::format("the structure crossed the wall '{}': its boundary point of reference "
                                           "position {}, now at {}, is {:.4g} mm beyond the wall{}",
                                           walls_[nearest.wall]->name(), millimetres<dim>(reference),
                                           millimetres<dim>(current), -1e3 * nearest.gap, capacity));
}

template class PlaneWall<2>;
template class PlaneWall<3>;
template class ConeWall<2>;
template class ConeWall<3>;
template class FacetWall<2>;
template class FacetWall<3>;
#define WMBP_INSTANTIATE(dim, Coords) template class ContactModel<dim, Coords>;
WMBP_STRUCTURE_FOR_EACH_COORDINATES(WMBP_INSTANTIATE)
#undef WMBP_INSTANTIATE

}  // namespace wmbp::structure
