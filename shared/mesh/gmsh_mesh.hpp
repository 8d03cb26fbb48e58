#pragma once
/// The door to gmsh: meshes come in as `.msh` files (format 4.1, or any format gmsh reads) or as
/// `.geo` geometry that gmsh meshes on load, and leave as SimplexMesh with
///   - physical groups of dimension dim-1 -> facet tags (their names in facet_tag_names()),
///   - physical groups of dimension dim   -> cell regions (their names in region_names()).
/// write_gmsh() takes a SimplexMesh (or several, overlapping ones) back out to a `.msh` file;
/// read_gmsh_region() reads one named cell region of such a file, and physical_boundaries() the
/// outlines of a 2D file's physical groups (its geometry when it is not meshed).
/// Only linear triangles/tetrahedra are accepted: P2 nodes are made by the finite element dof map.
/// Unnamed physical groups keep their tag without a name. 2D meshes must lie in the plane z = 0.
///
/// Mesh sizes: a .geo states its own (point sizes, `Field[...]` definitions such as Distance +
/// Threshold, `Background Field`); MeshSizeControls adds bounds and a size callback on top.
/// gmsh is global state: use it from one thread. Only gmsh_mesh.cpp includes gmsh.h.
#include "mesh/simplex_mesh.hpp"

#include <array>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace wmbp::mesh {

/// Keeps gmsh initialised (quiet, no user configuration files) for its lifetime. Sessions nest:
/// the first one initialises gmsh, the last one finalises it. The functions below open a session
/// of their own when none is open, so holding one only saves re-initialising between calls.
class GmshSession {
 public:
  GmshSession();
  ~GmshSession();
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;
};

/// Size controls for meshing a geometry; gmsh uses the smallest of all size prescriptions.
template <int dim>
struct MeshSizeControls {
  double min_size = 0.0;  ///< lower bound on the element size [m]; 0: none
  double max_size = 0.0;  ///< upper bound on the element size [m]; 0: none
  /// Element size wanted at a point [m]; empty: none.
  std::function<double(const Point<dim>&)> size_at;
};

/// Reads a mesh file (`.msh`), or meshes a `.geo` file in dimension dim when it holds no mesh yet.
/// Throws InputError naming the file if it is missing, malformed, or holds no linear simplices.
template <int dim>
SimplexMesh<dim> read_gmsh(const std::filesystem::path& file);

/// Reads the cells of the physical group named `region` (dimension dim) of a mesh file, with the
/// tagged facets on them; other cells, and facet tags none of whose facets lie on them, are left out.
/// Throws InputError naming the file and the region if there is no such group.
template <int dim>
SimplexMesh<dim> read_gmsh_region(const std::filesystem::path& file, std::string_view region);

/// A straight piece of a 2D boundary [m].
using Segment2 = std::array<Point<2>, 2>;

/// A named physical group's boundary: `dimension` 1 for a physical curve, 2 for a physical surface.
struct PhysicalBoundary {
  int dimension = 0;
  std::vector<Segment2> segments;
};

/// The boundaries of the named physical groups of a 2D `.geo` or `.msh` file (z = 0), by name, as
/// segments in no particular order or orientation [m]:
///   - a physical curve: its curves; a physical surface: the boundary of the union of its surfaces;
///   - meshed entities (a .msh) give the edges of their elements, unmeshed ones (a .geo) their
///     geometry: a straight line its end points, any other curve `curve_segments` equal pieces of
///     its parameter range (between its end points exactly, so that neighbouring curves join).
/// Throws InputError naming the file if gmsh cannot read it.
std::map<std::string, PhysicalBoundary, std::less<>> physical_boundaries(const std::filesystem::path& file,
                                                                         int curve_segments = 32);

/// Meshes a geometry given as .geo text (gmsh's own language) in dimension dim.
/// Throws InputError (file "<geo text>") if gmsh reports an error or no cells come out.
template <int dim>
SimplexMesh<dim> mesh_from_geo(std::string_view geo_text, const MeshSizeControls<dim>& sizes = {});

/// Writes a mesh as a gmsh `.msh` file (format 4.1, ASCII) that read_gmsh reads back unchanged:
/// facet tags and cell regions become physical groups with their names. 2D meshes lie at z = 0.
/// Throws InputError naming the file if it cannot be written.
template <int dim>
void write_gmsh(const SimplexMesh<dim>& mesh, const std::filesystem::path& file);

/// Writes several meshes into one `.msh` file (format 4.1, ASCII), each with nodes of its own (they
/// may overlap), so that read_gmsh_region() reads each region back unchanged. Facet tags and cell
/// regions of the same name share one physical group; groups keep their numbers unless two names
/// claim the same number, when the later one takes the next free number.
template <int dim>
void write_gmsh(const std::vector<const SimplexMesh<dim>*>& meshes, const std::filesystem::path& file);

extern template SimplexMesh<2> read_gmsh(const std::filesystem::path&);
extern template SimplexMesh<3> read_gmsh(const std::filesystem::path&);
extern template SimplexMesh<2> mesh_from_geo(std::string_view, const MeshSizeControls<2>&);
extern template SimplexMesh<3> mesh_from_geo(std::string_view, const MeshSizeControls<3>&);
extern template void write_gmsh(const SimplexMesh<2>&, const std::filesystem::path&);
extern template void write_gmsh(const SimplexMesh<3>&, const std::filesystem::path&);
extern template SimplexMesh<2> read_gmsh_region(const std::filesystem::path&, std::string_view);
extern template SimplexMesh<3> read_gmsh_region(const std::filesystem::path&, std::string_view);
extern template void write_gmsh(const std::vector<const SimplexMesh<2>*>&, const std::filesystem::path&);
extern template void write_gmsh(const std::vector<const SimplexMesh<3>*>&, const std::filesystem::path&);

}  // namespace wmbp::mesh
