#include "verification/verification_cases.hpp"

#include "verification/annular_plate_case.hpp"
#include "verification/cantilever_modes_case.hpp"
#include "verification/contact_wall_case.hpp"
#include "verification/cut_robustness_case.hpp"
#include "verification/dfg_2d2_case.hpp"
#include "verification/dfg_embedded_case.hpp"
#include "verification/energy_newmark_case.hpp"
#include "verification/hemolysis_couette_case.hpp"
#include "verification/mms_moving_cases.hpp"
#include "verification/moving_cylinder_case.hpp"
#include "verification/piston_axisym_case.hpp"
#include "verification/poiseuille_axisym_case.hpp"
#include "verification/poiseuille_flowrate_case.hpp"
#include "verification/poisson_unfitted_cases.hpp"
#include "verification/probes_consistency_case.hpp"
#include "verification/stokes_sector_case.hpp"
#include "verification/stokes_sphere_case.hpp"
#include "verification/sudden_expansion_case.hpp"
#include "verification/thin_membrane_leak_case.hpp"
#include "verification/thin_wall_leak_case.hpp"
#include "verification/turek_hron_fsi1_case.hpp"
#include "verification/womersley_axisym_case.hpp"

namespace wmbp::verification {

void register_verification_cases(verify::Registry& registry) {
  registry.add({"poisson-unfitted-2d", "cut-FEM: unfitted Poisson in a circle, L2/H1 convergence rates",
                [] { return poisson_unfitted_2d(); }});
  registry.add({"poisson-unfitted-axisym", "cut-FEM: unfitted axisymmetric Poisson in a sphere on the axis, rates",
                [] { return poisson_unfitted_axisym(); }});
  registry.add({"poisson-unfitted-3d", "cut-FEM: unfitted Poisson in a sphere, L2/H1 convergence rates",
                [] { return poisson_unfitted_3d(); }});
  registry.add({"poisson-unfitted-sector",
                "cut-FEM: unfitted Poisson in a 120-degree sector with symmetry planes, less a sphere across one, rates",
                [] { return poisson_unfitted_sector(); }});
  registry.add({"cut-robustness", "cut-FEM: degenerate and random planar cuts, exact measures, bounded conditioning",
                [] { return cut_robustness(); }});
  registry.add({"poiseuille-axisym", "cut-FEM flow: Hagen-Poiseuille with the pipe wall embedded, flow rate and rate",
                [] { return poiseuille_axisym(); }});
  registry.add({"stokes-sphere-axisym",
                "cut-FEM flow: Stokes drag on an embedded sphere in a tube, Haberman & Sayre wall correction",
                [] { return stokes_sphere_axisym(); }});
  registry.add({"dfg-2d1", "cut-FEM flow: DFG 2D-1 (Re 20) with an embedded cylinder, c_D, c_L, delta_p, 4 levels",
                [] { return dfg_2d1(); }});
  registry.add({"thin-wall-leak",
                "cut-FEM flow: a wall of h/6 between two pressure reservoirs, no flux through it, pressure jump carried",
                [] { return thin_wall_leak(); }});
  registry.add({"womersley-axisym",
                "unsteady cut-FEM flow: Womersley flow (alpha 5) with the pipe wall embedded, flow-rate amplitude and phase",
                [] { return womersley_axisym(); }});
  registry.add({"piston-axisym",
                "unsteady cut-FEM flow: embedded piston oscillating in a tube with an open end, V_out against V_swept",
                [] { return piston_axisym(); }});
  registry.add({"mms-moving-2d", "unsteady cut-FEM flow: manufactured solution around a moving disc, BDF1/BDF2 rates",
                [] { return mms_moving_2d(); }});
  registry.add({"mms-moving-axisym",
                "unsteady cut-FEM flow: manufactured axisymmetric solution around a moving sphere, BDF1/BDF2 rates",
                [] { return mms_moving_axisym(); }});
  registry.add({"dfg-2d2", "unsteady cut-FEM flow: DFG 2D-2 (Re 100, vortex street) with an embedded cylinder, St, "
                           "c_D max, c_L max",
                [] { return dfg_2d2(); }});
  registry.add({"moving-cylinder-smoothness",
                "unsteady cut-FEM flow: cylinder carried through the mesh, no spikes in its drag against its own frame",
                [] { return moving_cylinder_smoothness(); }});
  registry.add({"cantilever-modes",
                "structure: three bending frequencies of a thin cantilever (nu = 0.49) vs Euler-Bernoulli, P2 within 1 %",
                [] { return cantilever_modes(); }});
  registry.add({"annular-plate-axisym",
                "structure: axisymmetric modes of a clamped-free annular plate vs the Kirchhoff characteristic equation",
                [] { return annular_plate_axisym(); }});
  registry.add({"energy-newmark",
                "structure: Newmark conserves energy to 1e-8 over 1000 steps, the backward scheme dissipates",
                [] { return energy_newmark(); }});
  registry.add({"contact-wall",
                "structure: penalty contact keeps a driven plate off a conic flange; without it the run stops (crossing)",
                [] { return contact_wall(); }});
  registry.add({"turek-hron-fsi1",
                "FSI: Turek-Hron FSI1, beam and cylinder embedded, monolithic Nitsche coupling, tip displacement, drag, lift",
                [] { return turek_hron_fsi1(); }});
  registry.add({"thin-membrane-leak",
                "FSI: a membrane thinner than the cells oscillating between two ports, no flux through it, volume balance",
                [] { return thin_membrane_leak(); }});
  registry.add({"hemolysis-couette",
                "blood damage: Eulerian power-law hemolysis index in plane Couette flow, outlet IH = C sigma^a t^b "
                "within 1 %, exponents a and b",
                [] { return hemolysis_couette(); }});
  registry.add({"poiseuille-flowrate-axisym",
                "fitted flow: axisymmetric pipe with a flow-rate inlet, Hagen-Poiseuille profile at rate 2, outlet Q to "
                "1e-10, pressure drop",
                [] { return poiseuille_flowrate_axisym(); }});
  registry.add({"poiseuille-flowrate-3d",
                "fitted flow: 3D gmsh pipe with a flow-rate inlet, Hagen-Poiseuille profile at rate 2, outlet Q to "
                "1e-10, pressure drop",
                [] { return poiseuille_flowrate_3d(); }});
  registry.add({"sudden-expansion-axisym",
                "fitted flow: laminar axisymmetric 1:2 sudden expansion, reattachment length for Re 50-500 against "
                "x_R / h = 0.088 Re (Macagno & Hung 1967), within 5 %",
                [] { return sudden_expansion_axisym(); }});
  registry.add({"probes-consistency",
                "flow probes: equal to the space's own cell values (whole, cut and split cells) on the six flow spaces "
                "to 1e-12, exact on linear fields, points outside the fluid flagged",
                [] { return probes_consistency(); }});
  registry.add({"stokes-sector-vs-axisym",
                "sector flow: 120-degree sector with weak symmetry planes against the axisymmetric solution, "
                "Stokes flow past an embedded sphere, velocity L2 at rate 2, drag and flow rate x 3, u . n on the "
                "cut planes",
                [] { return stokes_sector_vs_axisym(); }});
}

}  // namespace wmbp::verification
