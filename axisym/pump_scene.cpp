#include "axisym/pump_scene.hpp"

#include "levelset/motion_laws.hpp"

namespace wmbp::axisym {
namespace {

std::string tag(pump::EdgeTag edge) { return std::string(pump::tag_name(edge)); }

/// Distance from the axis: r of the (r,z) plane in 2D, sqrt(x^2 + y^2) in 3D (axis z).
template <int dim>
double axis_distance(const Point<dim>& x) {
  return x.template head<dim - 1>().norm();
}

}  // namespace

template <int dim>
physics::UnsteadyFlowProblem<dim> pump_flow_problem(const PumpCase& settings,
                                                    const std::vector<std::string>& symmetry_planes) {
  physics::UnsteadyFlowProblem<dim> flow;
  flow.parameters = settings.flow;
  flow.convection = settings.scene.convection;
  const double inlet = settings.operating_point.inlet_pressure_Pa(), outlet = settings.operating_point.outlet_pressure_Pa;
  flow.boundary_conditions = [inlet, outlet, symmetry_planes](double) {
    physics::FlowBoundaryConditions<dim> conditions;
    for (const pump::EdgeTag wall : {pump::EdgeTag::wall, pump::EdgeTag::upper_flange, pump::EdgeTag::lower_flange})
      conditions.velocity.push_back(physics::no_slip<dim>(tag(wall)));
    conditions.traction = {physics::prescribed_pressure<dim>(tag(pump::EdgeTag::inlet), inlet),
                           physics::prescribed_pressure<dim>(tag(pump::EdgeTag::outlet), outlet)};
    for (const std::string& plane : symmetry_planes) conditions.nitsche.push_back(physics::weak_slip<dim>(plane));
    return conditions;
  };
  // Both ports see reversed flow during part of every period (thesis Fig. 4.12).
  flow.backflow_stabilised = {tag(pump::EdgeTag::inlet), tag(pump::EdgeTag::outlet)};
  return flow;
}

template <int dim>
double flange_mesh_size(const mesh::SimplexMesh<dim>& background, double rim_radius) {
  double diameters = 0.0;
  int count = 0;
  for (const pump::EdgeTag flange : {pump::EdgeTag::upper_flange, pump::EdgeTag::lower_flange})
    for (const mesh::Index f : background.facets_with_tag(tag(flange))) {
      const auto points = background.facet_points(f);
      Point<dim> centroid = Point<dim>::Zero();
      for (const auto& p : points) centroid += p / double(dim);
      if (axis_distance<dim>(centroid) > rim_radius) continue;
      double diameter = 0.0;
      for (int a = 0; a < dim; ++a)
        for (int b = a + 1; b < dim; ++b) diameter = std::max(diameter, (points[a] - points[b]).norm());
      diameters += diameter;
      ++count;
    }
  return diameters / count;
}

template <int dim>
std::shared_ptr<levelset::MovingBody<dim>> moving_with_holder(levelset::LevelSetPtr<dim> body,
                                                              const pump::HolderMotion& motion) {
  return std::make_shared<levelset::MovingBody<dim>>(std::move(body), levelset::axial_stroke_motion<dim>(motion));
}

template <int dim>
structure::ContactParameters pump_contact_parameters(const PumpCase& settings, const pump::CrossSection& section,
                                                     const mesh::SimplexMesh<dim>& background) {
  structure::ContactParameters contact = settings.contact;
  if (!settings.scene.contact) contact.penalty = 0.0;
  contact.mesh_size = flange_mesh_size(background, section.membrane_points.trailing_edge[0]);
  return contact;
}

template <int dim>
std::vector<std::shared_ptr<const structure::ContactWall<dim>>> flange_walls(const mesh::SimplexMesh<dim>& background) {
  std::vector<std::shared_ptr<const structure::ContactWall<dim>>> flanges;
  for (const pump::EdgeTag flange : {pump::EdgeTag::upper_flange, pump::EdgeTag::lower_flange})
    flanges.push_back(std::make_shared<structure::FacetWall<dim>>(tag(flange), background, tag(flange)));
  return flanges;
}

template <int dim, fem::CoordinateSystem Coords>
pump::BloodDamageSample<dim> pump_blood_damage_sample(const fsi::MonolithicFsiSolver<dim, Coords>& solver,
                                                      const structure::ElasticStructure<dim, Coords>& membrane,
                                                      const pump::Region<dim>& pump_head, double viscosity,
                                                      double outlet_hemolysis_index_percent) {
  const auto& flow = solver.flow();
  const std::array<std::string_view, 4> walls{pump::tag_name(pump::EdgeTag::wall), pump::tag_name(pump::EdgeTag::upper_flange),
                                              pump::tag_name(pump::EdgeTag::lower_flange), physics::embedded_interface};
  return {.time_s = solver.time(),
          .outlet_hemolysis_index_percent = outlet_hemolysis_index_percent,
          .flow = pump::flow_stress_statistics(flow.space(), flow.solution(), viscosity, pump_head),
          .walls = pump::wall_shear_statistics(flow.space(), flow.solution(), viscosity, walls),
          .membrane_von_mises = pump::cell_field_statistics<dim, Coords>(
              membrane.dofs().mesh(), membrane.cell_von_mises(solver.structure_state().displacement))};
}

template pump::BloodDamageSample<2> pump_blood_damage_sample(const fsi::MonolithicFsiSolver<2, fem::Axisymmetric>&,
                                                             const structure::ElasticStructure<2, fem::Axisymmetric>&,
                                                             const pump::Region<2>&, double, double);
template pump::BloodDamageSample<3> pump_blood_damage_sample(const fsi::MonolithicFsiSolver<3, fem::Cartesian<3>>&,
                                                             const structure::ElasticStructure<3, fem::Cartesian<3>>&,
                                                             const pump::Region<3>&, double, double);

fsi::FsiSettings pump_fsi_settings(const PumpCase& settings, fsi::MonolithicSolver solver) {
  return {.time_step_s = settings.time_step_s(),
          .fluid_scheme = settings.numerics.fluid_scheme,
          .structure_scheme = settings.numerics.structure_scheme,
          .solver = solver,
          .gmres = {},
          .geometry = settings.numerics.geometry,
          .geometry_iterations = settings.numerics.geometry_iterations,
          .geometry_tolerance = settings.numerics.geometry_tolerance,
          .convection = settings.numerics.convection,
          .nonlinear = settings.numerics.nonlinear};
}

#define WMBP_INSTANTIATE(dim)                                                                                      \
  template physics::UnsteadyFlowProblem<dim> pump_flow_problem<dim>(const PumpCase&, const std::vector<std::string>&); \
  template double flange_mesh_size<dim>(const mesh::SimplexMesh<dim>&, double);                                    \
  template std::shared_ptr<levelset::MovingBody<dim>> moving_with_holder<dim>(levelset::LevelSetPtr<dim>,          \
                                                                              const pump::HolderMotion&);          \
  template structure::ContactParameters pump_contact_parameters<dim>(const PumpCase&, const pump::CrossSection&,   \
                                                                     const mesh::SimplexMesh<dim>&);               \
  template std::vector<std::shared_ptr<const structure::ContactWall<dim>>> flange_walls<dim>(                      \
      const mesh::SimplexMesh<dim>&);
WMBP_INSTANTIATE(2)
WMBP_INSTANTIATE(3)
#undef WMBP_INSTANTIATE

}  // namespace wmbp::axisym
