#pragma once
/// Relaxed, non-consistent penalty contact of a structure against fixed walls (thesis §3.2.2 and
/// §3.4.3, after Formaggia et al.): the structure is in contact where its boundary enters a layer
/// of thickness eps_c along the wall, and there it feels the spring-like traction of Eq. (3.14)
///   chi(x) = gamma_c (eps_c - Delta(x))  if Delta(x) < eps_c, else 0,   gamma_c = gamma_c0 / h,
/// with the current gap linearised in the displacement d (Eq. 3.42)
///   Delta(x) = g(x) - d(x) . n_w(x),
/// g the initial gap of the reference point x and n_w the wall normal. The force acts on the
/// structure along -n_w (away from the wall) on the active boundary Gamma^c, and enters a step as
/// the matrix and load of Eqs. (3.44)-(3.45):
///   C_h(d; w) = gamma_c (d . n_w, w . n_w)_{Gamma^c},   F_c(w) = gamma_c (g - eps_c, w . n_w)_{Gamma^c},
/// so that K d + C_h d = F_c + ... is  K d = -(chi n_w, w)_{Gamma^c} + ...  With several walls
/// (the superior and inferior pump-head flanges, Eq. 3.15) the terms add up, each wall with its
/// own active boundary. As in the thesis, Gamma^c is taken explicitly from the previous step,
/// Gamma^c = {x : Delta(d^n; x) < eps_c}, decided at the boundary quadrature points: a step is
/// linear, and a point leaving the layer during a step feels gamma_c (eps_c - Delta) < 0 for
/// that one step. A point that approaches the wall by more than eps_c per step would cross it
/// unseen; the step can therefore also activate where a predicted displacement (d^n + dt v^n)
/// enters the layer.
///
/// Walls: PlaneWall, ConeWall (the conic flanges of Eq. 3.43, written with m = -n_w, the normal
/// out of the wall) and FacetWall (tagged facets of a background mesh).
///
/// Sign conventions: n_w points from the structure's side into the wall (the external normal of
/// the fluid domain); g > 0 on the structure's side, Delta < 0 means the structure has crossed the
/// wall (a NumericalFailure). Reported forces are forces ON the structure, so they point away
/// from the wall.
///
/// Units: SI. gamma_c0 [Pa], eps_c [m], h [m], gamma_c [Pa/m]. The thesis's default gamma_c0 = 1e5
/// is in its cgs units (dyne/cm^2), i.e. 1e4 Pa, and its eps_c = 0.01 cm is 0.1 mm; gamma_c0 / h
/// is the same spring stiffness per area in both systems.
///
/// Sample use (an axisymmetric membrane under a nearly flat conic flange):
///   ContactModel<2, fem::Axisymmetric> contact(membrane.dofs(),
///       {std::make_shared<ConeWall<2>>("superior flange", Point<2>(0, 3e-3), Vector<2>(0, 1), 88 * pi / 180)},
///       {.penalty = 1e4, .layer = 1e-4, .mesh_size = 2e-4}, {"top"});
///   for (int n = 0; n < 100; ++n) advance_with_contact(newmark, membrane.matrices(), membrane.motion(), contact);
#include "fem/coordinates.hpp"
#include "fem/dof_map.hpp"
#include "structure/structure_matrices.hpp"
#include "structure/time_integration.hpp"

#include <Eigen/SparseCore>

#include <array>
#include <concepts>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace wmbp::structure {

/// Where a reference point stands with respect to a wall.
template <int dim>
struct WallGap {
  double gap = 0.0;    ///< g: distance from the wall, positive on the structure's side [m]
  Vector<dim> normal;  ///< n_w: unit normal pointing into the wall [1]
};

/// A fixed rigid wall the structure may come close to.
template <int dim>
class ContactWall {
 public:
  explicit ContactWall(std::string name) : name_(std::move(name)) {}
  virtual ~ContactWall() = default;

  /// Name used in reports and failure messages.
  const std::string& name() const { return name_; }
  /// Initial gap and wall normal at the reference point x [m].
  virtual WallGap<dim> gap(const Point<dim>& x) const = 0;

 private:
  std::string name_;
};

/// The half-space {x : (x - point) . normal > 0} is the wall: a line in planar 2D, a plane in 3D,
/// and in axisymmetry (r, z) a plane z = const (normal along z) or, tilted, a co-axial cone.
template <int dim>
class PlaneWall final : public ContactWall<dim> {
 public:
  /// `point` on the wall [m], `normal` pointing into the wall (normalised here).
  PlaneWall(std::string name, const Point<dim>& point, const Vector<dim>& normal);
  WallGap<dim> gap(const Point<dim>& x) const override;

 private:
  Point<dim> point_;
  Vector<dim> normal_;
};

/// A circular cone co-axial with the pump (thesis Fig. 3.14, Eq. 3.43): the wall is the solid
/// cone {x : angle(x - vertex, axis) < half_angle}. The gap of x is its distance from the
/// generator in the meridian plane through x, g = (x - v) . m(x) with m = cos(alpha) e_rho -
/// sin(alpha) axis, and n_w = -m depends on the angular position of x only; this is the distance
/// to the cone wherever the nearest point of that generator lies on the cone's side of the vertex
/// (away from the vertex, as for the flanges). A structure inside a cone uses the complementary
/// solid, axis -a and half-angle pi - alpha. In axisymmetry (r, z) the vertex lies on the axis
/// (r = 0) and the axis is +-e_z: the cone is a straight line of the meridian plane.
template <int dim>
class ConeWall final : public ContactWall<dim> {
 public:
  /// `vertex` [m], `axis` (normalised here), `half_angle` alpha in (0, pi) [rad].
  ConeWall(std::string name, const Point<dim>& vertex, const Vector<dim>& axis, double half_angle);
  WallGap<dim> gap(const Point<dim>& x) const override;

 private:
  Point<dim> vertex_;
  Vector<dim> axis_;
  double cos_angle_, sin_angle_;
};

/// The boundary facets of a background (fluid) mesh carrying one tag, e.g. the pump head walls of
/// a gmsh mesh: the gap is the distance to the nearest tagged facet, n_w the direction to its
/// nearest point (on a facet's interior, the facet normal). The wall lies on the side the normal
/// of each facet points to: the outward normal of its (first) cell, so for boundary facets of the
/// fluid mesh the wall is outside the fluid. The sign of g is that of the nearest facet's normal,
/// which is right for every point on the fluid side, where the structure starts. Gaps are
/// evaluated once per boundary point of the structure, by a search over all tagged facets.
template <int dim>
class FacetWall final : public ContactWall<dim> {
 public:
  /// The facets tagged `tag` of `background` (copied: the mesh need not outlive the wall).
  /// std::out_of_range for an unknown tag, std::invalid_argument if it tags no facet.
  FacetWall(std::string name, const mesh::SimplexMesh<dim>& background, std::string_view tag);
  WallGap<dim> gap(const Point<dim>& x) const override;

 private:
  std::vector<std::array<Point<dim>, dim>> facets_;
  std::vector<Vector<dim>> normals_;
};

struct ContactParameters {
  double penalty = 1e4;    ///< gamma_c0 [Pa] (thesis default 1e5 dyne/cm^2); 0 keeps only the crossing check
  double layer = 1e-4;     ///< eps_c [m] (thesis default 0.01 cm)
  double mesh_size = 0.0;  ///< h: fluid mesh size near the walls [m], must be set

  /// gamma_c = gamma_c0 / h [Pa/m].
  double stiffness() const { return penalty / mesh_size; }
};

/// The contact terms of one step in displacement_layout order.
struct ContactSystem {
  Eigen::SparseMatrix<double> matrix;  ///< C_h of Eq. (3.44) [N/m] (axisymmetric: of the revolution)
  Eigen::VectorXd load;                ///< F_c of Eq. (3.45) [N]
};

template <int dim>
struct ContactReport {
  /// Integral of -chi n_w over Gamma^c, the force on the structure [N] (planar 2D: per metre of
  /// depth, [N/m]). In axisymmetry each component is the integral over the surface of revolution,
  /// so only the axial one is a resultant; the radial one sums the radial tractions.
  Vector<dim> force = Vector<dim>::Zero();
  /// Measure of Gamma^c [m^(dim-1)] (planar 2D: [m^2/m]; axisymmetric: of the revolution, [m^2]).
  double active_area = 0.0;
  /// Smallest current gap Delta over the boundary quadrature points and nodes and all walls [m].
  double min_gap = 0.0;
  /// Deepest penetration into the contact layer, max(0, eps_c - min_gap) [m].
  double layer_penetration = 0.0;
  /// Reference position of the point of smallest gap [m] and the wall it is closest to.
  Point<dim> closest_point = Point<dim>::Zero();
  std::string closest_wall;
};

template <int dim, fem::CoordinateSystem Coords = fem::Cartesian<dim>>
class ContactModel {
 public:
  /// Contact of the facets of `boundaries` (tag names; empty: the whole boundary) of the structure
  /// with dof map `dofs` (which must outlive the model) against `walls`. std::invalid_argument
  /// for a non-positive mesh size or layer, or a negative penalty; std::out_of_range for an
  /// unknown boundary name.
  ContactModel(const fem::DofMap<dim>& dofs, std::vector<std::shared_ptr<const ContactWall<dim>>> walls,
               const ContactParameters& parameters, const std::vector<std::string>& boundaries = {});

  const ContactParameters& parameters() const { return parameters_; }
  std::span<const std::shared_ptr<const ContactWall<dim>>> walls() const { return walls_; }

  /// C_h and F_c on the active boundary Gamma^c(d^n) of `displacement` = d^n.
  ContactSystem assemble(const Eigen::VectorXd& displacement) const { return assemble(displacement, displacement); }
  /// C_h and F_c on the union of the active boundaries of `displacement` and `predicted`.
  ContactSystem assemble(const Eigen::VectorXd& displacement, const Eigen::VectorXd& predicted) const;
  /// Contact force, active area and gaps of `displacement`, with Gamma^c and chi of that same
  /// displacement (Eq. 3.14).
  ContactReport<dim> report(const Eigen::VectorXd& displacement) const;
  /// NumericalFailure(time, ...) naming the wall, the position and the depth if a boundary
  /// quadrature point or node of `displacement` has crossed a wall (Delta < 0).
  void check_penetration(const Eigen::VectorXd& displacement, double time) const;

 private:
  /// A quadrature point of a candidate boundary facet, with the basis of its cell there.
  struct SurfacePoint {
    Point<dim> position;
    double JxW = 0.0;
    Index cell = mesh::no_index;
    Eigen::VectorXd basis;
  };

  struct Closest {
    double gap = std::numeric_limits<double>::infinity();  ///< smallest Delta [m]
    std::size_t point = 0, wall = 0;
  };

  /// Reference position of point p: quadrature points first, then the nodes [m].
  const Point<dim>& position(std::size_t p) const;
  /// The point and wall of smallest current gap.
  Closest closest(const Eigen::VectorXd& displacement) const;
  /// d at point p [m].
  Vector<dim> displacement_at(std::size_t p, const Eigen::VectorXd& displacement) const;
  /// Current gap Delta of point p from wall w [m].
  double current_gap(std::size_t p, std::size_t w, const Eigen::VectorXd& displacement) const;
  template <int degree>
  void collect_points(std::span<const Index> facets);
  void collect_nodes(std::span<const Index> facets);

  const fem::DofMap<dim>* dofs_;
  std::vector<std::shared_ptr<const ContactWall<dim>>> walls_;
  ContactParameters parameters_;
  std::vector<SurfacePoint> quadrature_points_;  // grouped by facet
  std::vector<std::size_t> facet_offsets_{0};    // quadrature points of facet k: [offsets[k], offsets[k+1])
  std::vector<Index> nodes_;                     // scalar dofs on the candidate boundary
  std::vector<Point<dim>> node_positions_;
  std::vector<WallGap<dim>> gaps_;               // point p (quadrature points, then nodes), wall w: p * n_walls + w
  Eigen::SparseMatrix<double> pattern_;
};

/// A time scheme whose step is a linear system (NewmarkScheme, BackwardScheme).
template <class Scheme>
concept LinearStepScheme = requires(Scheme scheme, const Eigen::VectorXd& displacement) {
  { scheme.step_form() } -> std::same_as<StepForm>;
  scheme.complete_step(displacement);
};

/// Advances `scheme` (built on `matrices` and `motion`) by one step with contact: solves
///   (effective_matrix + C_h(Gamma^c(d^n))) d^{n+1} = step_load + F_c(Gamma^c(d^n))
/// with the prescribed motion at t^{n+1}, factorised anew because Gamma^c changes, checks that
/// d^{n+1} crosses no wall (NumericalFailure otherwise, the scheme keeping d^n) and completes the
/// step. Returns the contact report of d^{n+1}.
template <LinearStepScheme Scheme, int dim, fem::CoordinateSystem Coords>
ContactReport<dim> advance_with_contact(Scheme& scheme, const StructureMatrices& matrices,
                                        const DirichletMotion<dim>& motion, const ContactModel<dim, Coords>& contact) {
  const StepForm form = scheme.step_form();
  const ContactSystem system = contact.assemble(scheme.state().displacement);
  const Eigen::SparseMatrix<double> step_matrix = effective_matrix(matrices, form) + system.matrix;
  const ConstrainedSolver solver(step_matrix, motion.dofs());
  const Eigen::VectorXd displacement = solver.solve(step_load(matrices, form) + system.load, motion.values(form.time));
  contact.check_penetration(displacement, form.time);
  scheme.complete_step(displacement);
  return contact.report(displacement);
}

extern template class PlaneWall<2>;
extern template class PlaneWall<3>;
extern template class ConeWall<2>;
extern template class ConeWall<3>;
extern template class FacetWall<2>;
extern template class FacetWall<3>;
#define WMBP_DECLARE(dim, Coords) extern template class ContactModel<dim, Coords>;
WMBP_STRUCTURE_FOR_EACH_COORDINATES(WMBP_DECLARE)
#undef WMBP_DECLARE

}  // namespace wmbp::structure
