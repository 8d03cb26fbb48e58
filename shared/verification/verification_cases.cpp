#include "verification/verification_cases.hpp"

#include "verification/cut_robustness_case.hpp"
#include "verification/dfg_embedded_case.hpp"
#include "verification/poiseuille_axisym_case.hpp"
#include "verification/stokes_sphere_case.hpp"
#include "verification/poisson_unfitted_cases.hpp"

namespace wmbp::verification {

void register_verification_cases(verify::Registry& registry) {
  registry.add({"poisson-unfitted-2d", "cut-FEM: unfitted Poisson in a circle, L2/H1 convergence rates",
                [] { return poisson_unfitted_2d(); }});
  registry.add({"poisson-unfitted-axisym", "cut-FEM: unfitted axisymmetric Poisson in a sphere on the axis, rates",
                [] { return poisson_unfitted_axisym(); }});
  registry.add({"poisson-unfitted-3d", "cut-FEM: unfitted Poisson in a sphere, L2/H1 convergence rates",
                [] { return poisson_unfitted_3d(); }});
  registry.add({"cut-robustness", "cut-FEM: degenerate and random planar cuts, exact measures, bounded conditioning",
                [] { return cut_robustness(); }});
  registry.add({"poiseuille-axisym", "cut-FEM flow: Hagen-Poiseuille with the pipe wall embedded, flow rate and rate",
                [] { return poiseuille_axisym(); }});
  registry.add({"stokes-sphere-axisym",
                "cut-FEM flow: Stokes drag on an embedded sphere in a tube, Haberman & Sayre wall correction",
                [] { return stokes_sphere_axisym(); }});
  registry.add({"dfg-2d1", "cut-FEM flow: DFG 2D-1 (Re 20) with an embedded cylinder, c_D, c_L, delta_p, 4 levels",
                [] { return dfg_2d1(); }});
}

}  // namespace wmbp::verification
