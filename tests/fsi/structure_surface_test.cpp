#include "fsi/structure_surface.hpp"

#include "mesh/structured_mesh.hpp"
#include "structure/structure_matrices.hpp"

#include <gtest/gtest.h>

namespace wmbp::fsi {
namespace {

// A rectangle [0, 2] x [0, 1]: 4 x 2 cells, P2 (nodes every 0.25 along x and 0.25 along y).
mesh::SimplexMesh<2> rectangle() { return mesh::structured_simplex_mesh<2>({0.0, 0.0}, {2.0, 1.0}, {4, 2}); }

/// d = (0.1 x, 0.05 + 0.2 y) at the dofs: linear, so exact in P2.
Eigen::VectorXd stretch(const fem::DofMap<2>& dofs) {
  const auto points = dofs.dof_coordinates();
  Eigen::VectorXd displacement(2 * dofs.n_dofs());
  for (mesh::Index d = 0; d < dofs.n_dofs(); ++d) {
    displacement[d] = 0.1 * points[d][0];
    displacement[dofs.n_dofs() + d] = 0.05 + 0.2 * points[d][1];
  }
  return displacement;
}

TEST(StructureSurface, IsTheSignedDistanceToTheBoundaryAtRest) {
  const auto mesh = rectangle();
  const fem::DofMap<2> dofs(mesh, 2);
  const StructureSurface<2> surface(dofs);
  const auto& phi = *surface.level_set();
  EXPECT_NEAR(phi.value({1.0, 0.5}), -0.5, 1e-14);   // centre: half the height inside
  EXPECT_NEAR(phi.value({1.0, 1.3}), 0.3, 1e-14);    // above the top
  EXPECT_NEAR(phi.value({2.4, 0.5}), 0.4, 1e-14);    // right of the right side
  EXPECT_NEAR(phi.value({0.1, 0.5}), -0.1, 1e-14);
}

TEST(StructureSurface, FollowsADisplacementAndMapsBackToTheMaterialPoint) {
  const auto mesh = rectangle();
  const fem::DofMap<2> dofs(mesh, 2);
  StructureSurface<2> surface(dofs);
  // the stretch makes the rectangle [0, 2.2] x [0.05, 1.25]
  surface.deform(stretch(dofs));
  EXPECT_NEAR(surface.level_set()->value({1.1, 1.25 + 0.2}), 0.2, 1e-14);
  EXPECT_NEAR(surface.level_set()->value({2.2 - 0.3, 0.6}), -0.3, 1e-14);
  // A fluid point 0.01 above the deformed top at x = 1.1 belongs to the material point (1.0, 1.0).
  const MaterialPoint<2> top = surface.material_point({1.1, 1.26});
  EXPECT_NEAR(top.position[0], 1.0, 1e-13);
  EXPECT_NEAR(top.position[1], 1.0, 1e-13);
  EXPECT_NEAR(top.deformed[1], 1.25, 1e-13);
  // ... and a point right of the deformed right side at y = 0.65 to (2.0, 0.5).
  const MaterialPoint<2> side = surface.material_point({2.25, 0.65});
  EXPECT_NEAR(side.position[0], 2.0, 1e-13);
  EXPECT_NEAR(side.position[1], 0.5, 1e-13);
  const auto corners = mesh.cell_points(side.cell);
  const double right = std::max({corners[0][0], corners[1][0], corners[2][0]});
  EXPECT_DOUBLE_EQ(right, 2.0);  // a cell at the right side owns it
}

// The rectangle as the half x >= 0 of [-2, 2] x [0, 1]: its side x = 0 ("left") a mirror plane.
TEST(StructureSurface, ContinuesAcrossAMirrorPlaneAsTheSymmetricStructure) {
  const auto mesh = rectangle();
  const fem::DofMap<2> dofs(mesh, 2);
  StructureSurface<2> surface(dofs, {"left"});
  EXPECT_NEAR(surface.level_set()->value({0.0, 0.5}), -0.5, 1e-14);   // on the plane: inside, not on the surface
  EXPECT_NEAR(surface.level_set()->value({0.1, 0.5}), -0.5, 1e-14);   // without the mirror: -0.1
  EXPECT_NEAR(surface.level_set()->value({-1.0, 1.3}), 0.3, 1e-14);   // above the image
  EXPECT_NEAR(surface.level_set()->value({-2.4, 0.5}), 0.4, 1e-14);   // beyond the image's far side
  // the stretch keeps the plane (d_x = 0 at x = 0): the union is [-2.2, 2.2] x [0.05, 1.25]
  surface.deform(stretch(dofs));
  EXPECT_NEAR(surface.level_set()->value({0.0, 0.6}), -0.55, 1e-14);
  EXPECT_NEAR(surface.level_set()->value({-2.3, 0.6}), 0.1, 1e-14);
  // A fluid point above the image at x = -1.1 belongs to the material point (1.0, 1.0) of the original.
  const MaterialPoint<2> top = surface.material_point({-1.1, 1.26});
  EXPECT_NEAR(top.position[0], 1.0, 1e-13);
  EXPECT_NEAR(top.position[1], 1.0, 1e-13);
  EXPECT_NEAR(top.deformed[0], 1.1, 1e-13);
  EXPECT_NEAR(top.deformed[1], 1.25, 1e-13);
}

// Two mirror planes, x = 0 and x = 2: the images [-2, 0] and [2, 4] close the surface at x = -2
// and x = 4 with the other plane's facets.
TEST(StructureSurface, IsClosedByTheImagesInTwoMirrorPlanes) {
  const auto mesh = rectangle();
  const fem::DofMap<2> dofs(mesh, 2);
  const StructureSurface<2> surface(dofs, {"left", "right"});
  const auto& phi = *surface.level_set();
  for (const double x : {0.0, 1.0, 2.0}) EXPECT_NEAR(phi.value({x, 0.5}), -0.5, 1e-14);
  EXPECT_NEAR(phi.value({3.9, 0.5}), -0.1, 1e-14);
  EXPECT_NEAR(phi.value({-2.2, 0.5}), 0.2, 1e-14);
  EXPECT_NEAR(phi.value({2.0, 1.4}), 0.4, 1e-14);
  EXPECT_THROW(StructureSurface<2>(dofs, {"no such side"}), std::out_of_range);
}

}  // namespace
}  // namespace wmbp::fsi
