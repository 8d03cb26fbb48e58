// Penalty contact against rigid walls (thesis Eqs. 3.14, 3.42-3.45): gaps and normals of plane,
// cone and facet walls against hand values; the force on a rigidly translated block in the contact
// layer against the analytic integral of gamma_c (eps_c - Delta), planar, axisymmetric (weight
// 2 pi r, with a conic flange) and 3D; the static penetration of an elastic bar pushed against a
// plane against the two springs in series; the crossing check; the rebound of a stiff block
// thrown at a wall, stepped with Newmark and contact, against the rigid mass on a penalty spring.
#include "core/errors.hpp"
#include "mesh/structured_mesh.hpp"
#include "structure/contact.hpp"
#include "structure/elastic_structure.hpp"
#include "support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace wmbp::structure::testing {
namespace {

using std::numbers::pi;

TEST(ContactWalls, PlaneGapAndNormal) {
  const PlaneWall<2> line("line", {0.0, 1.0}, {0.0, 2.0});
  const auto below = line.gap({3.0, 0.25});
  EXPECT_NEAR(below.gap, 0.75, 1e-15);
  EXPECT_NEAR(below.normal[1], 1.0, 1e-15);
  EXPECT_NEAR(line.gap({0.0, 1.5}).gap, -0.5, 1e-15);  // inside the wall
  // the plane x + y + z = 1, the wall beyond it: distance of the origin 1 / sqrt(3)
  const PlaneWall<3> plane("plane", {1.0, 0.0, 0.0}, {1.0, 1.0, 1.0});
  const auto origin = plane.gap(Point<3>::Zero());
  EXPECT_NEAR(origin.gap, 1.0 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(origin.normal.dot(Vector<3>::Ones()), std::sqrt(3.0), 1e-15);
}

TEST(ContactWalls, ConeGapAndNormalDependOnTheAngularPosition) {
  // cone of half-angle 60 degrees about +z from the origin, the wall inside it
  const ConeWall<3> cone("cone", Point<3>::Zero(), {0.0, 0.0, 2.0}, pi / 3.0);
  const double c = 0.5, s = std::sqrt(3.0) / 2.0;
  const auto on_x = cone.gap({1.0, 0.0, 0.0});  // distance to the generator (s, 0, c): |x x t| = c
  EXPECT_NEAR(on_x.gap, c, 1e-14);
  EXPECT_NEAR((on_x.normal - Vector<3>(-c, 0.0, s)).norm(), 0.0, 1e-14);
  const auto on_y = cone.gap({0.0, 2.0, 1.0});  // rho = 2, s = 1: 2 c - s
  EXPECT_NEAR(on_y.gap, 2.0 * c - s, 1e-14);
  EXPECT_NEAR((on_y.normal - Vector<3>(0.0, -c, s)).norm(), 0.0, 1e-14);
  EXPECT_NEAR(cone.gap({0.0, 0.0, 1.0}).gap, -s, 1e-14);  // on the axis, inside the wall
  // the same cone in the meridian plane (r, z) of an axisymmetric structure
  const ConeWall<2> meridian("cone", Point<2>::Zero(), {0.0, 1.0}, pi / 3.0);
  EXPECT_NEAR(meridian.gap({2.0, 1.0}).gap, 2.0 * c - s, 1e-14);
  EXPECT_NEAR((meridian.gap({2.0, 1.0}).normal - Vector<2>(-c, s)).norm(), 0.0, 1e-14);
  EXPECT_THROW(ConeWall<2>("flat", Point<2>::Zero(), {0.0, 1.0}, pi), std::invalid_argument);
}

TEST(ContactWalls, FacetWallIsTheDistanceToTheNearestTaggedFacet) {
  // the top side y = 1 of a background unit-square mesh, the wall above it
  const auto square = mesh::unit_box_mesh<2>(4);
  const FacetWall<2> top("top of the fluid mesh", square, "top");
  const auto inside = top.gap({0.3, 0.8});
  EXPECT_NEAR(inside.gap, 0.2, 1e-15);
  EXPECT_NEAR((inside.normal - Vector<2>(0.0, 1.0)).norm(), 0.0, 1e-15);
  const auto beyond_the_end = top.gap({1.5, 0.8});  // nearest the corner (1, 1)
  EXPECT_NEAR(beyond_the_end.gap, std::hypot(0.5, 0.2), 1e-15);
  EXPECT_NEAR((beyond_the_end.normal - Vector<2>(-0.5, 0.2) / std::hypot(0.5, 0.2)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(top.gap({0.6, 1.25}).gap, -0.25, 1e-15);  // inside the wall
  // the side z = 1 of a unit cube, triangulated
  const auto cube = mesh::unit_box_mesh<3>(2);
  const FacetWall<3> back("back", cube, "back");
  EXPECT_NEAR(back.gap({0.3, 0.55, 0.7}).gap, 0.3, 1e-15);
  EXPECT_NEAR(back.gap({0.3, 0.55, 0.7}).normal[2], 1.0, 1e-15);
  EXPECT_NEAR(back.gap({1.2, 0.5, 0.7}).gap, std::hypot(0.2, 0.3), 1e-15);  // nearest the edge x = z = 1
  EXPECT_THROW(FacetWall<2>("none", square, "no such side"), std::out_of_range);
}

const ElasticMaterial soft = ElasticMaterial::from_young_poisson(1.0e6, 0.3, 1000.0);
constexpr ContactParameters parameters{.penalty = 1e4, .layer = 1e-4, .mesh_size = 1e-4};

/// The force, area and gap of a block translated by `shift` into the layer of a wall parallel to
/// its top face, and the virtual work of the assembled terms on a translation along n_w.
template <int dim, class Coords>
void expect_translated_block_force(const mesh::SimplexMesh<dim>& mesh, double top, double area, int degree) {
  const fem::DofMap<dim> dofs(mesh, degree);
  const double gap0 = 0.3e-3, shift = 0.25e-3;  // Delta = 0.05 mm, chi = gamma_c (eps_c - Delta)
  const auto wall = std::make_shared<PlaneWall<dim>>("lid", Point<dim>(Point<dim>::Unit(dim - 1) * (top + gap0)),
                                                     Vector<dim>::Unit(dim - 1));
  const ContactModel<dim, Coords> contact(dofs, {wall}, parameters, {dim == 2 ? "top" : "back"});
  const Eigen::VectorXd d = interpolate_displacement<dim>(dofs, [&](const Point<dim>&) {
    return Vector<dim>(shift * Vector<dim>::Unit(dim - 1));
  });
  const double traction = parameters.stiffness() * (parameters.layer - (gap0 - shift));
  const auto report = contact.report(d);
  EXPECT_NEAR(report.force[dim - 1] / (-traction * area), 1.0, 1e-12);
  EXPECT_NEAR(report.force.head(dim - 1).norm(), 0.0, 1e-12 * traction * area);
  EXPECT_NEAR(report.active_area / area, 1.0, 1e-12);
  EXPECT_NEAR(report.min_gap, gap0 - shift, 1e-15);
  EXPECT_NEAR(report.layer_penetration, parameters.layer - (gap0 - shift), 1e-15);
  EXPECT_EQ(report.closest_wall, "lid");
  // w^T (F_c - C_h d) = -(chi, w . n_w) = force . w for the translation w = n_w
  const auto system = contact.assemble(d);
  const Eigen::VectorXd w = interpolate_displacement<dim>(dofs, [](const Point<dim>&) { return Vector<dim>::Unit(dim - 1); });
  EXPECT_NEAR(w.dot(system.load - system.matrix * d) / report.force[dim - 1], 1.0, 1e-10);
  // out of the layer: no force
  EXPECT_EQ(contact.report(Eigen::VectorXd::Zero(d.size())).active_area, 0.0);
  EXPECT_EQ(contact.assemble(Eigen::VectorXd::Zero(d.size())).load.norm(), 0.0);
}

TEST(ContactModel, TranslatedBlockFeelsThePenaltyIntegralPlanar) {
  const auto mesh = mesh::structured_simplex_mesh<2>({0.0, 0.0}, {4e-3, 1e-3}, {8, 2});
  expect_translated_block_force<2, fem::Cartesian<2>>(mesh, 1e-3, 4e-3, 2);
  expect_translated_block_force<2, fem::Cartesian<2>>(mesh, 1e-3, 4e-3, 1);
}

TEST(ContactModel, FacetWallOfAFluidMeshActsAsItsPlane) {
  // the fluid channel around the block, its top side 0.3 mm above the block: the same force as
  // the plane wall of expect_translated_block_force
  const auto mesh = mesh::structured_simplex_mesh<2>({0.0, 0.0}, {4e-3, 1e-3}, {8, 2});
  const auto channel = mesh::structured_simplex_mesh<2>({-1e-3, -1e-3}, {5e-3, 1.3e-3}, {12, 5});
  const fem::DofMap<2> dofs(mesh, 2);
  const ContactModel<2> contact(dofs, {std::make_shared<FacetWall<2>>("channel top", channel, "top")}, parameters, {"top"});
  const Eigen::VectorXd d = interpolate_displacement<2>(dofs, [](const Point<2>&) { return Vector<2>(0.0, 0.25e-3); });
  const double traction = parameters.stiffness() * (parameters.layer - 0.05e-3);
  EXPECT_NEAR(contact.report(d).force[1] / (-traction * 4e-3), 1.0, 1e-10);
}

TEST(ContactModel, TranslatedBlockFeelsThePenaltyIntegralAxisymmetric) {
  // an annulus r in [2, 6] mm: the top face of the solid of revolution has the area pi (r2^2 - r1^2)
  const auto mesh = mesh::structured_simplex_mesh<2>({2e-3, 0.0}, {6e-3, 1e-3}, {8, 2});
  expect_translated_block_force<2, fem::Axisymmetric>(mesh, 1e-3, pi * (36e-6 - 4e-6), 2);
}

TEST(ContactModel, TranslatedBlockFeelsThePenaltyIntegral3D) {
  const auto mesh = mesh::structured_simplex_mesh<3>(Point<3>::Zero(), {3e-3, 2e-3, 1e-3}, {3, 2, 1});
  expect_translated_block_force<3, fem::Cartesian<3>>(mesh, 1e-3, 6e-6, 2);
}

TEST(ContactModel, AnnulusUnderAConicFlangeFeelsTheRadiallyVaryingPenalty) {
  // a nearly flat conic flange above an annulus r in [r1, r2]: the normal gap grows linearly
  // with r, Delta(r) = Delta_1 + (r - r1) cos(alpha), and the axial force on the revolution is
  //   F_z = -gamma_c sin(alpha) int_{r1}^{r2} (eps_c - Delta(r)) 2 pi r dr
  const double r1 = 2e-3, r2 = 7e-3, top = 1e-3, alpha = 89.0 * pi / 180.0, vertical_gap = 0.3e-3, shift = 0.25e-3;
  const auto mesh = mesh::structured_simplex_mesh<2>({r1, 0.0}, {r2, top}, {10, 2});
  const fem::DofMap<2> dofs(mesh, 2);
  const Point<2> vertex(0.0, top + vertical_gap - r1 / std::tan(alpha));
  const ContactParameters wide{.penalty = 1e4, .layer = 0.2e-3, .mesh_size = 1e-4};
  const ContactModel<2, fem::Axisymmetric> contact(
      dofs, {std::make_shared<ConeWall<2>>("superior flange", vertex, Vector<2>(0.0, 1.0), alpha)}, wide, {"top"});
  const Eigen::VectorXd d = interpolate_displacement<2>(dofs, [&](const Point<2>&) { return Vector<2>(0.0, shift); });
  const double gap1 = (vertical_gap - shift) * std::sin(alpha), slope = std::cos(alpha);
  ASSERT_LT(gap1 + (r2 - r1) * slope, wide.layer);  // all of the top face is in the layer
  // int (eps - gap1 - slope (r - r1)) r dr, exactly
  const double a = wide.layer - gap1 + slope * r1;
  const double moment = a * (r2 * r2 - r1 * r1) / 2.0 - slope * (r2 * r2 * r2 - r1 * r1 * r1) / 3.0;
  const auto report = contact.report(d);
  EXPECT_NEAR(report.force[1] / (-wide.stiffness() * std::sin(alpha) * 2.0 * pi * moment), 1.0, 1e-10);
  EXPECT_NEAR(report.force[0] / (wide.stiffness() * std::cos(alpha) * 2.0 * pi * moment), 1.0, 1e-10);
  EXPECT_NEAR(report.min_gap, gap1, 1e-12);
  EXPECT_NEAR(report.active_area / (pi * (r2 * r2 - r1 * r1)), 1.0, 1e-12);
}

/// Solves K d + C_h(d) d = F_c(d) with the prescribed motion by fixed point on the active set.
template <int dim, class Coords>
Eigen::VectorXd static_equilibrium(const ElasticStructure<dim, Coords>& structure, const ContactModel<dim, Coords>& contact,
                                   int iterations) {
  Eigen::VectorXd d = structure.at_rest(0.0).displacement;
  for (int k = 0; k < iterations; ++k) {
    const auto system = contact.assemble(d);
    const ConstrainedSolver solver(Eigen::SparseMatrix<double>(structure.matrices().stiffness + system.matrix),
                                   structure.motion().dofs());
    d = solver.solve(system.load, structure.motion().values(0.0));
  }
  return d;
}

TEST(ContactModel, StaticBarPressedAgainstAPlanePenetratesAsTwoSpringsInSeries) {
  // a bar [0, L] x [0, H] in confined compression (u_y = 0 on its sides), its holder at x = 0
  // pushed by delta towards a wall at the gap g0 from its free end: the bar, of stiffness
  // k_s = (lambda + 2 mu) / L per area, and the penalty, k_c = gamma_c0 / h, share the overlap
  //   delta - (g0 - eps_c):  eps_c - Delta = k_s (delta - g0 + eps_c) / (k_s + k_c).
  const double length = 10e-3, height = 1e-3, gap0 = 0.2e-3, delta = 0.3e-3;
  const auto mesh = mesh::structured_simplex_mesh<2>({0.0, 0.0}, {length, height}, {10, 2});
  const ElasticStructure<2> bar(mesh, soft,
                                {PrescribedMotion<2>{"left", {true, false},
                                                     [=](const Point<2>&, double) { return Vector<2>(delta, 0.0); }},
                                 held<2>("bottom", {false, true}), held<2>("top", {false, true})});
  const auto wall = std::make_shared<PlaneWall<2>>("wall", Point<2>(length + gap0, 0.0), Vector<2>(1.0, 0.0));
  const ContactModel<2> contact(bar.dofs(), {wall}, parameters, {"right"});
  const Eigen::VectorXd d = static_equilibrium(bar, contact, 4);
  const double k_bar = (soft.lambda + 2.0 * soft.mu) / length, k_contact = parameters.stiffness();
  const double penetration = k_bar * (delta - gap0 + parameters.layer) / (k_bar + k_contact);
  const auto report = contact.report(d);
  std::printf("bar against a plane: eps_c - Delta = %.6e m (springs in series %.6e m), force %.6e N/m\n",
              report.layer_penetration, penetration, report.force[0]);
  EXPECT_NEAR(report.layer_penetration / penetration, 1.0, 1e-9);
  EXPECT_NEAR(report.force[0] / (-k_contact * penetration * height), 1.0, 1e-9);
  // the bar's own compression carries the same force: sigma_xx H = (lambda + 2 mu) (u(L) - delta) / L H
  const double tip = d[displacement_layout(bar.dofs()).global(0, mesh.n_vertices() - 1)];
  EXPECT_NEAR((soft.lambda + 2.0 * soft.mu) * (tip - delta) / length * height / report.force[0], 1.0, 1e-9);
}

TEST(ContactModel, CrossingTheWallIsANumericalFailureNamingWallPlaceAndDepth) {
  const auto mesh = mesh::structured_simplex_mesh<2>({0.0, 0.0}, {4e-3, 1e-3}, {4, 1});
  const fem::DofMap<2> dofs(mesh, 2);
  const auto wall = std::make_shared<PlaneWall<2>>("inferior flange", Point<2>(0.0, -0.1e-3), Vector<2>(0.0, -1.0));
  const ContactModel<2> contact(dofs, {wall}, {.penalty = 1e4, .layer = 1e-4, .mesh_size = 1e-4});
  // bent down, x^2 / (4 mm)^2 * 0.35 mm: the corner (4, 0) mm ends 0.25 mm beyond the wall
  const Eigen::VectorXd d = interpolate_displacement<2>(dofs, [](const Point<2>& x) {
    return Vector<2>(0.0, -0.35e-3 * x[0] * x[0] / 16e-6);
  });
  EXPECT_NO_THROW(contact.check_penetration(Eigen::VectorXd::Zero(d.size()), 0.0));
  try {
    contact.check_penetration(d, 0.0125);
    ADD_FAILURE() << "no NumericalFailure";
  } catch (const NumericalFailure& failure) {
    const std::string message = failure.what();
    std::printf("%s\n", message.c_str());
    EXPECT_EQ(failure.time(), 0.0125);
    EXPECT_NE(message.find("inferior flange"), std::string::npos);
    EXPECT_NE(message.find("(4.0000, 0.0000) mm"), std::string::npos);
    EXPECT_NE(message.find("0.25 mm beyond"), std::string::npos);
    // gamma_c0 / h * eps_c = 1e4 Pa / 0.1 mm * 0.1 mm
    EXPECT_NE(message.find("at most gamma_c0 eps_c / h = 10 kPa"), std::string::npos);
  }
  EXPECT_THROW(ContactModel<2>(dofs, {wall}, {.penalty = 1e4, .layer = 1e-4, .mesh_size = 0.0}), std::invalid_argument);
}

TEST(ContactModel, StiffBlockRebondsFromTheLayerLikeARigidMassOnThePenaltySpring) {
  // a free block, far stiffer than the penalty, thrown at v0 against a wall: in the layer it is a
  // mass m on the spring k = gamma_c A, so it reaches eps_c - Delta = v0 sqrt(m / k) and leaves
  // with -v0 after half a period pi sqrt(m / k). Newmark with contact, 200 steps per contact.
  const double width = 2e-3, height = 1e-3, speed = 0.1;
  const auto mesh = mesh::structured_simplex_mesh<2>({0.0, 0.0}, {width, height}, {4, 2});
  const auto stiff = ElasticMaterial::from_young_poisson(1e12, 0.3, 1000.0);
  const ElasticStructure<2> block(mesh, stiff, {});
  const double gap0 = parameters.layer + 0.5e-6;
  const auto wall = std::make_shared<PlaneWall<2>>("wall", Point<2>(0.0, height + gap0), Vector<2>(0.0, 1.0));
  const ContactModel<2> contact(block.dofs(), {wall}, parameters, {"top"});
  const double mass = stiff.density * width * height, spring = parameters.stiffness() * width;
  const double contact_time = pi * std::sqrt(mass / spring);
  auto initial = block.at_rest(0.0);
  initial.velocity = interpolate_displacement<2>(block.dofs(), [&](const Point<2>&) { return Vector<2>(0.0, speed); });
  NewmarkScheme<2> newmark(block.matrices(), block.motion(), contact_time / 200.0, initial);
  double deepest = 0.0;
  for (int n = 0; n < 300; ++n)
    deepest = std::max(deepest, advance_with_contact(newmark, block.matrices(), block.motion(), contact).layer_penetration);
  const double rebound = newmark.state().velocity[displacement_layout(block.dofs()).global(1, 0)];
  std::printf("stiff block: deepest eps_c - Delta %.5e m (rigid mass on spring %.5e m), rebound %.5f m/s (%.5f)\n",
              deepest, speed * std::sqrt(mass / spring), rebound, -speed);
  EXPECT_NEAR(deepest / (speed * std::sqrt(mass / spring)), 1.0, 5e-3);
  EXPECT_NEAR(rebound / -speed, 1.0, 5e-3);
}

}  // namespace
}  // namespace wmbp::structure::testing
