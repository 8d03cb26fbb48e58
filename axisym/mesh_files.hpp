#pragma once
/// `wmbp mesh CASE.yaml`: the design's meshes and picture written to a folder, with the counts and
/// the design's derived figures printed.
#include "config/case.hpp"

#include <filesystem>

namespace wmbp::axisym {

/// Writes OUTDIR/background.msh and OUTDIR/membrane.msh (gmsh 4.1, facet tags as physical groups),
/// OUTDIR/cross-section.svg (with the background mesh), and the cross-section as a user geometry
/// (pump/user_section.hpp) twice: OUTDIR/cross-section.geo (geometry) and OUTDIR/cross-section.msh
/// (these meshes) for an axisym case, and prints vertex and cell counts, chamber and fluid volumes
/// [cm^3] and the membrane-to-flange gaps [mm], and for a user geometry whether its meshes were made
/// with the case's sizes or read as they are.
/// Throws InputError for a case of another model, a missing or bad design, or an unwritable folder.
void write_mesh_files(const config::Case& input, const std::filesystem::path& output);

}  // namespace wmbp::axisym
