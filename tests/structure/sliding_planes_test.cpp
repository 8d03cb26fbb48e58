// Sliding planes by Nitsche's method (thesis Eq. 3.9): the lowest penalty that keeps K positive
// definite against the chosen one; patch tests on oblique planes (a homogeneous state that slides
// on them is reproduced exactly, planar, axisymmetric and 3D, P1 and P2); a block sliding on a
// plane at azimuth 120 degrees against the same block axis-aligned with the strong condition
// (static under its own weight, and its lowest modes).
#include "mesh/structured_mesh.hpp"
#include "structure/constrained_solver.hpp"
#include "structure/elastic_structure.hpp"
#include "structure/sliding_planes.hpp"
#include "support.hpp"

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <span>
#include <string>
#include <vector>

namespace wmbp::structure::testing {
namespace {

using std::numbers::pi;

const ElasticMaterial membrane = ElasticMaterial::membrane();
const std::vector<std::string> box_sides(mesh::box_side_names.begin(), mesh::box_side_names.end());

/// The mesh with every vertex rotated, same numbering and tags.
template <int dim>
mesh::SimplexMesh<dim> rotated(const mesh::SimplexMesh<dim>& mesh, const Eigen::Matrix<double, dim, dim>& rotation) {
  mesh::MeshDescription<dim> description;
  for (const Point<dim>& x : mesh.vertices()) description.vertices.push_back(rotation * x);
  description.cells.assign(mesh.cells().begin(), mesh.cells().end());
  for (const Index facet : mesh.boundary_facets())
    if (const int tag = mesh.facet_tag(facet); tag != mesh::no_tag)
      description.tagged_facets.push_back({mesh.facet(facet).vertices, tag});
  description.facet_tag_names = mesh.facet_tag_names();
  return mesh::SimplexMesh<dim>(std::move(description));
}

Eigen::Matrix3d rotation_about(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

/// K d = load with the prescribed motion at t = 0.
template <int dim, class Coords>
Eigen::VectorXd static_solution(const ElasticStructure<dim, Coords>& structure, const Eigen::VectorXd& load) {
  const ConstrainedSolver solver(structure.matrices().stiffness, structure.motion().dofs());
  return solver.solve(load, structure.motion().values(0.0));
}

/// Largest nodal |d| [m].
template <int dim>
double max_nodal_norm(const Eigen::VectorXd& d, Index n_nodes) {
  double largest = 0.0;
  for (Index i = 0; i < n_nodes; ++i) {
    Vector<dim> value;
    for (int c = 0; c < dim; ++c) value[c] = d[c * n_nodes + i];
    largest = std::max(largest, value.norm());
  }
  return largest;
}

/// The displacement `d` with every nodal vector multiplied by `rotation`.
template <int dim>
Eigen::VectorXd rotate_nodal(const Eigen::VectorXd& d, const Eigen::Matrix<double, dim, dim>& rotation) {
  const Index n_nodes = d.size() / dim;
  Eigen::VectorXd result(d.size());
  for (Index i = 0; i < n_nodes; ++i) {
    Vector<dim> value;
    for (int c = 0; c < dim; ++c) value[c] = d[c * n_nodes + i];
    value = rotation * value;
    for (int c = 0; c < dim; ++c) result[c * n_nodes + i] = value[c];
  }
  return result;
}

/// The lowest gamma for which K with a_N on `sides` (all sides of a box: no rigid motion slides on
/// all of them) is positive definite, by bisection on the success of a Cholesky factorisation.
template <int dim, class Coords>
double critical_penalty(const mesh::SimplexMesh<dim>& mesh, int degree, const ElasticMaterial& material,
                        std::span<const std::string> sides) {
  const fem::DofMap<dim> dofs(mesh, degree);
  const StructureMatrices elastic = assemble_structure_matrices<dim, Coords>(dofs, material);
  const auto positive_definite = [&](double penalty) {
    StructureMatrices matrices = elastic;
    add_sliding_planes<dim, Coords>(matrices, dofs, material, sides, penalty);
    return Eigen::SimplicialLLT<Eigen::SparseMatrix<double>>(matrices.stiffness).info() == Eigen::Success;
  };
  double stable = sliding_plane_penalty(degree), unstable = 0.0;
  EXPECT_TRUE(positive_definite(stable));
  EXPECT_FALSE(positive_definite(unstable));
  while (stable - unstable > 1e-3 * stable) {
    const double middle = 0.5 * (stable + unstable);
    (positive_definite(middle) ? stable : unstable) = middle;
  }
  return stable;
}

TEST(SlidingPlanes, ChosenPenaltyKeepsTheStiffnessPositiveDefiniteWithAMargin) {
  // Kuhn-split boxes rotated so that no normal is axis-aligned; cells at the box's edges and
  // corners have two facets on the sliding planes, the worst case of the trace inequality.
  const Eigen::Matrix3d rotation3 =
      rotation_about(Eigen::Vector3d::UnitZ(), pi / 6) * rotation_about(Eigen::Vector3d::UnitX(), 0.3);
  const auto cube = rotated<3>(mesh::unit_box_mesh<3>(3), rotation3);
  const Eigen::Matrix2d rotation2 = Eigen::Rotation2Dd(-pi / 6).toRotationMatrix();
  const auto square = rotated<2>(mesh::unit_box_mesh<2>(4), rotation2);
  // in axisymmetry away from the axis, every side sliding (the side r = 0 would be the axis)
  const auto ring = rotated<2>(mesh::structured_simplex_mesh<2>({1.0, 0.0}, {2.0, 1.0}, {4, 4}), rotation2);
  const std::vector<std::string> square_sides(box_sides.begin(), box_sides.begin() + 4);
  const auto soft = ElasticMaterial::from_young_poisson(1e6, 0.3, 1000.0);
  for (const int degree : {1, 2})
    for (const auto& material : {soft, membrane}) {
      const double critical3 = critical_penalty<3, fem::Cartesian<3>>(cube, degree, material, box_sides);
      const double critical2 = critical_penalty<2, fem::Cartesian<2>>(square, degree, material, square_sides);
      const double critical_axisymmetric = critical_penalty<2, fem::Axisymmetric>(ring, degree, material, square_sides);
      const double chosen = sliding_plane_penalty(degree);
      std::printf("P%d, nu = %.3f: lowest stable gamma %.3f (3D), %.3f (planar), %.3f (axisymmetric); chosen %.0f\n",
                  degree, material.poisson(), critical3, critical2, critical_axisymmetric, chosen);
      EXPECT_LT(2.0 * std::max({critical3, critical2, critical_axisymmetric}), chosen);
    }
}

TEST(SlidingPlanes, ObliquePlanesReproduceUniaxialStressExactlyIn3D) {
  // a box rotated by 30 degrees about z, sliding on its sides x' = 0, y' = 0 (oblique normals) and
  // on its bottom z = 0, the top z = H lifted by eps H, the other sides free: uniaxial stress,
  //   d' = eps (-nu x', -nu y', z)  in the box's own axes,  linear, so P1 and P2 reproduce it.
  const double strain = 1e-3, nu = membrane.poisson();
  const Eigen::Matrix3d rotation = rotation_about(Eigen::Vector3d::UnitZ(), pi / 6);
  const auto box_mesh = mesh::structured_simplex_mesh<3>({0.0, 0.0, 0.0}, {2e-3, 1e-3, 1.5e-3}, {4, 2, 3});
  const auto mesh = rotated<3>(box_mesh, rotation);
  const auto exact = [&](const Point<3>& x) {
    const Vector<3> local = rotation.transpose() * x;
    return Vector<3>(rotation * Vector<3>(-nu * strain * local[0], -nu * strain * local[1], strain * local[2]));
  };
  const PrescribedMotion<3> lifted{"back", {false, false, true}, [&](const Point<3>& x, double) { return exact(x); }};
  for (const int degree : {1, 2}) {
    const ElasticStructure<3> box(mesh, membrane, {lifted}, degree, {"left", "bottom", "front"});
    const Eigen::VectorXd d = static_solution(box, Eigen::VectorXd::Zero(box.n_dofs()));
    const Eigen::VectorXd expected = interpolate_displacement<3>(box.dofs(), exact);
    const Index nodes = box.dofs().n_dofs();
    const double error = max_nodal_norm<3>(d - expected, nodes) / max_nodal_norm<3>(expected, nodes);
    std::printf("3D uniaxial stress on planes at 30 degrees, P%d: relative nodal error %.2e\n", degree, error);
    EXPECT_LT(error, 1e-10);
  }
}

/// Relative nodal error of a rectangle rotated by -30 degrees (so that r >= 0 in axisymmetry),
/// sliding on its sides through the origin, x' = 0 and y' = 0 (lines, or cones with their vertex
/// on the axis), with d = R diag(a, b) R^T x prescribed on the other two: the state has no shear
/// in the rectangle's axes, so no tangential traction on the sliding sides.
template <class Coords>
double planar_patch_error(int degree, double a, double b) {
  const Eigen::Matrix2d rotation = Eigen::Rotation2Dd(-pi / 6).toRotationMatrix();
  const auto mesh = rotated<2>(mesh::structured_simplex_mesh<2>({0.0, 0.0}, {2e-3, 1e-3}, {4, 2}), rotation);
  const Eigen::Matrix2d gradient = rotation * Eigen::Vector2d(a, b).asDiagonal() * rotation.transpose();
  const DisplacementHistory<2> exact = [&](const Point<2>& x, double) { return Vector<2>(gradient * x); };
  const std::vector<PrescribedMotion<2>> prescribed{{"right", {true, true}, exact}, {"top", {true, true}, exact}};
  const ElasticStructure<2, Coords> rectangle(mesh, membrane, prescribed, degree, {"left", "bottom"});
  const Eigen::VectorXd d = static_solution(rectangle, Eigen::VectorXd::Zero(rectangle.n_dofs()));
  const Eigen::VectorXd expected =
      interpolate_displacement<2>(rectangle.dofs(), [&](const Point<2>& x) { return exact(x, 0.0); });
  const Index nodes = rectangle.dofs().n_dofs();
  return max_nodal_norm<2>(d - expected, nodes) / max_nodal_norm<2>(expected, nodes);
}

TEST(SlidingPlanes, ObliqueLinesAndConesReproduceHomogeneousStatesIn2D) {
  for (const int degree : {1, 2}) {
    // plane strain: any stretch along the rectangle's axes
    const double planar = planar_patch_error<fem::Cartesian<2>>(degree, 1e-3, -2e-3);
    // axisymmetry: the uniform dilation d = eps x, whose hoop strain eps keeps the stress uniform
    const double axisymmetric = planar_patch_error<fem::Axisymmetric>(degree, 1e-3, 1e-3);
    std::printf("2D on lines at 30 degrees, P%d: relative nodal error %.2e (planar), %.2e (axisymmetric, cones)\n",
                degree, planar, axisymmetric);
    EXPECT_LT(planar, 1e-10);
    EXPECT_LT(axisymmetric, 1e-10);
  }
}

/// A block [0, 4] x [0, 1] x [0, 1] mm clamped at x = 0 and sliding on y = 0 under its own weight,
/// pulled into the plane and down, g = 9.81 (0, -1, -1) m/s^2, in three ways on n grid cells per
/// mm: (a) axis-aligned with d_y = 0 strongly, (b) rotated by 120 degrees about z (the plane y = 0
/// becomes the sector's cut plane at azimuth 120 degrees) with the Nitsche sliding plane,
/// (c) axis-aligned with the Nitsche sliding plane.
struct SlidingBlock {
  static constexpr double angle = 2.0 * pi / 3.0;
  const Eigen::Matrix3d rotation = rotation_about(Eigen::Vector3d::UnitZ(), angle);
  mesh::SimplexMesh<3> aligned_mesh, rotated_mesh;
  ElasticStructure<3> strong, nitsche_rotated, nitsche_aligned;

  SlidingBlock(int n, int degree, const ElasticMaterial& material)
      : aligned_mesh(mesh::structured_simplex_mesh<3>({0.0, 0.0, 0.0}, {4e-3, 1e-3, 1e-3}, {4 * n, n, n})),
        rotated_mesh(rotated<3>(aligned_mesh, rotation)),
        strong(aligned_mesh, material, {clamped<3>("left"), held<3>("bottom", {false, true, false})}, degree),
        nitsche_rotated(rotated_mesh, material, {clamped<3>("left")}, degree, {"bottom"}),
        nitsche_aligned(aligned_mesh, material, {clamped<3>("left")}, degree, {"bottom"}) {}

  /// The consistent load of rho g, with g given in the aligned frame.
  static Eigen::VectorXd weight(const ElasticStructure<3>& block, const Vector<3>& gravity) {
    return block.matrices().mass * interpolate_displacement<3>(block.dofs(), [&](const Point<3>&) { return gravity; });
  }
};

TEST(SlidingPlanes, BlockOnAPlaneAt120DegreesConvergesToTheStrongCondition) {
  const Vector<3> gravity(0.0, -9.81, -9.81);
  // P2 with the membrane, as in the sector; P1 locks at nu = 0.49 (its max |d| doubles from n = 2
  // to 4), so it gets nu = 0.3
  const auto soft = ElasticMaterial::from_young_poisson(membrane.young(), 0.3, membrane.density);
  for (const int degree : {1, 2}) {
    double previous = 0.0;
    for (const int n : {2, 4}) {
      const SlidingBlock block(n, degree, degree == 1 ? soft : membrane);
      const Index nodes = block.strong.dofs().n_dofs();
      const auto solve = [](const ElasticStructure<3>& structure, const Vector<3>& g) {
        return static_solution(structure, SlidingBlock::weight(structure, g));
      };
      const Eigen::VectorXd strong = solve(block.strong, gravity);
      const Eigen::VectorXd sliding = solve(block.nitsche_rotated, block.rotation * gravity);
      const Eigen::VectorXd aligned = solve(block.nitsche_aligned, gravity);
      const Eigen::VectorXd rotated_back = rotate_nodal<3>(sliding, block.rotation.transpose());
      const double scale = max_nodal_norm<3>(strong, nodes);
      const double difference = max_nodal_norm<3>(rotated_back - strong, nodes) / scale;
      const double invariance = max_nodal_norm<3>(rotated_back - aligned, nodes) / scale;
      double normal = 0.0;  // largest |d . n| on the plane, n = R (0, -1, 0)
      const Vector<3> plane_normal = block.rotation * Vector<3>(0.0, -1.0, 0.0);
      for (const Index node : block.nitsche_rotated.dofs().dofs_on_facets("bottom"))
        normal = std::max(normal, std::abs(plane_normal.dot(
                                      Vector<3>(sliding[node], sliding[nodes + node], sliding[2 * nodes + node]))));
      std::printf("block on a plane at 120 degrees, P%d, n = %d: max |d| %.4e m, Nitsche - strong %.3e, "
                  "max |d.n| on the plane %.3e, rotated - aligned Nitsche %.1e (relative to max |d|)\n",
                  degree, n, scale, difference, normal / scale, invariance);
      EXPECT_LT(invariance, 1e-9);
      EXPECT_LT(difference, 1e-2);
      if (previous > 0.0) {
        std::printf("  rate of the difference %.2f\n", std::log2(previous / difference));
        EXPECT_LT(difference, 0.8 * previous);
      }
      previous = difference;
    }
  }
}

TEST(SlidingPlanes, LowestModesOfTheRotatedBlockAgreeWithTheStrongCondition) {
  const SlidingBlock block(2, 2, membrane);
  const auto strong = block.strong.modes(4);
  const auto sliding = block.nitsche_rotated.modes(4);
  const auto aligned = block.nitsche_aligned.modes(4);
  for (int k = 0; k < 4; ++k) {
    std::printf("mode %d: %.2f Hz strong, %.2f Hz Nitsche at 120 degrees (%.1e relative), %.1e from Nitsche aligned\n",
                k, strong.frequency(k), sliding.frequency(k), sliding.frequency(k) / strong.frequency(k) - 1.0,
                sliding.frequency(k) / aligned.frequency(k) - 1.0);
    EXPECT_NEAR(sliding.frequency(k) / aligned.frequency(k), 1.0, 1e-9);
    EXPECT_NEAR(sliding.frequency(k) / strong.frequency(k), 1.0, 1e-3);
  }
}

}  // namespace
}  // namespace wmbp::structure::testing
