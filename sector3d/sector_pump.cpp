#include "sector3d/sector_pump.hpp"

#include "axisym/pump_scene.hpp"
#include "levelset/oriented_surface.hpp"
#include "levelset/shapes.hpp"

#include <cmath>

namespace wmbp::sector3d {
namespace {

using Coords = fem::Cartesian<3>;

/// Points along the mid-plane of the membrane at rest, from the leading to the trailing edge,
/// where the envelope is recorded (as in 2D).
constexpr int envelope_point_count = 41;
/// The azimuth of the sensors and the envelope: the sector's middle, farthest from the cut planes.
constexpr double probe_azimuth = 0.5 * sector_angle;

std::string tag(pump::EdgeTag edge) { return std::string(pump::tag_name(edge)); }

std::vector<std::string> cut_planes() {
  return {std::string(cut_plane_name(CutPlane::start)), std::string(cut_plane_name(CutPlane::end))};
}

/// The membrane mesh's rim (bonded to the holder at the trailing edge's radius) is polygonal in
/// azimuth: it lies inside the exact circle by up to the sagitta h^2 / (8 r) of its longest edge h.
double rim_sagitta(const mesh::SimplexMesh<3>& membrane, const pump::CrossSection& section) {
  double longest = 0.0;
  for (mesh::Index c = 0; c < membrane.n_cells(); ++c)
    longest = std::max(longest, mesh::simplex_diameter(membrane.cell_points(c)));
  return longest * longest / (8.0 * section.membrane_points.trailing_edge[0]);
}

/// The material point of the membrane mesh at the point `rz` of the cross-section, at the probes'
/// azimuth; a point on the rim moved inward by the rim's sagitta, into the mesh.
Point<3> membrane_point(const pump::CrossSection& section, double sagitta, const Point<2>& rz) {
  const double r = rz[0] >= section.membrane_points.trailing_edge[0] ? rz[0] - sagitta : rz[0];
  return {r * std::cos(probe_azimuth), r * std::sin(probe_azimuth), rz[1]};
}

std::shared_ptr<levelset::MovingBody<3>> revolved_with_holder(levelset::LevelSetPtr<2> cross_section,
                                                              const pump::HolderMotion& motion, double margin_m = 0.0) {
  levelset::LevelSetPtr<3> body = std::make_shared<levelset::BodyOfRevolution>(std::move(cross_section));
  if (margin_m > 0.0) body = std::make_shared<levelset::Grown<3>>(std::move(body), margin_m);
  return axisym::moving_with_holder<3>(std::move(body), motion);
}

}  // namespace

SectorPump::SectorPump(const pump::CrossSection& section, const mesh::SimplexMesh<3>& background,
                       const mesh::SimplexMesh<3>& membrane, const axisym::PumpCase& settings,
                       fsi::MonolithicSolver solver)
    : settings_(settings),
      motion_(settings.operating_point, settings.numerics.ramp_periods),
      membrane_(membrane, settings.membrane,
                {structure::translated<3>(tag(pump::EdgeTag::holder),
                                          [motion = motion_](double t) { return Vector<3>(0.0, 0.0, motion.displacement(t)); })},
                settings.numerics.membrane_degree, cut_planes()),
      deformed_(membrane_.dofs(), cut_planes()) {
  fsi::FsiProblem<3> problem{.flow = axisym::pump_flow_problem<3>(settings, cut_planes()),
                             .rigid_bodies = {},
                             .structure_mirror_planes = cut_planes()};
  // The holder grown by twice the rim's sagitta overlaps the faceted rim, which it is bonded to:
  // else thin closed pockets of fluid between them float in pressure (a few per sector at the
  // default mesh). Its other faces move into the fluid by as much, a geometric error of the
  // order of the mesh's own chords.
  const double sagitta = rim_sagitta(membrane, section);
  problem.rigid_bodies.push_back(revolved_with_holder(pump::holder_level_set(section), motion_, 2.0 * sagitta));
  if (settings.scene.magnet_ring) problem.rigid_bodies.push_back(revolved_with_holder(pump::ring_level_set(section), motion_));
  contact_ = std::make_unique<structure::ContactModel<3, Coords>>(
      membrane_.dofs(), axisym::flange_walls(background), axisym::pump_contact_parameters(settings, section, background),
      std::vector{tag(pump::EdgeTag::membrane_surface)});
  solver_ = std::make_unique<fsi::MonolithicFsiSolver<3, Coords>>(background, membrane_, std::move(problem),
                                                                  axisym::pump_fsi_settings(settings, solver), contact_.get());
  solver_->initialise(0.0);

  const pump::MembraneReferencePoints& points = section.membrane_points;
  for (const Point<2>& x : {points.leading_edge, points.midpoint, points.trailing_edge})
    sensors_.emplace_back(membrane_.dofs(), membrane_point(section, sagitta, x));
  for (int k = 0; k < envelope_point_count; ++k) {
    const double s = double(k) / (envelope_point_count - 1);
    const Point<2> x = (1.0 - s) * points.leading_edge + s * points.trailing_edge;
    envelope_points_.emplace_back(membrane_.dofs(), membrane_point(section, sagitta, x));
    envelope_radii_.push_back(x[0]);
  }
  pump_head_ = [head = pump::pump_head_region(section)](const Point<3>& x) {
    return head(Point<2>(std::hypot(x[0], x[1]), x[2]));
  };
}

SectorPump::~SectorPump() = default;

const fsi::FsiStepDiagnostics& SectorPump::step() {
  const fsi::FsiStepDiagnostics& diagnostics = solver_->step();
  deformed_.deform(solver_->structure_state().displacement);
  return diagnostics;
}

void SectorPump::restore(const fsi::FsiCheckpoint& level) {
  solver_->restore(level);
  deformed_.deform(solver_->structure_state().displacement);
}

pump::PumpSample SectorPump::sample() const {
  const auto& flow = solver_->flow();
  const Eigen::VectorXd& displacement = solver_->structure_state().displacement;
  pump::PumpSample s{.time_s = time(),
                     .inlet_flow_m3_s = -full_pump_factor * flow.flow_rate(tag(pump::EdgeTag::inlet)),
                     .outlet_flow_m3_s = full_pump_factor * flow.flow_rate(tag(pump::EdgeTag::outlet)),
                     .holder_displacement_m = motion_.displacement(time()),
                     // the surface with its two mirror images is the whole membrane
                     .structure_volume_m3 = levelset::enclosed_measure(deformed_.level_set()->surface()),
                     .fluid_volume_m3 = full_pump_factor * flow.fluid_volume()};
  for (std::size_t k = 0; k < sensors_.size(); ++k) s.sensor_displacement_m[k] = sensors_[k].value(displacement)[2];
  if (settings_.scene.contact) {
    // The sector's radial forces cancel in the whole pump; its axial force adds up.
    const structure::ContactReport<3> report = solver_->contact_report();
    s.contact_force_N = full_pump_factor * std::abs(report.force[2]);
    s.contact_area_m2 = full_pump_factor * report.active_area;
  }
  return s;
}

pump::BloodDamageSample<3> SectorPump::blood_damage_sample() const {
  return axisym::pump_blood_damage_sample(*solver_, membrane_, pump_head_, settings_.flow.fluid.viscosity);
}

std::vector<double> SectorPump::envelope_displacements() const {
  std::vector<double> axial;
  axial.reserve(envelope_points_.size());
  for (const auto& point : envelope_points_) axial.push_back(point.value(solver_->structure_state().displacement)[2]);
  return axial;
}

}  // namespace wmbp::sector3d
