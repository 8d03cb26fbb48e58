// The fluid two time steps share, cell by cell, and the point location it relies on. Expectations:
// where a planar body advances, the current fluid of a cut cell lies in the previous fluid, so the
// shared measure is the current one; where it recedes, the previous one (exact, to rounding);
// pieces found by the bucket lattice are those found by testing every piece.
#include "cut/fluid_overlap.hpp"
#include "cut/fluid_quadrature.hpp"
#include "cut/piece_locator.hpp"
#include "mesh/structured_mesh.hpp"
#include "test_bodies.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace wmbp::cut {
namespace {

template <int dim>
double fluid_measure(const FluidDomain<dim>& domain, ActiveIndex a) {
  const Index cell = domain.active_cell(a).cell;
  const CellCut<dim>* cell_cut = domain.cut(cell);
  if (cell_cut == nullptr) return domain.mesh().cell_measure(cell);
  double measure = 0.0;
  for (const SubSimplex<dim>& piece : cell_cut->fluid)
    if (piece.component == domain.active_cell(a).component) measure += piece.measure;
  return measure;
}

/// A half-space body behind a tilted plane moves by a third of a cell, forward (covering) or back.
template <int dim>
void expect_shared_fluid_of_a_moving_plane(bool advancing) {
  const auto mesh = mesh::unit_box_mesh<dim>(8);
  const Vector<dim> normal = test::tilted_normal<dim>(0.4);
  const double shift = (advancing ? 1.0 : -1.0) * 0.3 / 8;
  FluidDomain<dim> previous(mesh), current(mesh);
  previous.update(levelset::HalfSpace<dim>(Point<dim>::Constant(0.5), normal));
  current.update(levelset::HalfSpace<dim>(Point<dim>::Constant(0.5) + shift * normal, normal));
  FluidOverlap<dim> overlap(previous, current);
  int cut_in_both = 0;
  for (ActiveIndex a = 0; a < current.n_active(); ++a) {
    const Index cell = current.active_cell(a).cell;
    const auto shared = overlap.shared_with(a);
    if (previous.kind(cell) == CellKind::hidden) {
      EXPECT_TRUE(shared.empty());
      continue;
    }
    ASSERT_EQ(shared.size(), 1u);
    const ActiveIndex before = previous.active_index(cell, 0);
    EXPECT_EQ(shared[0].previous, before);
    const double expected = advancing ? fluid_measure(current, a) : fluid_measure(previous, before);
    EXPECT_NEAR(shared[0].measure, expected, 1e-14 * mesh.cell_measure(cell));
    cut_in_both += current.kind(cell) == CellKind::cut && previous.kind(cell) == CellKind::cut ? 1 : 0;
  }
  EXPECT_GT(cut_in_both, 0);
}

TEST(CutFluidOverlap, AdvancingPlaneSharesTheCurrentFluid2d) { expect_shared_fluid_of_a_moving_plane<2>(true); }
TEST(CutFluidOverlap, RecedingPlaneSharesThePreviousFluid2d) { expect_shared_fluid_of_a_moving_plane<2>(false); }
TEST(CutFluidOverlap, AdvancingPlaneSharesTheCurrentFluid3d) { expect_shared_fluid_of_a_moving_plane<3>(true); }
TEST(CutFluidOverlap, RecedingPlaneSharesThePreviousFluid3d) { expect_shared_fluid_of_a_moving_plane<3>(false); }

TEST(CutFluidOverlap, ThinWallSidesShareOnlyTheirOwnFluid2d) {
  // a wall h/6 thick moves towards side 1 by a third of its thickness. In a split cell a side-1
  // component lies in the previous side-1 fluid, so it shares all of its measure; a side-0
  // component contains the previous side-0 fluid, so it shares that. No side shares with the other.
  // The previous cuts are refined: the measures are sampled, to a fraction of the leaves they cross.
  const auto mesh = mesh::unit_box_mesh<2>(8);
  const Vector<2> normal = test::tilted_normal<2>(0.3);
  const double thickness = std::sqrt(2.0) / 8 / 6, offset = 0.46;
  FluidDomain<2> previous(mesh), current(mesh);
  previous.update(*test::wall<2>(normal, offset, thickness));
  current.update(*test::wall<2>(normal, offset + thickness / 3, thickness));
  FluidQuadrature<2> before(1), now(1);
  before.rebuild(previous);
  now.rebuild(current);
  FluidOverlap<2> overlap(previous, current);
  double deviation = 0.0, split_measure = 0.0;
  for (ActiveIndex a = 0; a < current.n_active(); ++a) {
    const Index cell = current.active_cell(a).cell;
    if (current.component_count(cell) < 2 || previous.component_count(cell) < 2) continue;
    const bool beyond = normal.dot(now.fluid_centroid(a)) > offset;
    double shared_measure = 0.0;
    for (const SharedFluid& shared : overlap.shared_with(a)) {
      EXPECT_EQ(normal.dot(before.fluid_centroid(shared.previous)) > offset, beyond);
      shared_measure += shared.measure;
    }
    double expected = fluid_measure(current, a);
    if (!beyond) {
      expected = 0.0;
      for (ComponentId k = 0; k < previous.component_count(cell); ++k) {
        const ActiveIndex old = previous.active_index(cell, k);
        if (normal.dot(before.fluid_centroid(old)) < offset) expected += fluid_measure(previous, old);
      }
    }
    deviation += std::abs(shared_measure - expected);
    split_measure += mesh.cell_measure(cell);
  }
  EXPECT_GT(split_measure, 0.0);
  EXPECT_LT(deviation, 0.02 * split_measure);  // 0.6 % here
}

TEST(CutPieceLocator, FindsThePieceThatEveryPieceTestFinds3d) {
  // a tetrahedron refined around a thin wall: hundreds of pieces, two components
  const SimplexVertices<3> corners{Point<3>(0, 0, 0), Point<3>(1, 0.1, 0), Point<3>(0.2, 1, 0), Point<3>(0.1, 0.2, 1)};
  const auto body = test::wall<3>(test::tilted_normal<3>(0.3), 0.4, 0.2);
  VertexValues<3> phi;
  for (int i = 0; i < 4; ++i) phi[i] = body->value(corners[i]);
  CellCutter<3> cutter({.snap = SnapRule::relative_to(1.0), .keep_body_pieces = false});
  CellCut<3> cell_cut;
  cutter.cut(corners, phi, [&](const Point<3>& x) { return body->value(x); }, cell_cut);
  ASSERT_GE(cell_cut.component_count, 2);
  ASSERT_GT(cell_cut.refinement_depth, 0);
  PieceLocator<3> locator;
  locator.index(cell_cut, corners);
  std::mt19937_64 rng(5);
  std::exponential_distribution<double> weight;
  int in_fluid = 0;
  for (int sample = 0; sample < 2000; ++sample) {
    std::array<double, 4> w;
    for (double& wi : w) wi = weight(rng);
    const double sum = w[0] + w[1] + w[2] + w[3];
    Point<3> x = Point<3>::Zero();
    for (int i = 0; i < 4; ++i) x += w[i] / sum * corners[i];
    int expected = -1;
    for (const SubSimplex<3>& piece : cell_cut.fluid) {
      const auto lambda = barycentric_coordinates<3>(piece_vertices(cell_cut, piece), x);
      if (*std::min_element(lambda.begin(), lambda.end()) >= -1e-12) {
        expected = piece.component;
        break;
      }
    }
    EXPECT_EQ(locator.component_at(x), expected);
    in_fluid += expected >= 0 ? 1 : 0;
  }
  EXPECT_GT(in_fluid, 1000);
}

}  // namespace
}  // namespace wmbp::cut
