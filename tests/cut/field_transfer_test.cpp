// Carrying P1 XFEM fields from one time step's fluid domain to the next (thesis Eq. 3.39), fast
// cases; the expectations are stated in transfer_test_cases.hpp. Also: a step longer than a cell
// is bridged by layered extrapolation and reported; a body at rest keeps every dof.
#include "transfer_test_cases.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace wmbp::cut::test {
namespace {

TEST(CutTransferLinear, DiscTranslatedByFractionsOfACell2d) {
  const auto mesh = mesh::unit_box_mesh<2>(20);
  const Vector<2> step_length = 0.3 * unit_box_cell_diameter<2>(20) * Vector<2>(std::cos(0.4), std::sin(0.4));
  MovingScene<2> scene(mesh, translated<2>(std::make_shared<levelset::Ball<2>>(Point<2>(0.35, 0.4), 0.2),
                                           [=](double step) { return Vector<2>(step * step_length); }));
  const TransferStatistics total = expect_linear_field_carried_exactly(scene, 8);
  EXPECT_GT(total.extended, 0);  // newly uncovered dofs behind the disc
  EXPECT_GT(total.dropped, 0);   // covered in front of it
  EXPECT_EQ(total.extrapolated, 0);
  EXPECT_EQ(total.unreached, 0);
  EXPECT_EQ(total.layers, 1);
}

TEST(CutTransferLinear, SphereTranslatedByFractionsOfACell3d) {
  const auto mesh = mesh::unit_box_mesh<3>(10);
  const Vector<3> step_length = 0.35 * unit_box_cell_diameter<3>(10) * Vector<3>(0.8, -0.36, 0.48);
  MovingScene<3> scene(mesh, translated<3>(std::make_shared<levelset::Ball<3>>(Point<3>(0.4, 0.55, 0.42), 0.24),
                                           [=](double step) { return Vector<3>(step * step_length); }));
  const TransferStatistics total = expect_linear_field_carried_exactly(scene, 4);
  EXPECT_GT(total.extended, 0);
  EXPECT_GT(total.dropped, 0);
  EXPECT_EQ(total.extrapolated, 0);
  EXPECT_EQ(total.unreached, 0);
}

template <int dim>
void expect_thin_wall_carries_linear_field(int n, int steps) {
  const auto mesh = mesh::unit_box_mesh<dim>(n);
  const Vector<dim> normal = tilted_normal<dim>(0.3);
  const double thickness = unit_box_cell_diameter<dim>(n) / 6;
  MovingScene<dim> scene(mesh, translated<dim>(wall<dim>(normal, 0.37, thickness), [=](double step) {
                           return Vector<dim>(step * 0.4 * thickness * normal);
                         }));
  const TransferStatistics total = expect_linear_field_carried_exactly(scene, steps);
  EXPECT_GT(total.extended, 0);
  EXPECT_EQ(total.unreached, 0);
  EXPECT_EQ(total.extrapolated, 0);
}

TEST(CutTransferLinear, ThinWallTranslatedAcrossCells2d) { expect_thin_wall_carries_linear_field<2>(16, 12); }
TEST(CutTransferLinear, ThinWallTranslatedAcrossCells3d) { expect_thin_wall_carries_linear_field<3>(5, 6); }

TEST(CutTransferSmooth, ExtensionErrorIsSecondOrder2d) {
  const std::vector<double> errors = extension_errors<2>({32, 64, 128});
  for (std::size_t k = 1; k < errors.size(); ++k) EXPECT_NEAR(std::log2(errors[k - 1] / errors[k]), 2.0, 0.2);
}

TEST(CutTransferThinWall, SidesKeepTheirOwnValues2d) { expect_sides_kept_apart<2>(16, 30, 0.4); }
TEST(CutTransferThinWall, SidesKeepTheirOwnValues3d) { expect_sides_kept_apart<3>(5, 10, 0.6); }

TEST(CutTransferThinWall, AWallJumpingOverFluidIsReported2d) {
  // 1.5 thicknesses per step: fluid points change sides, and the transfer says so
  const auto mesh = mesh::unit_box_mesh<2>(16);
  const Vector<2> normal = tilted_normal<2>(0.3);
  const double thickness = unit_box_cell_diameter<2>(16) / 6;
  MovingScene<2> scene(mesh, translated<2>(wall<2>(normal, 0.41, thickness), [=](double step) {
                         return Vector<2>(step * 1.5 * thickness * normal);
                       }));
  Index contested = 0;
  for (int step = 1; step <= 4; ++step) {
    scene.move_to(step);
    contested += scene.transfer().statistics().contested;
  }
  EXPECT_GT(contested, 0);
}

TEST(CutTransferPeriod, DiscReturnsKeptValues2d) {
  // d(k) = min(k, N - k) step_length: out and back in N = 12 steps
  const auto mesh = mesh::unit_box_mesh<2>(24);
  const Vector<2> step_length = 0.3 * unit_box_cell_diameter<2>(24) * Vector<2>(std::cos(0.7), std::sin(0.7));
  const auto out_and_back = [=](double step) { return Vector<2>(std::min(step, 12 - step) * step_length); };
  auto disc = std::make_shared<levelset::Ball<2>>(Point<2>(0.4, 0.45), 0.2);
  MovingScene<2> scene(mesh, translated<2>(disc, out_and_back));
  // a disc is no wall: every dof is on the near side of a plane outside the mesh
  expect_period_returns_kept_values<2>(scene, step_numbers(12), Vector<2>(1.0, 0.0), 2.0);
}

TEST(CutTransferPeriod, ThinWallReturnsKeptValues2d) {
  const auto mesh = mesh::unit_box_mesh<2>(16);
  const Vector<2> normal = tilted_normal<2>(0.3);
  const double thickness = unit_box_cell_diameter<2>(16) / 6;
  MovingScene<2> scene(mesh, translated<2>(wall<2>(normal, 0.41, thickness), [=](double step) {
                         return Vector<2>(std::min(step, 16 - step) * 0.5 * thickness * normal);
                       }));
  expect_period_returns_kept_values<2>(scene, step_numbers(16), normal, 0.41);
}

/// A ball moves by more than its radius (3.5 cells) in one step: no previous cell is near the dofs
/// about its old centre, which are extrapolated over several layers, exactly for a linear field,
/// and counted.
template <int dim>
void expect_long_step_extrapolated(int n, const Point<dim>& centre, double radius) {
  const auto mesh = mesh::unit_box_mesh<dim>(n);
  const Vector<dim> step_length = 3.5 * unit_box_cell_diameter<dim>(n) * Vector<dim>::Unit(0);
  MovingScene<dim> scene(mesh, translated<dim>(std::make_shared<levelset::Ball<dim>>(centre, radius),
                                               [=](double step) { return Vector<dim>(step * step_length); }));
  const TransferStatistics total = expect_linear_field_carried_exactly(scene, 1);
  EXPECT_GT(total.extrapolated, 0);
  EXPECT_GE(total.layers, 2);
  EXPECT_EQ(total.unreached, 0);
}

TEST(CutTransferLongStep, IsExtrapolatedLayerByLayer2d) {
  expect_long_step_extrapolated<2>(20, Point<2>(0.35, 0.4), 0.2);
}
TEST(CutTransferLongStep, IsExtrapolatedLayerByLayer3d) {
  expect_long_step_extrapolated<3>(16, Point<3>(0.32, 0.5, 0.48), 0.3);
}

TEST(CutTransferStatic, ABodyAtRestKeepsEveryDof) {
  const auto mesh = mesh::unit_box_mesh<2>(12);
  FluidDomain<2> domain(mesh);
  domain.update(*wall<2>(tilted_normal<2>(0.2), 0.5, 0.02));
  FieldTransfer<2> transfer;
  transfer.plan(domain, domain);
  const Eigen::VectorXd field = Eigen::VectorXd::LinSpaced(2 * domain.n_dofs(), -1.0, 1.0);
  const Eigen::VectorXd carried = transfer.carry(field, 2);
  for (Index dof = 0; dof < domain.n_dofs(); ++dof) {
    if (domain.is_hidden(dof)) continue;
    EXPECT_EQ(transfer.origin(dof), DofOrigin::kept);
    EXPECT_EQ(carried[dof], field[dof]);
    EXPECT_EQ(carried[domain.n_dofs() + dof], field[domain.n_dofs() + dof]);
  }
  EXPECT_GT(domain.n_dofs(), mesh.n_vertices());
  EXPECT_EQ(transfer.statistics().dropped, 0);
  EXPECT_EQ(transfer.statistics().layers, 0);
}

TEST(CutTransferStatic, AnIsolatedNewPocketIsUnreached) {
  // a cavity opens inside a ball: fluid without any path to the previous fluid gets 0
  const auto mesh = mesh::unit_box_mesh<2>(16);
  auto ball = std::make_shared<levelset::Ball<2>>(Point<2>(0.5, 0.5), 0.35);
  FluidDomain<2> previous(mesh), current(mesh);
  previous.update(*ball);
  current.update(*levelset::difference<2>(ball, std::make_shared<levelset::Ball<2>>(Point<2>(0.5, 0.5), 0.15)));
  FieldTransfer<2> transfer;
  transfer.plan(previous, current);
  const Eigen::VectorXd carried = transfer.carry(Eigen::VectorXd::Ones(previous.n_dofs()), 1);
  Index in_cavity = 0;
  for (Index dof = 0; dof < current.n_dofs(); ++dof) {
    const bool cavity = (current.dof_point(dof) - Point<2>(0.5, 0.5)).norm() < 0.25 && !current.is_hidden(dof);
    EXPECT_EQ(transfer.origin(dof) == DofOrigin::unreached, cavity) << dof;
    EXPECT_EQ(carried[dof], cavity || current.is_hidden(dof) ? 0.0 : 1.0) << dof;
    in_cavity += cavity ? 1 : 0;
  }
  EXPECT_GT(in_cavity, 0);
  EXPECT_EQ(transfer.statistics().unreached, in_cavity);
}

TEST(CutTransferStatic, RejectsMismatchedDomainsAndFields) {
  const auto mesh = mesh::unit_box_mesh<2>(4), other = mesh::unit_box_mesh<2>(4);
  FluidDomain<2> domain(mesh), elsewhere(other);
  const levelset::Ball<2> disc(Point<2>(0.5, 0.5), 0.2);
  domain.update(disc);
  elsewhere.update(disc);
  FieldTransfer<2> transfer;
  EXPECT_THROW(transfer.plan(domain, elsewhere), std::invalid_argument);
  transfer.plan(domain, domain);
  EXPECT_THROW(transfer.carry(Eigen::VectorXd::Zero(domain.n_dofs() + 1), 1), std::invalid_argument);
  EXPECT_THROW(transfer.carry(Eigen::VectorXd::Zero(domain.n_dofs()), 2), std::invalid_argument);
  EXPECT_EQ(transfer.carry(Eigen::VectorXd::Ones(3 * domain.n_dofs()), 3).size(), 3 * domain.n_dofs());
}

}  // namespace
}  // namespace wmbp::cut::test
