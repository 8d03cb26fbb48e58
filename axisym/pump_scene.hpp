#pragma once
/// The parts of the pump's FSI scene that every fidelity builds alike (2D axisymmetric here, the 3D
/// sector and the full 3D pump in sector3d/ and full3d/): the flow problem on the tagged pump
/// walls and ports, the rigid bodies moving with the holder, the contact walls' mesh size and the
/// solver settings of the case.
#include "axisym/pump_case.hpp"
#include "fsi/monolithic_fsi_solver.hpp"
#include "pump/blood_damage.hpp"
#include "pump/cross_section.hpp"

#include <memory>
#include <string>
#include <vector>

namespace wmbp::axisym {

/// The pump's flow (thesis §3.1): no slip on the housing and the flanges, pressure P_in = P_out − H
/// at the inlet and P_out at the outlet (both backflow-stabilised), and on `symmetry_planes` (the
/// cut planes of a sector) u . n = 0 with zero tangential traction (Eq. 3.8).
template <int dim>
physics::UnsteadyFlowProblem<dim> pump_flow_problem(const PumpCase& settings,
                                                    const std::vector<std::string>& symmetry_planes = {});

/// The contact penalty's h (gamma_c = gamma_c0 / h): the mean diameter of the flange facets the
/// membrane can reach (distance from the axis up to its rim), the fluid mesh size where contact
/// happens.
template <int dim>
double flange_mesh_size(const mesh::SimplexMesh<dim>& background, double rim_radius);

/// A rigid body of the scene moving with the holder, φ(t) e_z (Eq. 3.4).
template <int dim>
std::shared_ptr<levelset::MovingBody<dim>> moving_with_holder(levelset::LevelSetPtr<dim> body,
                                                              const pump::HolderMotion& motion);

/// The case's contact parameters with the penalty's h of `background`: without contact the
/// flanges still stop a membrane that crosses them (penalty 0: only the crossing check), as a
/// numerical failure with a penetration diagnostic.
template <int dim>
structure::ContactParameters pump_contact_parameters(const PumpCase& settings, const pump::CrossSection& section,
                                                     const mesh::SimplexMesh<dim>& background);

/// The flanges as contact walls (their facets in `background`, which must outlive them).
template <int dim>
std::vector<std::shared_ptr<const structure::ContactWall<dim>>> flange_walls(const mesh::SimplexMesh<dim>& background);

/// The blood-damage indicators of the scene's current time level (pump/blood_damage.hpp):
/// sigma_scalar and shear rate in the pump head, wall shear stress on the housing, the flanges and
/// the body surfaces, the membrane's von Mises stress; with the outlet's hemolysis index if the
/// scene transports it (else 0).
template <int dim, fem::CoordinateSystem Coords>
pump::BloodDamageSample<dim> pump_blood_damage_sample(const fsi::MonolithicFsiSolver<dim, Coords>& solver,
                                                      const structure::ElasticStructure<dim, Coords>& membrane,
                                                      const pump::Region<dim>& pump_head, double viscosity,
                                                      double outlet_hemolysis_index_percent = 0.0);

/// The FSI settings of the case's numerics, with the monolithic `solver`.
fsi::FsiSettings pump_fsi_settings(const PumpCase& settings, fsi::MonolithicSolver solver = fsi::MonolithicSolver::direct);

}  // namespace wmbp::axisym
