// Benchmark of the structure solver (label benchmark, prints figures, asserts nothing about time):
// assembly of M and K, factorisation of the Newmark matrix and one Newmark step against the number
// of dofs, P2, planar 2D and 3D, clamped on one side.
//   ctest --test-dir build -L benchmark -R structure --verbose
#include "mesh/structured_mesh.hpp"
#include "structure/elastic_structure.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

namespace wmbp::structure::testing {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

template <int dim>
void time_structure(const mesh::SimplexMesh<dim>& mesh) {
  const auto material = ElasticMaterial::membrane();
  auto start = Clock::now();
  const ElasticStructure<dim> structure(mesh, material, {clamped<dim>("left")});
  const double assembly = seconds_since(start);
  auto initial = structure.at_rest(0.0);
  initial.velocity.setConstant(1e-3);
  for (const Index dof : structure.motion().dofs()) initial.velocity[dof] = 0.0;
  start = Clock::now();
  NewmarkScheme<dim> newmark(structure.matrices(), structure.motion(), 1e-5, initial);
  const double factorisation = seconds_since(start);
  constexpr int steps = 10;
  start = Clock::now();
  for (int n = 0; n < steps; ++n) newmark.step();
  const double step = seconds_since(start) / steps;
  EXPECT_TRUE(newmark.state().displacement.allFinite());
  fmt::print("{}D  {:8d} cells  {:8d} dofs  assembly {:8.3f} s  factorisation {:8.3f} s  step {:8.4f} s\n", dim,
             mesh.n_cells(), structure.n_dofs(), assembly, factorisation, step);
}

TEST(StructureBenchmark, PlanarP2) {
  for (const int n : {16, 32, 64, 128}) time_structure<2>(mesh::unit_box_mesh<2>(n));
}

TEST(StructureBenchmark, SpatialP2) {
  for (const int n : {4, 6, 8}) time_structure<3>(mesh::unit_box_mesh<3>(n));
}

}  // namespace
}  // namespace wmbp::structure::testing
