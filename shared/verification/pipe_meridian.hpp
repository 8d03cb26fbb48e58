#pragma once
/// The meridian (r, z) = [0, R] x [0, L] of a circular pipe as gmsh .geo text: a transfinite
/// (structured) grid of n x (L / R) n rectangles split into triangles, tagged inlet (z = 0), wall
/// (r = R), outlet (z = L) and axis (r = 0). The axisymmetric pipe of the poiseuille-flowrate-axisym
/// and stokes-sector-vs-axisym cases.
#include <fmt/format.h>

#include <cmath>
#include <string>

namespace wmbp::verification {

inline std::string pipe_meridian_geometry(int n, double radius, double length) {
  return fmt::format(R"(
Point(1) = {{0, 0, 0}}; Point(2) = {{{1}, 0, 0}}; Point(3) = {{{1}, {2}, 0}}; Point(4) = {{0, {2}, 0}};
Line(1) = {{1, 2}}; Line(2) = {{2, 3}}; Line(3) = {{3, 4}}; Line(4) = {{4, 1}};
Curve Loop(1) = {{1, 2, 3, 4}}; Plane Surface(1) = {{1}};
Transfinite Curve{{1, 3}} = {0} + 1; Transfinite Curve{{2, 4}} = {3} + 1; Transfinite Surface{{1}};
Physical Curve("inlet") = {{1}}; Physical Curve("wall") = {{2}}; Physical Curve("outlet") = {{3}};
Physical Curve("axis") = {{4}}; Physical Surface("fluid") = {{1}};
)",
                     n, radius, length, int(std::lround(n * length / radius)));
}

}  // namespace wmbp::verification
