#include "axisym/pump_case.hpp"

#include "config/key_specs.hpp"
#include "core/units.hpp"
#include "pump/flow_parameter_keys.hpp"

#include <numbers>

namespace wmbp::axisym {
namespace {

using config::flag;
using config::integer;
using config::Range;
using config::real;
using config::ValueType;

}  // namespace

void declare_pump_keys(config::Schema& schema, std::string_view model) {
  const auto add = [&schema, model](config::KeySpec spec) { schema.add(model, std::move(spec)); };
  const structure::ElasticMaterial membrane = structure::ElasticMaterial::membrane();
  const PumpNumerics numerics;

  add(real("operating_point.H_mmHg", "mmHg", units::mmHg, 50.0, Range::closed(-100, 300),
           "head H = P_out - P_in between outlet and inlet"));
  add(real("operating_point.f_Hz", "Hz", units::Hz, 120.0, {0.0, 300.0, true, false}, "frequency f of the holder and ring"));
  add(real("operating_point.stroke_mm", "mm", units::mm, 1.06, {0.0, 5.0, true, false},
           "stroke: peak-to-peak motion of the holder and ring, phi(t) = stroke/2 sin(2 pi f t)"));
  add(real("operating_point.P_out_mmHg", "mmHg", units::mmHg, 120.0, Range::closed(-100, 300),
           "outlet pressure (systolic aortic pressure in the thesis)"));

  pump::declare_flow_parameter_keys(schema, model);
  add(real("membrane.density", "kg/m^3", 1.0, membrane.density, Range::positive(), "membrane density (thesis Table 4.3)"));
  add(real("membrane.lambda", "MPa", 1e6, membrane.lambda / 1e6, Range::positive(), "membrane first Lame parameter"));
  add(real("membrane.mu", "MPa", 1e6, membrane.mu / 1e6, Range::positive(), "membrane shear modulus"));
  add(real("membrane.loss_factor", "", 1.0, 0.0, Range::closed(0.0, 2.0),
           "viscoelastic loss factor eta of the membrane at the operating frequency (Kelvin-Voigt damping, "
           "modal damping ratio eta/2 there; 0: elastic, as the thesis)"));
  add(integer("membrane.degree", numerics.membrane_degree, Range::closed(1, 2),
              "Lagrange degree of the membrane displacement (1 locks: thin and nearly incompressible)"));

  add(integer("numerics.steps_per_period", numerics.steps_per_period, Range::closed(8, 100000),
              "time steps per period of the motion (thesis: at least 42)"));
  add(integer("numerics.periods", numerics.periods, Range::closed(1, 10000), "periods simulated; metrics of the last one"));
  add(real("numerics.ramp_periods", "", 1.0, numerics.ramp_periods, Range::non_negative(),
           "periods over which the motion amplitude ramps up smoothly from zero (0: none)"));
  add({.path = "numerics.structure_scheme", .type = ValueType::choice, .default_value = std::string("backward"),
       .choices = {"backward", "newmark"}, .doc = "membrane time scheme: the thesis's backward scheme or Newmark"});
  add({.path = "numerics.fluid_scheme", .type = ValueType::choice, .default_value = std::string("bdf1"),
       .choices = {"bdf1", "bdf2"}, .doc = "fluid time scheme: BDF1 (the thesis, with the backward membrane scheme) or BDF2"});
  add({.path = "numerics.geometry", .type = ValueType::choice, .default_value = std::string("midpoint"),
       .choices = {"midpoint", "last_level"},
       .doc = "fluid cut by the membrane at the predicted midpoint of each step (mass balance O(dt^2)) or at the "
              "last time level (the thesis, O(dt))"});
  add(integer("numerics.geometry_iterations", numerics.geometry_iterations, Range::closed(0, 50),
              "fixed-point iterations on the geometry: each step solved again on the fluid cut by the membrane of "
              "its own solution (at the midpoint of the step or at its end, as numerics.geometry says) until it "
              "moves by less than numerics.geometry_tolerance of the membrane's largest displacement (0: explicit "
              "only)"));
  add(real("numerics.geometry_tolerance", "", 1.0, numerics.geometry_tolerance, {0.0, 1.0, true, false},
           "geometry iterations stop when the cut's surface moves by less than this fraction of the membrane's "
           "largest displacement (the explicit geometry is off by about 2 pi / numerics.steps_per_period)"));
  add({.path = "numerics.convection", .type = ValueType::choice, .default_value = std::string("semi_implicit"),
       .choices = {"semi_implicit", "newton", "picard", "modified_newton"},
       .doc = "convection in each step: extrapolated from the last levels, one linear system (the thesis), or "
              "implicit by Newton or Picard iterations inside the monolithic step, or by Newton iterations "
              "that keep a factorisation while it converges (modified Newton: the same flow, fewer factorisations)"});
  add(real("numerics.convection_tolerance", "", 1.0, numerics.nonlinear.tolerance, {0.0, 1e-2, true, false},
           "implicit convection: iterations stop when the relative velocity update is below this"));

  pump::declare_hemolysis_keys(schema, model);
  add(flag("scene.magnet_ring", true, "model the magnet ring (a rigid body moving with the holder)"));
  add(flag("scene.convection", true, "Navier-Stokes (false: unsteady Stokes)"));
  add(flag("contact.enabled", true, "relaxed penalty contact of the membrane with the flanges (Eqs. 3.41-3.45)"));
  // eps_c = 0.2 mm is the layer of the thesis's nominal J-shape point. The layer holds at most
  // gamma_c0 eps_c / h of traction (h ~ 0.2 mm at the default mesh's flanges): with 5e5 Pa, 0.5 MPa,
  // the J-shape membrane tip at 120 Hz, 1.06 mm (Newmark) presses through it and crosses the lower
  // flange; 5e6 Pa holds it (axisym/README.md, J-shape), and contact-wall verifies 5e4-5e6 Pa.
  add(real("contact.eps_c", "mm", units::mm, 0.2, Range::positive(), "contact layer thickness eps_c (thesis 0.05-0.2 mm)"));
  add(real("contact.gamma_c0", "Pa", 1.0, 5e6, Range::positive(),
           "contact penalty gamma_c0 (verified against crossing for 5e4-5e6 Pa, contact-wall case)"));
  add(flag("output.timeseries", true, "write timeseries.csv"));
  add(integer("output.fields_every", PumpCase{}.fields_every_steps, Range::closed(0, 1000000),
              "write the fluid and membrane fields for ParaView (fields.pvd, fields/*.vtu) at t = 0 and every N "
              "steps (3: 14 levels per period at 42 steps per period; 0: none)"));
  add(flag("output.fields_all_periods", false,
           "fields from t = 0 on (false: over the last period only, the one the metrics describe)"));
}

PumpCase pump_case_from(const config::Case& input) {
  PumpCase c;
  c.operating_point = {.head_Pa = input.si("operating_point.H_mmHg"),
                       .frequency_Hz = input.si("operating_point.f_Hz"),
                       .stroke_m = input.si("operating_point.stroke_mm"),
                       .outlet_pressure_Pa = input.si("operating_point.P_out_mmHg")};
  c.flow = pump::flow_parameters_of(input);
  // A loss factor eta measured at the pump's frequency is the Kelvin–Voigt tau = eta / (2 pi f).
  c.membrane = {.density = input.si("membrane.density"), .lambda = input.si("membrane.lambda"),
                .mu = input.si("membrane.mu"),
                .retardation_time = input.si("membrane.loss_factor") /
                                    (2.0 * std::numbers::pi * c.operating_point.frequency_Hz)};
  c.scene = {.magnet_ring = input.flag("scene.magnet_ring"), .contact = input.flag("contact.enabled"),
             .convection = input.flag("scene.convection")};
  c.contact.penalty = input.si("contact.gamma_c0");
  c.contact.layer = input.si("contact.eps_c");
  c.numerics = {.steps_per_period = int(input.integer("numerics.steps_per_period")),
                .periods = int(input.integer("numerics.periods")),
                .ramp_periods = input.si("numerics.ramp_periods"),
                .structure_scheme = input.text("numerics.structure_scheme") == "newmark" ? fsi::StructureScheme::newmark
                                                                                       : fsi::StructureScheme::backward,
                .fluid_scheme = input.text("numerics.fluid_scheme") == "bdf2" ? physics::TimeScheme::bdf2
                                                                              : physics::TimeScheme::bdf1,
                .geometry = input.text("numerics.geometry") == "last_level" ? fsi::GeometryCoupling::last_level
                                                                            : fsi::GeometryCoupling::midpoint_predicted,
                .geometry_iterations = int(input.integer("numerics.geometry_iterations")),
                .geometry_tolerance = input.si("numerics.geometry_tolerance"),
                .membrane_degree = int(input.integer("membrane.degree"))};
  if (const std::string convection = input.text("numerics.convection"); convection != "semi_implicit") {
    c.numerics.convection = convection == "modified_newton" ? physics::ConvectionStep::implicit_modified
                                                            : physics::ConvectionStep::implicit;
    c.numerics.nonlinear.linearisation =
        convection == "picard" ? physics::Linearisation::picard : physics::Linearisation::newton;
  }
  c.numerics.nonlinear.tolerance = input.si("numerics.convection_tolerance");
  if (c.numerics.ramp_periods >= c.numerics.periods)
    throw InputError(input.where("numerics.ramp_periods"), "numerics.ramp_periods",
                     "must end before the last period, over which the metrics are taken", "< numerics.periods");
  c.hemolysis = pump::hemolysis_choice_of(input);
  c.write_timeseries = input.flag("output.timeseries");
  c.fields_every_steps = int(input.integer("output.fields_every"));
  c.fields_all_periods = input.flag("output.fields_all_periods");
  return c;
}

}  // namespace wmbp::axisym
