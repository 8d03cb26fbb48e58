#pragma once
/// A pump cross-section given by the user as a gmsh file (`geometry: my-pump.geo` in a design file),
/// read through the gmsh door (mesh/gmsh_mesh.hpp). The (r, z) half-plane z = 0 of the file, in
/// metres, with these named physical groups (the names are the pump's facet tags, tag_name()):
///
///   physical surface "fluid"      the fixed fluid domain: the housing's interior without the stator
///   physical curves  "axis", "inlet", "outlet", "wall", "upper_flange", "lower_flange"
///                                 its boundary, every curve in exactly one of them
///   physical surface "membrane"   the membrane at rest
///   physical curves  "holder", "membrane_surface"
///                                 its boundary: the rim bonded to the holder, the rest
///   "ring", "holder_body"         the magnet ring's and the holder's cross-sections (rigid bodies
///                                 moving with the holder motion), each a physical surface or a
///                                 physical curve around it
///
/// A .geo is read as geometry: straight lines stay straight, other curves (arcs, splines) become
/// polylines of 32 pieces; the meshes are then made by gmsh from the polygons with the project's size
/// fields, as for a parametric design. A .msh is read as a mesh: its surfaces "fluid" and "membrane"
/// are the background and membrane meshes, used as they are; the polygons are their boundaries.
///
/// What the pump needs beyond the polygons is derived from them:
///   - membrane reference points: the mid-thickness at the membrane's smallest r (leading edge), at
///     its largest r (trailing edge) and halfway between in r (midpoint);
///   - flange lines z(r): piecewise-linear through the vertices of the tagged flange curves (each
///     must be a graph z(r), no vertical pieces), continued below their smallest r along their first
///     piece and beyond their largest r horizontally;
///   - outline figures (OutlineFigures): outlet and inlet boundaries at the lowest and highest
///     points, the housing at the largest r, its top the highest point outside the inlet radius, the
///     stator's side at the upper flange's largest r, the pump head out to the membrane's rim;
///   - volumes of revolution of the polygons; a ring or holder that is an axis-aligned rectangle
///     becomes a RoundedBox (exact level set), any other a polygon (SurfaceDistance).
/// The file is not checked for overlaps (a membrane crossing a flange, a ring in the stator): the
/// run's penetration check stops such a pump.
#include "pump/cross_section.hpp"

namespace wmbp::pump {

/// The cross-section of a design with `geometry:` set. Throws InputError naming the file for a
/// missing physical group (and the group), curves that do not close into one loop, or a flange that is
/// not a graph z(r).
CrossSection user_cross_section(const Design& design);

}  // namespace wmbp::pump
