#pragma once
/// The meshes of the axisymmetric pump, made by gmsh from the cross-section's polygons (through the
/// gmsh door, mesh/gmsh_mesh.hpp): the fixed background (r, z) mesh of the fluid outline that the
/// moving membrane, holder and ring cut, and the membrane's own Lagrangian mesh. Linear triangles:
/// the P2 nodes of the structure are made by its dof map. Lengths in metres. A user's .msh
/// geometry (pump/user_section.hpp) brings its own meshes, which are used as they are.
#include "mesh/simplex_mesh.hpp"
#include "pump/cross_section.hpp"

namespace wmbp::axisym {

/// Element sizes of the background mesh [m]. Zones: the pump head (between the flanges, around the
/// membrane and the holder) fine, the clearance between stator and ring medium, the moving bodies'
/// paths medium, the rest of the chamber and the inlet channel coarse. Away from a finer zone the
/// size grows by `grading` per unit distance. The defaults (about 6700 vertices for the flat
/// design, 3 periods in about a minute) are the coarsest sizes whose flow rate is within a few per
/// cent of finer meshes' (axisym/README.md, calibration); `refinement` divides every size, so that
/// refinement 1, 1.25, 1.6 (about 1.6x the vertices each) make a convergence study.
struct BackgroundMeshSize {
  double pump_head = 0.2e-3;   ///< about 7 cells across the 1.36 mm gaps at the membrane tip
  double ring_gap = 0.14e-3;   ///< 3–4 cells across the flat design's 0.5 mm clearance
  double bodies = 0.32e-3;     ///< around the ring and the holder over their stroke
  double chamber = 1.2e-3;     ///< the rest of the chamber (above the stator, beside the ring)
  double inlet = 2.0e-3;       ///< the inlet channel
  double grading = 0.25;        ///< size growth per unit distance from a zone [-]
  double stroke_margin = 1e-3;  ///< zones around moving bodies extend this far beyond them at rest
  double refinement = 1.0;      ///< divides every size [-], > 0
};

/// Element size of the membrane mesh: the local thickness divided by cells_through_thickness, so
/// that the thin tip is finer than the rim. gmsh's edges scatter around the size it is asked for,
/// hence the target is a little finer than thickness/4 for at least 4 cells through the thickness.
struct MembraneMeshSize {
  double cells_through_thickness = 7.5;
  double refinement = 1.0;  ///< divides the size [-], > 0
};

/// Facet tag numbers shared by every pump mesh (also their physical-group numbers in .msh files).
int facet_tag(pump::EdgeTag tag);

/// Linear triangles of the fixed fluid outline; facet tags axis, inlet, outlet, wall, upper_flange,
/// lower_flange; one cell region "fluid". Throws InputError if gmsh fails. A section with a mesh
/// file: its surface "fluid" as it is (`sizes` unused).
mesh::SimplexMesh<2> background_mesh(const pump::CrossSection& section, const BackgroundMeshSize& sizes = {});

/// Linear triangles of the membrane at rest; facet tags holder (the rim bonded to the holder) and
/// membrane_surface; one cell region "membrane". A section with a mesh file: its surface "membrane".
mesh::SimplexMesh<2> membrane_mesh(const pump::CrossSection& section, const MembraneMeshSize& sizes = {});

/// The background element size wanted at a point [m] (the size field of background_mesh).
double background_size_at(const pump::CrossSection& section, const BackgroundMeshSize& sizes, const Point<2>& x);

/// The cross-section as gmsh .geo text with the physical groups of a user geometry
/// (pump/user_section.hpp), in metres: read back as a design's geometry it gives the same section, and
/// it is a template for users' own.
std::string cross_section_geo(const pump::CrossSection& section);

/// The meshes of a cross-section in one .msh file with the physical groups of a user geometry: the
/// background as surface "fluid", the membrane as "membrane", the ring and the holder as "ring" and
/// "holder_body". Read back as a design's geometry it gives the same meshes.
void write_cross_section_msh(const pump::CrossSection& section, const mesh::SimplexMesh<2>& background,
                             const mesh::SimplexMesh<2>& membrane, const std::filesystem::path& file);

}  // namespace wmbp::axisym
