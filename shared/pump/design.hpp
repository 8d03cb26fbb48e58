#pragma once
/// A pump design as data: the axisymmetric (r, z) dimensions of a wave membrane pump read from a
/// design YAML (data/designs/*.yaml). Lengths in millimetres exactly as written in the file, z up,
/// the outlet boundary at the bottom; cross_section() turns them into SI geometry.
///
/// Or the cross-section comes from a file of the user's (`geometry: my-pump.geo`, a gmsh .geo or
/// .msh with the physical groups of pump/user_section.hpp); then only file, description and
/// geometry are set.
///
/// Parts (see data/designs/README.md): outlet channel, lower flange (cone + flat part), upper
/// flange (the stator's conical lower face), housing, inlet channel, stator, magnet ring, wave
/// membrane (tapering thickness), holder (an annulus at the rim, or the J-shape wall).
#include <filesystem>
#include <string>

namespace wmbp::pump {

/// Axial outlet channel r <= radius from the outlet boundary z up to the lower flange [mm].
struct Outlet {
  double radius = 0.0;
  double z = 0.0;
};

/// Lower pump-head flange: the cone z(r) from (outlet radius, inner_z) to (cone_outer_radius,
/// outer_z), then flat at outer_z out to the housing [mm].
struct LowerFlange {
  double inner_z = 0.0;
  double cone_outer_radius = 0.0;
  double outer_z = 0.0;
};

/// Upper pump-head flange, the stator's lower face: the cone through (inner_radius, inner_z) and
/// (outer_radius, outer_z), extended to the axis and cut by the stator's side [mm].
struct UpperFlange {
  double inner_radius = 0.0;
  double inner_z = 0.0;
  double outer_radius = 0.0;
  double outer_z = 0.0;

  /// Height of the cone at radius r [mm].
  double z_at(double r) const { return inner_z + (r - inner_radius) * (outer_z - inner_z) / (outer_radius - inner_radius); }
};

/// Housing wall r = inner_radius from the lower flange's flat part up to top_z [mm].
struct Housing {
  double inner_radius = 0.0;
  double top_z = 0.0;
};

/// Axial inlet channel r <= radius from the housing top up to the inlet boundary top_z [mm].
struct Inlet {
  double radius = 0.0;
  double top_z = 0.0;
};

/// Fixed central actuator r <= radius from the upper flange up to top_z, outer corners rounded [mm].
struct Stator {
  double radius = 0.0;
  double top_z = 0.0;
  double corner_radius = 0.0;
};

/// Rigid magnet ring around the stator: a rounded rectangle in (r, z) [mm].
struct MagnetRing {
  double inner_radius = 0.0;
  double outer_radius = 0.0;
  double bottom_z = 0.0;
  double top_z = 0.0;
  double corner_radius = 0.0;
};

/// Wave membrane at rest: inner_radius <= r <= outer_radius, symmetric about z = mid_z, thickness
/// linear in r from thickness_inner (tip, the central orifice) to thickness_outer (rim) [mm].
struct Membrane {
  double inner_radius = 0.0;
  double outer_radius = 0.0;
  double mid_z = 0.0;
  double thickness_inner = 0.0;
  double thickness_outer = 0.0;

  /// Thickness at radius r [mm].
  double thickness_at(double r) const {
    return thickness_inner + (r - inner_radius) * (thickness_outer - thickness_inner) / (outer_radius - inner_radius);
  }
};

enum class HolderShape { annulus, j_wall };

/// Rigid holder bonded to the membrane rim, moving with the ring [mm].
///   annulus: the rectangle inner_radius <= r <= outer_radius, bottom_z <= z <= top_z, its inner face
///            at the membrane rim (flat design);
///   j_wall:  a wall inner_radius <= r <= outer_radius up to top_z, joined to a foot of the rim's
///            thickness at the rim by arcs of radius bend_outer_radius (outer face) and
///            bend_inner_radius (inner face) (J-shape design).
struct Holder {
  HolderShape shape = HolderShape::annulus;
  double inner_radius = 0.0;
  double outer_radius = 0.0;
  double bottom_z = 0.0;  ///< annulus only
  double top_z = 0.0;
  double bend_outer_radius = 0.0;  ///< j_wall only
  double bend_inner_radius = 0.0;  ///< j_wall only
};

struct Design {
  std::filesystem::path file;  ///< the design file it was read from
  std::string description;
  /// A user's cross-section file (.geo or .msh, absolute or relative to the working directory);
  /// empty for a parametric design, whose dimensions follow.
  std::filesystem::path geometry;
  Outlet outlet;
  LowerFlange lower_flange;
  UpperFlange upper_flange;
  Housing housing;
  Inlet inlet;
  Stator stator;
  MagnetRing magnet_ring;
  Membrane membrane;
  Holder holder;
};

/// Reads and checks a design file. Throws InputError naming file, line, key and what is allowed for
/// a missing, unknown or out-of-range key, and for dimensions that are valid alone but do not make a
/// pump together (a membrane crossing a flange, a ring touching the stator, ...). A design with
/// `geometry:` has no other keys but `description`; its file must exist and be a .geo or .msh (an
/// STL is refused: a 3D surface, for the 3D solvers).
Design load_design(const std::filesystem::path& file);

}  // namespace wmbp::pump
