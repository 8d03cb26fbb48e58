#pragma once
/// The expectations of the field-transfer tests, shared by the fast cases and the long sweeps
/// (ctest label `verification`):
///   - a globally linear field is carried to rounding under any motion: the natural extension of
///     a P1 field (thesis Eq. 3.39) reproduces it, newly uncovered and extrapolated dofs included;
///   - for a smooth field the error at the extended dofs is O(h²) (a P1 polynomial evaluated a
///     fraction of a cell outside its cell);
///   - the two sides of a wall thinner than a cell keep their own values;
///   - over a back-and-forth period the dofs that stayed fluid return bit for bit.
#include "transfer_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace wmbp::cut::test {

/// A linear vector field, different in each component: f_c(x) = c + 1 + Σ_k x_k / (k + 2c + 1).
template <int dim>
double linear_field(int component, const Point<dim>& x) {
  double value = component + 1.0;
  for (int k = 0; k < dim; ++k) value += x[k] / (k + 2.0 * component + 1.0);
  return value;
}

/// A smooth scalar field that P1 does not represent exactly [-].
template <int dim>
double smooth_field(const Point<dim>& x) {
  return std::sin(1.5 * x[0] + 1) * std::cos(x[1] - 0.5) + x[0] * x[0] + x[1] * x[dim - 1];
}

/// Carries a globally linear velocity through steps 1 .. steps of the scene and checks every dof
/// after each step; returns the statistics of all steps.
template <int dim>
TransferStatistics expect_linear_field_carried_exactly(MovingScene<dim>& scene, int steps) {
  Eigen::VectorXd velocity = interpolate<dim>(scene.current(), dim, linear_field<dim>);
  TransferStatistics total;
  for (int step = 1; step <= steps; ++step) {
    scene.move_to(step);
    velocity = scene.transfer().carry(velocity, dim);
    const FluidDomain<dim>& domain = scene.current();
    const auto exact = [&](int c, Index dof) { return linear_field<dim>(c, domain.dof_point(dof)); };
    EXPECT_LT(largest_error<dim>(domain, scene.transfer(), velocity, dim, exact, {}), 1e-12) << "step " << step;
    const TransferStatistics& s = scene.transfer().statistics();
    EXPECT_EQ(s.kept + s.extended + s.extrapolated + s.unreached + s.hidden, domain.n_dofs());
    EXPECT_EQ(s.hidden, Index(domain.hidden_dofs().size()));
    accumulate(total, s);
  }
  return total;
}

/// The largest error at the extended dofs, for n in `divisions`, when a planar body behind a
/// tilted interface recedes by 0.37 h per step for three steps. Each step starts from the
/// interpolant, so that the error is that of one natural extension. Kept dofs must be exact.
template <int dim>
std::vector<double> extension_errors(const std::vector<int>& divisions) {
  std::vector<double> errors;
  const Vector<dim> normal = tilted_normal<dim>(0.3);
  const auto exact_at = [](const FluidDomain<dim>& domain) {
    return [&domain](int, Index dof) { return smooth_field<dim>(domain.dof_point(dof)); };
  };
  for (const int n : divisions) {
    const auto mesh = mesh::unit_box_mesh<dim>(n);
    const double h = unit_box_cell_diameter<dim>(n);
    MovingScene<dim> scene(mesh, translated<dim>(std::make_shared<levelset::HalfSpace<dim>>(
                                                     Point<dim>::Constant(0.45), normal),
                                                 [=](double step) { return Vector<dim>(-0.37 * h * step * normal); }));
    double largest = 0.0;
    Index extended = 0;
    for (int step = 1; step <= 3; ++step) {
      const Eigen::VectorXd field =
          interpolate<dim>(scene.current(), 1, [](int, const Point<dim>& x) { return smooth_field<dim>(x); });
      scene.move_to(step);
      const Eigen::VectorXd carried = scene.transfer().carry(field, 1);
      const FluidDomain<dim>& domain = scene.current();
      largest = std::max(largest, largest_error<dim>(domain, scene.transfer(), carried, 1, exact_at(domain),
                                                     {DofOrigin::extended}));
      EXPECT_EQ(largest_error<dim>(domain, scene.transfer(), carried, 1, exact_at(domain), {DofOrigin::kept}), 0.0);
      EXPECT_EQ(scene.transfer().statistics().extrapolated, 0);
      extended += scene.transfer().statistics().extended;
    }
    EXPECT_GT(extended, n);
    errors.push_back(largest);
  }
  return errors;
}

/// Two linear fields, one on each side of a wall (side 1 beyond it).
template <int dim>
double two_sided_field(int side, int component, const Point<dim>& x) {
  return side == 0 ? linear_field<dim>(component, x) : -3.0 + 0.5 * linear_field<dim>(component + 2, -x);
}

/// A wall h/6 thick (h the longest edge) moves across cells by step_over_thickness of its
/// thickness per step: every dof keeps the field of its own side, exactly, and the first copy of
/// some vertex changes side on the way (so copies are matched by geometry, not by number).
/// Returns the statistics of all steps.
template <int dim>
TransferStatistics expect_sides_kept_apart(int n, int steps, double step_over_thickness) {
  const auto mesh = mesh::unit_box_mesh<dim>(n);
  const double h = unit_box_cell_diameter<dim>(n);
  const Vector<dim> normal = tilted_normal<dim>(0.3);
  const double thickness = h / 6, start = 0.41, step_length = step_over_thickness * thickness;
  MovingScene<dim> scene(mesh, translated<dim>(wall<dim>(normal, start, thickness), [=](double step) {
                           return Vector<dim>(step * step_length * normal);
                         }));
  std::vector<int> side = side_of_dofs<dim>(scene.current(), normal, start);
  Eigen::VectorXd velocity = interpolate<dim>(scene.current(), dim, [&](int c, Index dof) {
    return two_sided_field<dim>(side[dof], c, scene.current().dof_point(dof));
  });
  Index first_copies_changing_side = 0;
  TransferStatistics total;
  for (int step = 1; step <= steps; ++step) {
    scene.move_to(step);
    velocity = scene.transfer().carry(velocity, dim);
    const FluidDomain<dim>& domain = scene.current();
    const std::vector<int> new_side = side_of_dofs<dim>(domain, normal, start + step * step_length);
    const auto exact = [&](int c, Index dof) { return two_sided_field<dim>(new_side[dof], c, domain.dof_point(dof)); };
    EXPECT_LT(largest_error<dim>(domain, scene.transfer(), velocity, dim, exact, {}), 1e-12) << "step " << step;
    for (Index v = 0; v < mesh.n_vertices(); ++v)
      if (side[v] >= 0 && new_side[v] >= 0 && side[v] != new_side[v]) ++first_copies_changing_side;
    accumulate(total, scene.transfer().statistics());
    side = new_side;
  }
  EXPECT_GT(first_copies_changing_side, 0);
  EXPECT_GT(total.extended, 0);
  EXPECT_EQ(total.unreached, 0);
  EXPECT_EQ(total.contested, 0);
  EXPECT_GT(scene.current().n_dofs(), mesh.n_vertices());  // the wall still splits cells
  return total;
}

/// Moves the scene through times[1..] back to where times[0] left it. The dofs whose vertex stayed
/// fluid at every step, on its own side of the plane normal . x = offset (a wall's middle; a plane
/// outside the mesh for other bodies), return bit for bit; other dofs change (they were covered
/// or extended on the way), which shows that the check is not empty.
template <int dim>
void expect_period_returns_kept_values(MovingScene<dim>& scene, const std::vector<double>& times,
                                       const Vector<dim>& normal, double offset) {
  const mesh::SimplexMesh<dim>& mesh = scene.current().mesh();
  const auto smooth = [](int c, const Point<dim>& x) {
    return std::sin(2 * x[0] + c) * std::cos(3 * x[1]) + x[dim - 1];
  };
  const std::vector<int> initial_side = side_of_dofs<dim>(scene.current(), normal, offset);
  const Eigen::VectorXd initial = interpolate<dim>(scene.current(), dim, [&](int c, Index dof) {
    return (initial_side[dof] == 1 ? 2.0 : 1.0) * smooth(c, scene.current().dof_point(dof));
  });
  std::vector<bool> fluid_throughout(mesh.n_vertices(), true);
  const auto mark_covered = [&] {
    for (Index v = 0; v < mesh.n_vertices(); ++v)
      if (!(scene.current().vertex_values()[v] > 0.0)) fluid_throughout[v] = false;
  };
  mark_covered();
  Eigen::VectorXd field = initial;
  Index extended = 0;
  for (std::size_t k = 1; k < times.size(); ++k) {
    scene.move_to(times[k]);
    field = scene.transfer().carry(field, dim);
    mark_covered();
    extended += scene.transfer().statistics().extended;
  }
  ASSERT_EQ(field.size(), initial.size());
  const Index n_dofs = scene.current().n_dofs();
  Index compared = 0, changed_elsewhere = 0;
  for (Index dof = 0; dof < n_dofs; ++dof) {
    const Index v = scene.current().dof_vertex(dof);
    const bool own_side = (normal.dot(mesh.vertex(v)) > offset ? 1 : 0) == initial_side[dof];
    for (int c = 0; c < dim; ++c) {
      const Eigen::Index i = c * Eigen::Index(n_dofs) + dof;
      if (fluid_throughout[v] && own_side) {
        EXPECT_EQ(field[i], initial[i]) << dof;
        ++compared;
      } else if (field[i] != initial[i]) {
        ++changed_elsewhere;
      }
    }
  }
  EXPECT_GT(extended, 0);
  EXPECT_GT(compared, 0);
  EXPECT_GT(changed_elsewhere, 0);
}

/// The steps 0, 1, ..., n_steps.
inline std::vector<double> step_numbers(int n_steps) {
  std::vector<double> steps(n_steps + 1);
  for (int k = 0; k <= n_steps; ++k) steps[k] = k;
  return steps;
}

}  // namespace wmbp::cut::test
