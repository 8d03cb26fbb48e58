// Contact in the monolithic FSI step (thesis Eq. 3.46): a membrane that a pressure difference bows
// towards a wall. Without a contact force it crosses the wall and the step stops with a
// NumericalFailure (the CLI's exit 3); with the relaxed penalty it stays out of the wall, held in
// the contact layer.
#include "fsi/monolithic_fsi_solver.hpp"

#include "core/errors.hpp"
#include "mesh/structured_mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace wmbp::fsi {
namespace {

using Planar = fem::Cartesian<2>;

constexpr double length = 10e-3, height = 5e-3, thickness = 0.08e-3, membrane_x = 5.093e-3;
constexpr double cell_size = length / 20;
// Bowed by the 1000 Pa difference, the membrane's middle would travel about 0.25 mm downstream.
constexpr double wall_gap = 0.12e-3;

struct Bowing {
  double min_gap = 1.0;         ///< smallest Delta over the run [m]
  double final_force = 0.0;     ///< contact force along -x at the end [N/m]
  double final_area = 0.0;      ///< active contact length at the end [m]
};

Bowing bow_membrane(const structure::ContactParameters& parameters) {
  const auto background = mesh::structured_simplex_mesh<2>({0.0, 0.0}, {length, height}, {20, 10});
  const auto membrane_mesh = mesh::structured_simplex_mesh<2>(
      {membrane_x - 0.5 * thickness, -0.3e-3}, {membrane_x + 0.5 * thickness, height + 0.3e-3}, {2, 28});
  const structure::ElasticStructure<2, Planar> membrane(
      membrane_mesh, structure::ElasticMaterial::membrane(),
      {structure::clamped<2>("bottom"), structure::clamped<2>("top")});
  const structure::ContactModel<2, Planar> contact(
      membrane.dofs(),
      {std::make_shared<structure::PlaneWall<2>>("wall", Point<2>(membrane_x + 0.5 * thickness + wall_gap, 0.0),
                                                 Vector<2>(1.0, 0.0))},
      parameters, {"right"});

  FsiProblem<2> problem;
  problem.flow.parameters = {.fluid = {.density = 1060.0, .viscosity = 3.5e-3}};
  constexpr double frequency = 20.0;
  problem.flow.boundary_conditions = [](double time_s) {
    physics::FlowBoundaryConditions<2> conditions;
    conditions.velocity = {physics::no_slip<2>("bottom"), physics::no_slip<2>("top")};
    conditions.traction = {
        physics::prescribed_pressure<2>("left", 1000.0 * std::sin(2.0 * std::numbers::pi * frequency * time_s)),
        physics::prescribed_pressure<2>("right", 0.0)};
    return conditions;
  };
  problem.flow.backflow_stabilised = {"left", "right"};
  MonolithicFsiSolver<2, Planar> solver(background, membrane, problem, {.time_step_s = 1.0 / (40 * frequency)},
                                        &contact);
  solver.initialise(0.0);
  Bowing result;
  for (int n = 0; n < 10; ++n) {  // a quarter period: to the peak of the pressure difference
    solver.step();
    const structure::ContactReport<2> report = solver.contact_report();
    result.min_gap = std::min(result.min_gap, report.min_gap);
    result.final_force = -report.force[0];
    result.final_area = report.active_area;
  }
  return result;
}

TEST(FsiContact, WithoutContactForceTheMembraneCrossesTheWallAndTheStepFails) {
  EXPECT_THROW(bow_membrane({.penalty = 0.0, .layer = 0.05e-3, .mesh_size = cell_size}), NumericalFailure);
}

TEST(FsiContact, ThePenaltyHoldsTheMembraneInTheContactLayer) {
  const structure::ContactParameters parameters{.penalty = 5e4, .layer = 0.05e-3, .mesh_size = cell_size};
  const Bowing result = bow_membrane(parameters);
  std::printf("min gap %.4e m (layer %.1e m), contact force %.4e N/m, active length %.4e m\n", result.min_gap,
              parameters.layer, result.final_force, result.final_area);
  EXPECT_GT(result.min_gap, 0.0);
  EXPECT_LT(result.min_gap, parameters.layer);  // it did reach the layer
  EXPECT_GT(result.final_force, 0.0);           // pushed back, away from the wall
  EXPECT_GT(result.final_area, 0.0);
}

}  // namespace
}  // namespace wmbp::fsi
