#include "axisym/mesh_files.hpp"

#include "axisym/axisym_keys.hpp"
#include "axisym/pump_meshes.hpp"
#include "axisym/pump_picture.hpp"
#include "mesh/gmsh_mesh.hpp"

#include <fmt/format.h>

#include <fstream>

namespace wmbp::axisym {

void write_mesh_files(const config::Case& input, const std::filesystem::path& output) {
  if (input.model() != "axisym")
    throw InputError(input.where("model"), "model", fmt::format("`wmbp mesh` makes pump meshes; model '{}' has none", input.model()),
                     "axisym");
  const pump::CrossSection section = pump::cross_section(design_of(input));
  const auto background = background_mesh(section, background_mesh_size_of(input));
  const auto membrane = membrane_mesh(section, membrane_mesh_size_of(input));

  std::error_code error;
  std::filesystem::create_directories(output, error);
  if (error) throw InputError({output.string(), 0}, "-o", "cannot create the output folder: " + error.message());
  mesh::write_gmsh(background, output / "background.msh");
  mesh::write_gmsh(membrane, output / "membrane.msh");
  write_cross_section_svg(output / "cross-section.svg", section, &background);
  // The cross-section as a user geometry, as geometry and as meshes: templates for a design's
  // `geometry:` that give this section back.
  {
    std::ofstream geo(output / "cross-section.geo");
    geo << cross_section_geo(section);
    if (!geo) throw InputError({(output / "cross-section.geo").string(), 0}, "-o", "cannot write the geometry");
  }
  write_cross_section_msh(section, background, membrane, output / "cross-section.msh");

  constexpr double cm3 = 1e-6, mm = 1e-3;
  fmt::print("design {} ({})\n", section.design.file.string(), section.design.description);
  if (!section.design.geometry.empty())
    fmt::print("geometry {} ({})\n", section.design.geometry.string(),
               section.mesh_file.empty() ? "gmsh geometry, meshed with the case's mesh.* sizes"
                                         : "meshes read as they are; the case's mesh.* keys do not apply");
  if (section.mesh_file.empty())
    fmt::print("background mesh: {} vertices, {} triangles (refinement {})\n", background.n_vertices(), background.n_cells(),
               input.real("mesh.refinement"));
  else
    fmt::print("background mesh: {} vertices, {} triangles (from {})\n", background.n_vertices(), background.n_cells(),
               section.mesh_file.filename().string());
  fmt::print("membrane mesh:   {} vertices, {} triangles\n", membrane.n_vertices(), membrane.n_cells());
  fmt::print("housing volume (cylinder inside the housing wall, stator included): {:.2f} cm^3\n", section.housing_volume / cm3);
  fmt::print("chamber volume (inside the fixed outline):                         {:.2f} cm^3\n", section.chamber_volume / cm3);
  fmt::print("fluid volume at rest (without membrane, holder, ring):            {:.2f} cm^3\n", section.fluid_volume / cm3);
  fmt::print("membrane {:.3f} cm^3, holder {:.3f} cm^3, ring {:.3f} cm^3\n", section.membrane_volume / cm3,
             section.holder_volume / cm3, section.ring_volume / cm3);
  fmt::print("gaps membrane-flange at the tip: upper {:.3f} mm, lower {:.3f} mm; at the rim: upper {:.3f} mm, lower {:.3f} mm\n",
             section.gaps.tip_upper / mm, section.gaps.tip_lower / mm, section.gaps.rim_upper / mm, section.gaps.rim_lower / mm);
  fmt::print("wrote {}, {}, {}, {}, {}\n", (output / "background.msh").string(), (output / "membrane.msh").string(),
             (output / "cross-section.svg").string(), (output / "cross-section.geo").string(),
             (output / "cross-section.msh").string());
}

}  // namespace wmbp::axisym
