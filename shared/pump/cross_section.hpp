#pragma once
/// The (r, z) cross-section of a pump design in SI metres: the fixed fluid outline with a tag per
/// edge, the membrane at rest, the rigid moving bodies (magnet ring, holder) and derived figures.
/// Curved parts (the stator's rounded corners, the J holder's bend) are polylines, so that meshes of
/// the polygons have exactly the polygons' areas. Made from a parametric design (cross_section) or
/// from a user's gmsh file (pump/user_section.hpp, the same members derived from its polygons).
#include "core/point.hpp"
#include "levelset/level_set.hpp"
#include "levelset/oriented_surface.hpp"
#include "pump/design.hpp"

#include <filesystem>
#include <functional>
#include <optional>
#include <string_view>
#include <vector>

namespace wmbp::pump {

/// The part of the boundary an edge belongs to; the names are the mesh facet tags.
enum class EdgeTag { axis, inlet, outlet, wall, upper_flange, lower_flange, holder, membrane_surface };

/// "axis", "inlet", "outlet", "wall", "upper_flange", "lower_flange", "holder", "membrane_surface".
std::string_view tag_name(EdgeTag tag);

/// A closed polygon, counter-clockwise, whose edge k runs from vertex k to vertex k+1 (mod n) and
/// carries edge_tags[k] [m].
struct TaggedPolygon {
  std::vector<Point<2>> vertices;
  std::vector<EdgeTag> edge_tags;

  /// Enclosed area [m^2].
  double area() const;
  /// Volume of the solid of revolution about r = 0 (Pappus: 2π ∫ r dA) [m^3].
  double revolved_volume() const;
  /// The polygon as a closed surface for level sets (SurfaceDistance<2>).
  levelset::ClosedSurface<2> surface() const;
};

/// Axis-aligned rounded rectangle: the parameters of levelset::Box<2> [m].
struct RoundedBox {
  Point<2> lower;
  Point<2> upper;
  double corner_radius = 0.0;
};

/// Points of the membrane's mid-plane where displacements are reported [m].
struct MembraneReferencePoints {
  Point<2> leading_edge;   ///< tip, at the inner radius (the central orifice)
  Point<2> midpoint;       ///< halfway between tip and rim
  Point<2> trailing_edge;  ///< rim, at the outer radius (bonded to the holder)
};

/// Vertical gaps between the membrane's surfaces and the flange cones at rest [m].
struct FlangeGaps {
  double tip_upper = 0.0;  ///< membrane top to the upper flange at the inner radius
  double tip_lower = 0.0;  ///< membrane bottom to the lower flange at the inner radius
  double rim_upper = 0.0;  ///< at the outer radius, to the upper cone extended beyond the stator
  double rim_lower = 0.0;
};

/// Radii and heights of the fixed outline that the mesh size zones and the picture are placed by [m].
struct OutlineFigures {
  double outlet_z = 0.0;        ///< the outlet boundary, the outline's lowest point
  double outlet_radius = 0.0;
  double inlet_z = 0.0;         ///< the inlet boundary, the outline's highest point
  double inlet_radius = 0.0;
  double housing_radius = 0.0;  ///< the housing wall, the outline's largest radius
  double housing_bottom_z = 0.0;  ///< where the housing wall meets the lower flange
  double housing_top_z = 0.0;   ///< the chamber's top, where the inlet channel begins
  double stator_radius = 0.0;   ///< the stator's side, where the upper flange ends
  double stator_top_z = 0.0;
  double pump_head_radius = 0.0;  ///< the pump head's outer radius (membrane rim, or a holder wall beyond it)
  double pump_head_top_z = 0.0;   ///< the upper flange at the stator's side
};

struct CrossSection {
  /// The fixed fluid domain: axis, outlet, lower flange (cone + flat), housing, top, inlet channel,
  /// inlet, axis above the stator, stator (rounded corners), upper flange. Tags: axis, inlet, outlet,
  /// wall, upper_flange, lower_flange.
  TaggedPolygon outline;
  /// The membrane at rest (tapering thickness); the rim edge bonded to the holder is tagged holder,
  /// the rest membrane_surface.
  TaggedPolygon membrane;
  /// The magnet ring's cross-section (its rounded corners as polylines).
  std::vector<Point<2>> ring;
  /// The ring as a rounded rectangle, when it is one (every parametric design; a user's ring that is
  /// an axis-aligned rectangle): its level set is then exact at the corners.
  std::optional<RoundedBox> ring_box;
  /// The holder's cross-section (untagged edges: the holder is a rigid body cutting the fluid).
  std::vector<Point<2>> holder;
  /// The holder as a rectangle, when it is one (the flat design's annulus; a user's axis-aligned
  /// rectangle).
  std::optional<RoundedBox> holder_box;
  MembraneReferencePoints membrane_points;
  /// The lines of the flanges, z as a function of r [m]: a parametric design's cones (the upper
  /// extended beyond the stator), a user's flange polylines (pump/user_section.hpp).
  double lower_flange_z(double r) const { return lower_flange_line(r); }
  double upper_flange_z(double r) const { return upper_flange_line(r); }
  std::function<double(double)> lower_flange_line;
  std::function<double(double)> upper_flange_line;
  /// The membrane's thickness at rest at radius r, clamped to its radial extent [m].
  std::function<double(double)> membrane_thickness;
  OutlineFigures figures;
  /// A user's .msh file whose surfaces "fluid" and "membrane" are the meshes, used as they are;
  /// empty: gmsh meshes the polygons (axisym/pump_meshes.hpp).
  std::filesystem::path mesh_file;

  // Derived figures.
  double chamber_volume = 0.0;   ///< enclosed by the fixed outline (fluid and moving bodies) [m^3]
  double fluid_volume = 0.0;     ///< the chamber volume without membrane, holder and ring at rest [m^3]
  double housing_volume = 0.0;   ///< the cylinder inside the housing wall, stator included (the thesis' "~75 cm^3") [m^3]
  double membrane_volume = 0.0;  ///< [m^3]
  double ring_volume = 0.0;      ///< [m^3]
  double holder_volume = 0.0;    ///< [m^3]
  FlangeGaps gaps;

  Design design;  ///< what it was made from [mm]
};

/// The cross-section of a design, in metres: from its dimensions, or from its geometry file
/// (user_cross_section). Throws InputError for a bad geometry file.
CrossSection cross_section(const Design& design);

/// The polyline of a rounded rectangle, counter-clockwise from its lower left corner, the corners'
/// arcs as in the outline's [m].
std::vector<Point<2>> rounded_box_polygon(const RoundedBox& box);
/// The smallest axis-aligned box around a polygon (corner radius 0) [m].
RoundedBox bounding_box(const std::vector<Point<2>>& polygon);

/// The magnet ring as a level set (exact signed distance, negative inside): a Box for a rounded
/// rectangle, else a SurfaceDistance of its polygon.
levelset::LevelSetPtr<2> ring_level_set(const CrossSection& section);
/// The holder as a level set: a Box for the annulus, a SurfaceDistance of its polygon otherwise (J wall).
levelset::LevelSetPtr<2> holder_level_set(const CrossSection& section);

}  // namespace wmbp::pump
