// The fluid domain of a background mesh: classification, active cells, XFEM dofs, facet sets and
// physical quadrature. Expectations: without bodies the domain is the fitted P1 space; a disc is
// cut exactly where the interpolant changes sign, with interface and boundary measures converging
// to the exact ones; a planar cut 1e-12 from a face keeps one dof per vertex; a wall thinner than
// a cell gives the vertices under it one copy per side and no facet across it.
#include "cut/fluid_domain.hpp"
#include "cut/fluid_quadrature.hpp"
#include "fem/dof_map.hpp"
#include "fem/facet_values.hpp"
#include "levelset/booleans.hpp"
#include "levelset/shapes.hpp"
#include "mesh/structured_mesh.hpp"
#include "test_bodies.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <numbers>
#include <set>

namespace wmbp::cut {
namespace {

using test::wall;

/// |Ω_h| from the quadrature of the cut cells and the measures of the whole ones.
template <int dim>
double fluid_measure(const FluidDomain<dim>& domain, const FluidQuadrature<dim>& quadrature) {
  double measure = 0.0;
  for (ActiveIndex a = 0; a < domain.n_active(); ++a) {
    if (const fem::Quadrature<dim>* rule = quadrature.cut_cell_rule(a))
      for (const double w : rule->weights) measure += w;
    else
      measure += domain.mesh().cell_measure(domain.active_cell(a).cell);
  }
  return measure;
}

template <int dim>
void expect_fitted_p1_space() {
  const auto mesh = mesh::unit_box_mesh<dim>(3);
  FluidDomain<dim> domain(mesh);
  domain.update(levelset::HalfSpace<dim>(Point<dim>::Constant(-5.0), Vector<dim>::Ones()));
  const fem::DofMap<dim> fitted(mesh, 1);
  ASSERT_EQ(domain.n_active(), mesh.n_cells());
  EXPECT_EQ(domain.n_cut_cells(), 0);
  EXPECT_EQ(domain.n_dofs(), mesh.n_vertices());
  EXPECT_TRUE(domain.hidden_dofs().empty());
  for (ActiveIndex a = 0; a < domain.n_active(); ++a) {
    EXPECT_EQ(domain.active_cell(a).cell, a);
    EXPECT_TRUE(domain.is_whole_cell(a));
    const auto dofs = domain.cell_dofs(a);
    const auto expected = fitted.cell_dofs(a);
    EXPECT_TRUE(std::equal(dofs.begin(), dofs.end(), expected.begin()));
  }
  EXPECT_EQ(Index(domain.facets().size()), mesh.n_facets() - Index(mesh.boundary_facets().size()));
  EXPECT_EQ(domain.n_ghost_facets(), 0);
  fem::FacetValues<dim, 1> values(1);
  for (const FluidFacet& facet : domain.facets()) {
    values.reinit(mesh, facet.facet);
    EXPECT_EQ(domain.joint_dofs(facet), values.joint_dofs(fitted));
  }
}

TEST(CutMeshWithoutBodies, IsTheFittedP1Space2d) { expect_fitted_p1_space<2>(); }
TEST(CutMeshWithoutBodies, IsTheFittedP1Space3d) { expect_fitted_p1_space<3>(); }

TEST(CutMeshDisc, CellsAreCutWhereTheInterpolantChangesSign) {
  const auto mesh = mesh::unit_box_mesh<2>(20);
  const Point<2> centre(0.48, 0.53);
  const double radius = 0.3;
  FluidDomain<2> domain(mesh);
  domain.update(levelset::Ball<2>(centre, radius));
  Index fluid = 0, cut = 0;
  for (Index c = 0; c < mesh.n_cells(); ++c) {
    int positive = 0;
    for (const Index v : mesh.cell(c)) positive += domain.vertex_values()[v] > 0.0 ? 1 : 0;
    const CellKind expected = positive == 0 ? CellKind::hidden : positive == 3 ? CellKind::fluid : CellKind::cut;
    EXPECT_EQ(domain.kind(c), expected) << c;
    EXPECT_EQ(domain.cut(c) != nullptr, expected == CellKind::cut);
    fluid += expected == CellKind::fluid ? 1 : 0;
    cut += expected == CellKind::cut ? 1 : 0;
  }
  EXPECT_EQ(domain.n_cut_cells(), cut);
  EXPECT_EQ(domain.n_active(), fluid + cut);
  // no thin feature: one dof per vertex that some active cell uses, the others hidden
  EXPECT_EQ(domain.n_dofs(), mesh.n_vertices());
  std::set<Index> used;
  for (ActiveIndex a = 0; a < domain.n_active(); ++a)
    for (const Index dof : domain.cell_dofs(a)) used.insert(dof);
  EXPECT_EQ(Index(used.size() + domain.hidden_dofs().size()), mesh.n_vertices());
  for (const Index dof : domain.hidden_dofs()) {
    EXPECT_TRUE(domain.is_hidden(dof));
    EXPECT_EQ(used.count(dof), 0u);
    EXPECT_LT(domain.vertex_values()[domain.dof_vertex(dof)], 0.0);
  }
  for (const FluidFacet& facet : domain.facets()) {
    const auto& cells = mesh.facet(facet.facet).cells;
    EXPECT_EQ(facet.ghost, domain.kind(cells[0]) == CellKind::cut || domain.kind(cells[1]) == CellKind::cut);
    EXPECT_EQ(domain.active_cell(facet.sides[0]).cell, cells[0]);
    EXPECT_EQ(domain.active_cell(facet.sides[1]).cell, cells[1]);
  }
  EXPECT_GT(domain.n_ghost_facets(), 0);
}

TEST(CutMeshDisc, QuadratureMeasuresConvergeAtSecondOrder) {
  const Point<2> centre(0.48, 0.53);
  const double radius = 0.3;
  std::vector<double> area_errors, length_errors;
  for (const int n : {16, 32, 64}) {
    const auto mesh = mesh::unit_box_mesh<2>(n);
    FluidDomain<2> domain(mesh);
    domain.update(levelset::Ball<2>(centre, radius));
    FluidQuadrature<2> quadrature(2);
    quadrature.rebuild(domain);
    const double area = fluid_measure(domain, quadrature);
    double length = 0.0;
    for (const InterfacePoints<2>& piece : quadrature.interface())
      for (int q = 0; q < piece.rule.size(); ++q) {
        length += piece.rule.weights[q];
        // the normal points into the fluid, away from the disc
        EXPECT_GT(piece.normals[q].dot(piece.rule.points[q] - centre), 0.95 * radius);
      }
    double boundary = 0.0;
    for (const BoundaryPiece<2>& piece : quadrature.boundary()) {
      for (const double w : piece.rule.weights) boundary += w;
      EXPECT_NE(piece.tag, mesh::no_tag);
      EXPECT_NEAR(piece.outward_normal.dot(piece.rule.points[0] - Point<2>(0.5, 0.5)), 0.5, 1e-14);
    }
    EXPECT_NEAR(boundary, 4.0, 1e-13);
    area_errors.push_back(std::abs(area - (1.0 - std::numbers::pi * radius * radius)));
    length_errors.push_back(std::abs(length - 2.0 * std::numbers::pi * radius));
  }
  for (std::size_t k = 1; k < area_errors.size(); ++k) {
    EXPECT_NEAR(std::log2(area_errors[k - 1] / area_errors[k]), 2.0, 0.3);
    EXPECT_NEAR(std::log2(length_errors[k - 1] / length_errors[k]), 2.0, 0.3);
  }
}

TEST(CutMeshPlanarFilm, AFilmAlongAFaceKeepsOneDofPerVertex) {
  // the plane z = 1/2 - 1e-12 leaves a fluid film 1e-12 thin in the layer below the mesh plane
  // z = 1/2: its cells meet their neighbours through strips 1e-12 wide, which must join them
  const auto mesh = mesh::unit_box_mesh<3>(4);
  FluidDomain<3> domain(mesh);
  domain.update(levelset::HalfSpace<3>(Point<3>(0.5, 0.5, 0.5 - 1e-12), Vector<3>(0.0, 0.0, 1.0)));
  EXPECT_EQ(domain.n_cut_cells(), 96);  // every tetrahedron of the layer
  EXPECT_EQ(domain.n_dofs(), mesh.n_vertices());
  std::vector<int> facets_of_active(domain.n_active(), 0);
  for (const FluidFacet& facet : domain.facets())
    for (const ActiveIndex side : facet.sides) ++facets_of_active[side];
  for (ActiveIndex a = 0; a < domain.n_active(); ++a) EXPECT_GE(facets_of_active[a], 2) << a;
}

/// A wall of thickness h_K / 6 (h_K the longest edge) across the unit box, tilted against the
/// mesh: every active cell and every dof lies on one side, and no fluid facet crosses it.
template <int dim>
void expect_copies_on_each_side(int n) {
  const auto mesh = mesh::unit_box_mesh<dim>(n);
  Vector<dim> normal = Vector<dim>::Zero();
  normal[0] = std::cos(0.2);
  normal[1] = std::sin(0.2);
  const double offset = 0.53, thickness = std::sqrt(double(dim)) / n / 6.0;
  FluidDomain<dim> domain(mesh);
  domain.update(*wall<dim>(normal, offset, thickness));
  FluidQuadrature<dim> quadrature(1);
  quadrature.rebuild(domain);

  Index split = 0;
  for (Index c = 0; c < mesh.n_cells(); ++c) split += domain.component_count(c) >= 2 ? 1 : 0;
  EXPECT_GT(split, 0);
  EXPECT_GT(domain.n_dofs(), mesh.n_vertices());
  std::vector<int> side_of_active(domain.n_active());
  for (ActiveIndex a = 0; a < domain.n_active(); ++a)
    side_of_active[a] = normal.dot(quadrature.fluid_centroid(a)) > offset ? 1 : 0;
  for (const FluidFacet& facet : domain.facets())
    EXPECT_EQ(side_of_active[facet.sides[0]], side_of_active[facet.sides[1]]) << facet.facet;
  std::vector<int> side_of_dof(domain.n_dofs(), -1);
  for (ActiveIndex a = 0; a < domain.n_active(); ++a)
    for (const Index dof : domain.cell_dofs(a)) {
      if (side_of_dof[dof] < 0) side_of_dof[dof] = side_of_active[a];
      EXPECT_EQ(side_of_dof[dof], side_of_active[a]) << dof;
    }
  // the copies beyond the first are those of vertices that the fluid reaches from both sides
  for (Index dof = mesh.n_vertices(); dof < domain.n_dofs(); ++dof) {
    EXPECT_NE(side_of_dof[dof], side_of_dof[domain.dof_vertex(dof)]);
    EXPECT_LT(std::abs(normal.dot(domain.dof_point(dof)) - offset), 2.0 * std::sqrt(double(dim)) / n);
  }
}

TEST(CutMeshThinWall, VerticesUnderTheWallGetOneCopyPerSide2d) { expect_copies_on_each_side<2>(16); }
TEST(CutMeshThinWall, VerticesUnderTheWallGetOneCopyPerSide3d) { expect_copies_on_each_side<3>(6); }

/// The divergence theorem for the field x on the quadrature of Ω_h: the interface (normals into the
/// fluid reversed) and the background boundary close the fluid, ∮ x . n = dim |Ω_h|, also where
/// refined cells meet cells or leaves that see another fluid part on their shared facet.
template <int dim>
void expect_closed_domain(const levelset::LevelSet<dim>& bodies, int n) {
  const auto mesh = mesh::unit_box_mesh<dim>(n);
  FluidDomain<dim> domain(mesh);
  domain.update(bodies);
  FluidQuadrature<dim> quadrature(1);
  quadrature.rebuild(domain);
  const double volume = fluid_measure(domain, quadrature);
  double flux = 0.0;
  for (const InterfacePoints<dim>& piece : quadrature.interface())
    for (int q = 0; q < piece.rule.size(); ++q) flux -= piece.rule.weights[q] * piece.rule.points[q].dot(piece.normals[q]);
  for (const BoundaryPiece<dim>& piece : quadrature.boundary())
    for (int q = 0; q < piece.rule.size(); ++q)
      flux += piece.rule.weights[q] * piece.rule.points[q].dot(piece.outward_normal);
  EXPECT_NEAR(flux, dim * volume, 1e-13);
}

TEST(CutMeshClosure, ThinWallDomainIsClosed2d) {
  expect_closed_domain<2>(*wall<2>(Vector<2>(std::cos(0.2), std::sin(0.2)), 0.53, std::sqrt(2.0) / 16 / 6), 16);
}

TEST(CutMeshClosure, ThinWallDomainIsClosed3d) {
  expect_closed_domain<3>(*wall<3>(Vector<3>(std::cos(0.2), std::sin(0.2), 0.0), 0.53, std::sqrt(3.0) / 6 / 6), 6);
}

TEST(CutMeshClosure, RefinedBallDomainIsClosed3d) {
  // a small ball on a coarse mesh: its cells are refined, their neighbours are not
  expect_closed_domain<3>(levelset::Ball<3>(Point<3>(0.52, 0.47, 0.5), 0.11), 4);
}

/// Fluid that the bodies close off within one cell shares no facet with the rest: its dofs would
/// be its own, with nothing to fix its pressure. Here two boxes cut the corner (1, 0), which one
/// triangle of the uniform split holds, off from the strip x < 0.33: the corner cell goes to the
/// body, its corner vertex is hidden, and the strip's domain stays closed.
TEST(CutMeshPocket, AFluidPocketInsideOneCellGoesToTheBody) {
  const double side = 0.02, strip = 0.33;  // the pocket [1 - side, 1] x [0, side] in cells of 0.1
  const levelset::Union<2> bodies(
      {std::make_shared<levelset::Box<2>>(Point<2>(strip, -1.0), Point<2>(1.0 - side, 2.0)),
       std::make_shared<levelset::Box<2>>(Point<2>(strip, side), Point<2>(2.0, 2.0))});
  const auto mesh = mesh::unit_box_mesh<2>(10);
  FluidDomain<2> domain(mesh);
  domain.update(bodies);

  Index corner = 0;
  while ((mesh.vertex(corner) - Point<2>(1.0, 0.0)).norm() > 1e-12) ++corner;
  std::vector<Index> corner_cells;
  for (Index c = 0; c < mesh.n_cells(); ++c)
    if (std::ranges::count(mesh.cell(c), corner) > 0) corner_cells.push_back(c);
  ASSERT_EQ(corner_cells.size(), 1u);
  EXPECT_EQ(domain.kind(corner_cells[0]), CellKind::hidden);
  EXPECT_EQ(domain.component_count(corner_cells[0]), 0);
  EXPECT_TRUE(domain.is_hidden(corner));

  std::vector<bool> on_a_facet(domain.n_active(), false);
  for (const FluidFacet& facet : domain.facets()) on_a_facet[facet.sides[0]] = on_a_facet[facet.sides[1]] = true;
  EXPECT_EQ(std::ranges::count(on_a_facet, false), 0);
  FluidQuadrature<2> quadrature(1);
  quadrature.rebuild(domain);
  EXPECT_NEAR(fluid_measure(domain, quadrature), strip, 1e-12);
  expect_closed_domain(bodies, 10);
}

TEST(CutMeshUpdate, ReusedDomainEqualsAFreshOne) {
  const auto mesh = mesh::unit_box_mesh<2>(12);
  const levelset::Ball<2> disc(Point<2>(0.4, 0.5), 0.27);
  const auto slab = wall<2>(Vector<2>(1.0, 0.0), 0.61, 0.02);
  FluidDomain<2> reused(mesh), fresh(mesh);
  reused.update(*slab);
  reused.update(disc);
  fresh.update(disc);
  ASSERT_EQ(reused.n_active(), fresh.n_active());
  ASSERT_EQ(reused.n_dofs(), fresh.n_dofs());
  EXPECT_EQ(reused.n_cut_cells(), fresh.n_cut_cells());
  for (ActiveIndex a = 0; a < fresh.n_active(); ++a) {
    const auto first = reused.cell_dofs(a), second = fresh.cell_dofs(a);
    EXPECT_TRUE(std::equal(first.begin(), first.end(), second.begin()));
  }
  ASSERT_EQ(reused.facets().size(), fresh.facets().size());
  EXPECT_TRUE(std::equal(reused.hidden_dofs().begin(), reused.hidden_dofs().end(), fresh.hidden_dofs().begin(),
                         fresh.hidden_dofs().end()));
}

TEST(CutMeshBand, VertexValuesAreClampedToTheNarrowBand) {
  const auto mesh = mesh::unit_box_mesh<3>(8);
  FluidDomain<3> domain(mesh, {.band_width = 2.5});
  const levelset::Ball<3> ball(Point<3>(0.5, 0.5, 0.5), 0.2);
  domain.update(ball);
  double largest_diameter = 0.0;
  for (Index c = 0; c < mesh.n_cells(); ++c) largest_diameter = std::max(largest_diameter, mesh.cell_diameter(c));
  const double band = 2.5 * largest_diameter;
  for (Index v = 0; v < mesh.n_vertices(); ++v) {
    const double exact = ball.value(mesh.vertex(v));
    EXPECT_DOUBLE_EQ(domain.vertex_values()[v], std::clamp(exact, -band, band));
  }
  EXPECT_THROW(FluidDomain<3>(mesh, {.band_width = 2.0}), std::invalid_argument);
}

}  // namespace
}  // namespace wmbp::cut
