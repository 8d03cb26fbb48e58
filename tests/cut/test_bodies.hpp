#pragma once
/// Bodies of the fluid-domain and transfer tests: walls of a given thickness, tilted against the
/// axes of the structured meshes. Lengths in [m].
#include "levelset/booleans.hpp"
#include "levelset/shapes.hpp"

#include <cmath>
#include <memory>
#include <vector>

namespace wmbp::cut::test {

/// A wall of thickness `thickness` about the plane normal . x = offset (normal a unit vector).
template <int dim>
levelset::LevelSetPtr<dim> wall(const Vector<dim>& normal, double offset, double thickness) {
  const Point<dim> middle = offset * normal;
  return std::make_shared<levelset::Intersection<dim>>(std::vector<levelset::LevelSetPtr<dim>>{
      std::make_shared<levelset::HalfSpace<dim>>(middle + 0.5 * thickness * normal, normal),
      std::make_shared<levelset::HalfSpace<dim>>(middle - 0.5 * thickness * normal, -normal)});
}

/// The unit normal (cos a, sin a, 0) tilted by angle_rad against the first axis in the x-y plane.
template <int dim>
Vector<dim> tilted_normal(double angle_rad) {
  Vector<dim> normal = Vector<dim>::Zero();
  normal[0] = std::cos(angle_rad);
  normal[1] = std::sin(angle_rad);
  return normal;
}

}  // namespace wmbp::cut::test
