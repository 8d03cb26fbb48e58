#pragma once
/// The pump case (`model: axisym`, and `sector3d`, which reads the same keys): what a case file sets
/// beyond the design and the mesh, with the defaults of the thesis's flat-design test (§4.2, wmbp-data.yaml), so that a case
/// with only a design and an operating point runs. SI units inside.
#include "config/case.hpp"
#include "config/schema.hpp"
#include "fsi/monolithic_fsi_solver.hpp"
#include "physics/flow_parameters.hpp"
#include "pump/hemolysis_keys.hpp"
#include "pump/operating_point.hpp"
#include "structure/contact.hpp"
#include "structure/elastic_material.hpp"

namespace wmbp::axisym {

/// What the scene contains (ARCHITECTURE.md: model only what the scene requires).
struct SceneSwitches {
  bool magnet_ring = true;  ///< the ring as a moving rigid body; off: its volume is fluid
  bool contact = true;      ///< the relaxed penalty contact of the membrane with the flanges
  bool convection = true;   ///< Navier-Stokes; off: unsteady Stokes
};

struct PumpNumerics {
  int steps_per_period = 42;  ///< thesis §4.1.4: 42 time points per period suffice
  int periods = 3;
  double ramp_periods = 0.0;  ///< smooth start of the holder motion (pump::HolderMotion)
  fsi::StructureScheme structure_scheme = fsi::StructureScheme::backward;
  physics::TimeScheme fluid_scheme = physics::TimeScheme::bdf1;
  /// The midpoint geometry closes the pump's mass balance to O(dt^2) (fsi::GeometryCoupling).
  fsi::GeometryCoupling geometry = fsi::GeometryCoupling::midpoint_predicted;
  int geometry_iterations = 0;      ///< fixed-point iterations on the geometry (fsi::FsiSettings)
  double geometry_tolerance = 1e-4;
  /// Semi-implicit (the thesis) or implicit convection in each FSI step (fsi::FsiSettings).
  physics::ConvectionStep convection = physics::ConvectionStep::semi_implicit;
  physics::NonlinearSolverSettings nonlinear = {.linearisation = physics::Linearisation::newton,
                                                .max_iterations = 30, .tolerance = 1e-8};
  int membrane_degree = 2;
};

struct PumpCase {
  pump::OperatingPoint operating_point;
  physics::FlowParameters flow;
  structure::ElasticMaterial membrane;
  SceneSwitches scene;
  structure::ContactParameters contact;  ///< penalty and layer; the mesh size comes from the mesh
  PumpNumerics numerics;
  /// The hemolysis index transported with the flow from the start, reported at the outlet.
  pump::HemolysisChoice hemolysis;
  bool write_timeseries = true;
  /// Fields for ParaView every this many steps (pump_fields.hpp); 0: none.
  int fields_every_steps = 3;
  /// Fields from the first step on; else over the last period only (what the metrics describe).
  bool fields_all_periods = false;

  double time_step_s() const { return operating_point.period_s() / numerics.steps_per_period; }
};

/// Declares the keys of a pump model (axisym, sector3d) beyond the design and mesh keys: the
/// operating point, the blood, the membrane, the scene, contact, numerics and outputs.
void declare_pump_keys(config::Schema& schema, std::string_view model);
/// The pump case of a validated case file. Throws InputError for values that are valid alone but
/// not together.
PumpCase pump_case_from(const config::Case& input);

}  // namespace wmbp::axisym
