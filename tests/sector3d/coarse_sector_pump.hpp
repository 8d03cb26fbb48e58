#pragma once
// The flat design's sector pump on meshes coarser than the default (background refinement 0.8, two
// membrane cells through the thickness) at f = 120 Hz, H = 50 mmHg, P_out = 120 mmHg and a given
// stroke, with the swept volume that scales its volume balance: the scene of the sector pump tests.
#include "sector3d/sector_pump.hpp"

#include "core/units.hpp"

#include <filesystem>
#include <numbers>

namespace wmbp::sector3d::testing {

struct CoarseSectorPump {
  explicit CoarseSectorPump(double stroke_m)
      : section(pump::cross_section(
            pump::load_design(std::filesystem::path(WMBP_SOURCE_DIR) / "data/designs/flat.yaml"))),
        background(revolved_background_mesh(section, sector_angle, {.refinement = 0.8})),
        membrane(revolved_membrane_mesh(section, sector_angle, {.cells_through_thickness = 2.0})),
        settings(settings_at(stroke_m)),
        pump(section, background, membrane, settings) {}

  /// The volume a rigid disc of the membrane's size sweeps in one period [m^3].
  double swept_volume() const {
    const double tip = section.membrane_points.leading_edge[0], rim = section.membrane_points.trailing_edge[0];
    return 2.0 * settings.operating_point.stroke_m * std::numbers::pi * (rim * rim - tip * tip);
  }

  pump::CrossSection section;
  mesh::SimplexMesh<3> background, membrane;
  axisym::PumpCase settings;
  SectorPump pump;

 private:
  static axisym::PumpCase settings_at(double stroke_m) {
    axisym::PumpCase settings;
    settings.operating_point = {.head_Pa = 50.0 * units::mmHg, .frequency_Hz = 120.0, .stroke_m = stroke_m,
                                .outlet_pressure_Pa = 120.0 * units::mmHg};
    settings.membrane = structure::ElasticMaterial::membrane();
    return settings;
  }
};

}  // namespace wmbp::sector3d::testing
