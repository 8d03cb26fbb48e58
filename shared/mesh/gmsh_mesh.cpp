#include "mesh/gmsh_mesh.hpp"

#include "core/errors.hpp"

#include <fmt/format.h>
#include <gmsh.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <map>
#include <set>

namespace wmbp::mesh {
namespace {

int open_sessions = 0;

/// gmsh element type numbers of the linear simplices: 2-node line, 3-node triangle, 4-node tetrahedron.
constexpr int linear_simplex_type(int simplex_dim) { return simplex_dim == 1 ? 1 : simplex_dim == 2 ? 2 : 4; }

std::string element_type_name(int type) {
  std::string name;
  int element_dim = 0, order = 0, n_nodes = 0, n_primary = 0;
  std::vector<double> local_coordinates;
  gmsh::model::mesh::getElementProperties(type, name, element_dim, order, n_nodes, local_coordinates, n_primary);
  return name;
}

/// Collects the errors gmsh reports while it is alive. gmsh is kept from throwing (AbortOnError 0)
/// because in gmsh 4.8 a thrown error leaves the library "busy" and every later call a no-op.
class ErrorLog {
 public:
  ErrorLog() { gmsh::logger::start(); }
  ~ErrorLog() { gmsh::logger::stop(); }
  ErrorLog(const ErrorLog&) = delete;
  ErrorLog& operator=(const ErrorLog&) = delete;

  /// Throws InputError for `source` with every error message gmsh logged so far.
  void throw_if_errors(const std::string& source) const {
    std::vector<std::string> messages;
    gmsh::logger::get(messages);
    std::string errors;
    for (const auto& message : messages)
      if (message.rfind("Error", 0) == 0) errors += (errors.empty() ? "" : "; ") + message;
    if (!errors.empty()) throw InputError({source, 0}, "", "gmsh: " + errors);
  }
};

/// A .geo text written to a file of its own, because gmsh 4.8 parses .geo only from files.
class TemporaryGeoFile {
 public:
  explicit TemporaryGeoFile(std::string_view text) {
    static std::atomic<int> counter = 0;
    path_ = std::filesystem::temp_directory_path() / fmt::format("wmbp-{}-{}.geo", ::getpid(), counter++);
    std::ofstream(path_) << text << '\n';
  }
  ~TemporaryGeoFile() {
    std::error_code ignored;
    std::filesystem::remove(path_, ignored);
  }
  TemporaryGeoFile(const TemporaryGeoFile&) = delete;
  TemporaryGeoFile& operator=(const TemporaryGeoFile&) = delete;

  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

template <int dim>
void apply_size_controls(const MeshSizeControls<dim>& sizes) {
  gmsh::option::setNumber("Mesh.MeshSizeMin", sizes.min_size);
  gmsh::option::setNumber("Mesh.MeshSizeMax", sizes.max_size > 0.0 ? sizes.max_size : 1e22);
  if (!sizes.size_at) {
    gmsh::model::mesh::removeSizeCallback();
    return;
  }
  gmsh::model::mesh::setSizeCallback([size_at = sizes.size_at](int, int, double x, double y, double z) {
    const double xyz[3] = {x, y, z};
    return size_at(Eigen::Map<const Point<dim>>(xyz));
  });
}

/// Turns gmsh's node tags into compact vertex ids, in the order the cells first use them.
template <int dim>
class VertexNumbering {
 public:
  explicit VertexNumbering(const std::string& source) : source_(source) {
    std::vector<double> parametric;
    gmsh::model::mesh::getNodes(node_tags_, coordinates_, parametric, -1, -1, false, false);
    std::size_t max_tag = 0;
    for (const std::size_t tag : node_tags_) max_tag = std::max(max_tag, tag);
    position_.assign(max_tag + 1, no_position);
    for (std::size_t k = 0; k < node_tags_.size(); ++k) position_[node_tags_[k]] = k;
    vertex_.assign(max_tag + 1, no_index);
  }

  /// Vertex id of a cell node, adding the vertex on first use.
  Index cell_vertex(std::size_t tag, std::vector<Point<dim>>& vertices) {
    if (vertex_.at(tag) != no_index) return vertex_[tag];
    const double* xyz = &coordinates_[3 * position_.at(tag)];
    if (dim == 2 && std::abs(xyz[2]) > 1e-10 * (1.0 + std::abs(xyz[0]) + std::abs(xyz[1])))
      throw InputError({source_, 0}, "", fmt::format("a 2D mesh must lie in the plane z = 0 (node {} has z = {})", tag, xyz[2]));
    vertices.push_back(Eigen::Map<const Point<dim>>(xyz));
    return vertex_[tag] = static_cast<Index>(vertices.size() - 1);
  }

  /// Whether a node is a vertex of some cell read so far.
  bool has_vertex(std::size_t tag) const { return tag < vertex_.size() && vertex_[tag] != no_index; }

  /// Vertex id of a facet node, which must be a node of some cell.
  Index facet_vertex(std::size_t tag) const {
    if (tag >= vertex_.size() || vertex_[tag] == no_index)
      throw InputError({source_, 0}, "", fmt::format("node {} of a tagged facet belongs to no cell", tag));
    return vertex_[tag];
  }

 private:
  static constexpr std::size_t no_position = ~std::size_t(0);
  std::string source_;
  std::vector<std::size_t> node_tags_;
  std::vector<double> coordinates_;
  std::vector<std::size_t> position_;
  std::vector<Index> vertex_;
};

/// Node tags of the linear simplices of dimension `simplex_dim` on one gmsh entity.
std::vector<std::size_t> simplex_nodes(int simplex_dim, int entity, const std::string& source) {
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> element_tags, node_tags;
  gmsh::model::mesh::getElements(types, element_tags, node_tags, simplex_dim, entity);
  std::vector<std::size_t> nodes;
  for (std::size_t k = 0; k < types.size(); ++k) {
    if (types[k] != linear_simplex_type(simplex_dim))
      throw InputError({source, 0}, "",
                       fmt::format("element type '{}' found; only linear triangles and tetrahedra are read",
                                   element_type_name(types[k])));
    nodes.insert(nodes.end(), node_tags[k].begin(), node_tags[k].end());
  }
  return nodes;
}

/// The number of the physical group of dimension `group_dim` called `name`; throws InputError
/// naming the file and the group if there is none.
int physical_group_named(int group_dim, std::string_view name, const std::string& source) {
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, group_dim);
  std::vector<std::string> names;
  for (const auto& [d, group] : groups) {
    std::string group_name;
    gmsh::model::getPhysicalName(d, group, group_name);
    if (group_name == name) return group;
    if (!group_name.empty()) names.push_back(group_name);
  }
  throw InputError({source, 0}, std::string(name),
                   fmt::format("no physical {} named '{}'", group_dim == 1 ? "curve" : group_dim == 2 ? "surface" : "volume", name),
                   names.empty() ? "no named groups in the file" : fmt::format("groups in the file: {}", fmt::join(names, ", ")));
}

/// Reads the cells of every entity of dimension dim, or (only_region != no_tag) only of those in
/// that physical group.
template <int dim>
void read_cells(const std::string& source, VertexNumbering<dim>& numbering, MeshDescription<dim>& description,
                int only_region) {
  gmsh::vectorpair entities;
  gmsh::model::getEntities(entities, dim);
  for (const auto& [entity_dim, entity] : entities) {
    std::vector<int> groups;
    gmsh::model::getPhysicalGroupsForEntity(entity_dim, entity, groups);
    if (groups.size() > 1)
      throw InputError({source, 0}, "", fmt::format("entity {} of dimension {} is in {} physical groups; a cell "
                                                    "region must be unique", entity, dim, groups.size()));
    const int region = groups.empty() ? no_tag : groups.front();
    if (only_region != no_tag && region != only_region) continue;
    const auto nodes = simplex_nodes(dim, entity, source);
    for (std::size_t first = 0; first < nodes.size(); first += dim + 1) {
      CellVertices<dim> cell;
      for (int k = 0; k <= dim; ++k) cell[k] = numbering.cell_vertex(nodes[first + k], description.vertices);
      description.cells.push_back(cell);
      description.cell_regions.push_back(region);
    }
  }
  gmsh::vectorpair regions;
  gmsh::model::getPhysicalGroups(regions, dim);
  for (const auto& [group_dim, group] : regions) {
    if (only_region != no_tag && group != only_region) continue;
    std::string name;
    gmsh::model::getPhysicalName(group_dim, group, name);
    if (!name.empty()) description.region_names.add(name, group);
  }
}

/// Reads the tagged facets. With `cells_subset` (only some regions' cells read), facets off those
/// cells are left out, and so are the names of groups without a facet on them.
template <int dim>
void read_tagged_facets(const std::string& source, const VertexNumbering<dim>& numbering,
                        MeshDescription<dim>& description, bool cells_subset) {
  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, dim - 1);
  for (const auto& [group_dim, group] : groups) {
    std::vector<int> entities;
    gmsh::model::getEntitiesForPhysicalGroup(group_dim, group, entities);
    bool on_cells = false;
    for (const int entity : entities) {
      const auto nodes = simplex_nodes(dim - 1, entity, source);
      for (std::size_t first = 0; first < nodes.size(); first += dim) {
        if (cells_subset && !std::all_of(nodes.begin() + first, nodes.begin() + first + dim,
                                         [&](std::size_t node) { return numbering.has_vertex(node); }))
          continue;
        FacetVertices<dim> facet;
        for (int k = 0; k < dim; ++k) facet[k] = numbering.facet_vertex(nodes[first + k]);
        description.tagged_facets.push_back({facet, group});
        on_cells = true;
      }
    }
    std::string name;
    gmsh::model::getPhysicalName(group_dim, group, name);
    if (!name.empty() && (on_cells || !cells_subset)) description.facet_tag_names.add(name, group);
  }
}

bool has_elements(int element_dim) {
  std::vector<int> types;
  std::vector<std::vector<std::size_t>> element_tags, node_tags;
  gmsh::model::mesh::getElements(types, element_tags, node_tags, element_dim, -1);
  return !types.empty();
}

/// Opens `file` in gmsh, meshes it if asked and it holds no cells, and converts the result: every
/// cell, or those of the physical group named `region`.
template <int dim>
SimplexMesh<dim> load(const std::filesystem::path& file, const std::string& source, bool mesh_if_needed,
                      const MeshSizeControls<dim>& sizes, std::string_view region = {}) {
  GmshSession session;
  const ErrorLog log;
  gmsh::clear();
  apply_size_controls(sizes);
  gmsh::open(file.string());
  log.throw_if_errors(source);
  if (mesh_if_needed && !has_elements(dim)) {
    gmsh::model::mesh::generate(dim);
    log.throw_if_errors(source);
  }
  try {
    const int only_region = region.empty() ? no_tag : physical_group_named(dim, region, source);
    MeshDescription<dim> description;
    VertexNumbering<dim> numbering(source);
    read_cells(source, numbering, description, only_region);
    if (description.cells.empty())
      throw InputError({source, 0}, std::string(region), fmt::format("no {} found", dim == 2 ? "triangles" : "tetrahedra"));
    read_tagged_facets(source, numbering, description, only_region != no_tag);
    return SimplexMesh<dim>(std::move(description));
  } catch (const std::invalid_argument& inconsistent) {
    throw InputError({source, 0}, "", inconsistent.what());
  }
}

void expect_readable(const std::filesystem::path& file) {
  const std::string source = file.string();
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error))
    throw InputError({source, 0}, "", "mesh file not found or not a regular file");
  if (std::ifstream probe(file); !probe) throw InputError({source, 0}, "", "mesh file cannot be read");
}

/// The physical groups of one dimension being written: entities collected per group, the group
/// keyed by its name (or its number when unnamed), numbered by the tag it had unless another name
/// took that number first.
class GroupNumbers {
 public:
  explicit GroupNumbers(int group_dim) : dim_(group_dim) {}

  void add(int entity, int tag, const std::string& name) {
    const std::string key = name.empty() ? fmt::format("#{}", tag) : name;
    auto found = number_of_.find(key);
    if (found == number_of_.end()) {
      int number = tag;
      while (used_.contains(number)) ++number;
      used_.insert(number);
      found = number_of_.emplace(key, number).first;
      name_of_[number] = name;
    }
    entities_[found->second].push_back(entity);
  }

  /// Creates the groups in gmsh.
  void define() const {
    for (const auto& [number, entities] : entities_) {
      gmsh::model::addPhysicalGroup(dim_, entities, number);
      if (!name_of_.at(number).empty()) gmsh::model::setPhysicalName(dim_, number, name_of_.at(number));
    }
  }

 private:
  int dim_;
  std::map<std::string, int> number_of_;
  std::map<int, std::string> name_of_;
  std::set<int> used_;
  std::map<int, std::vector<int>> entities_;
};

/// The segments of 2D curves and of the boundaries of surfaces, from their mesh elements when they
/// are meshed, else from their geometry.
class BoundaryReader {
 public:
  BoundaryReader(std::string source, int curve_segments) : source_(std::move(source)), curve_segments_(curve_segments) {
    std::vector<std::size_t> tags;
    std::vector<double> coordinates, parametric;
    gmsh::model::mesh::getNodes(tags, coordinates, parametric, -1, -1, false, false);
    for (std::size_t k = 0; k < tags.size(); ++k) nodes_[tags[k]] = point(&coordinates[3 * k]);
  }

  std::vector<Segment2> curves(const std::vector<int>& curve_tags) const {
    std::vector<Segment2> segments;
    for (const int curve : curve_tags) {
      const auto nodes = simplex_nodes(1, curve, source_);
      if (!nodes.empty()) {
        for (std::size_t k = 0; k + 1 < nodes.size(); k += 2) segments.push_back({nodes_.at(nodes[k]), nodes_.at(nodes[k + 1])});
        continue;
      }
      // The end points of a curve are the points it shares with its neighbours: taken as they are, so
      // that the curves of a loop join exactly.
      gmsh::vectorpair ends;
      gmsh::model::getBoundary({{1, curve}}, ends, false, false, false);
      std::vector<Point<2>> end_points;
      for (const auto& [d, end] : ends) {
        std::vector<double> xyz;
        gmsh::model::getValue(0, end, {}, xyz);
        end_points.push_back(point(xyz.data()));
      }
      const bool closed = end_points.size() < 2 || (end_points[0] - end_points[1]).norm() == 0.0;
      std::string type;
      gmsh::model::getType(1, curve, type);
      if (type == "Line" && !closed) {
        segments.push_back({end_points[0], end_points[1]});
        continue;
      }
      std::vector<double> lower, upper, parameters;
      gmsh::model::getParametrizationBounds(1, curve, lower, upper);
      for (int k = 0; k <= curve_segments_; ++k) parameters.push_back(lower[0] + (upper[0] - lower[0]) * k / curve_segments_);
      std::vector<double> xyz;
      gmsh::model::getValue(1, curve, parameters, xyz);
      std::vector<Point<2>> samples;
      for (int k = 0; k <= curve_segments_; ++k) samples.push_back(point(&xyz[3 * k]));
      if (closed) {
        samples.back() = samples.front();
      } else {
        const bool forward = (samples.front() - end_points[0]).norm() <= (samples.front() - end_points[1]).norm();
        samples.front() = end_points[forward ? 0 : 1];
        samples.back() = end_points[forward ? 1 : 0];
      }
      for (int k = 0; k < curve_segments_; ++k) segments.push_back({samples[k], samples[k + 1]});
    }
    return segments;
  }

  /// The boundary of the union of the surfaces: the triangle edges used once, or the bounding curves.
  std::vector<Segment2> surfaces_boundary(const std::vector<int>& surface_tags) const {
    std::map<std::pair<std::size_t, std::size_t>, int> edge_uses;
    for (const int surface : surface_tags) {
      const auto nodes = simplex_nodes(2, surface, source_);
      for (std::size_t first = 0; first + 2 < nodes.size(); first += 3)
        for (int k = 0; k < 3; ++k) {
          const std::size_t a = nodes[first + k], b = nodes[first + (k + 1) % 3];
          ++edge_uses[{std::min(a, b), std::max(a, b)}];
        }
    }
    if (!edge_uses.empty()) {
      std::vector<Segment2> segments;
      for (const auto& [edge, uses] : edge_uses)
        if (uses == 1) segments.push_back({nodes_.at(edge.first), nodes_.at(edge.second)});
      return segments;
    }
    gmsh::vectorpair surfaces, bounding;
    for (const int surface : surface_tags) surfaces.emplace_back(2, surface);
    gmsh::model::getBoundary(surfaces, bounding, true, false, false);
    std::vector<int> curve_tags;
    for (const auto& [d, curve] : bounding) curve_tags.push_back(std::abs(curve));
    return curves(curve_tags);
  }

 private:
  Point<2> point(const double* xyz) const {
    if (std::abs(xyz[2]) > 1e-10 * (1.0 + std::abs(xyz[0]) + std::abs(xyz[1])))
      throw InputError({source_, 0}, "", fmt::format("a 2D geometry must lie in the plane z = 0 (a point has z = {})", xyz[2]));
    return {xyz[0], xyz[1]};
  }

  std::string source_;
  int curve_segments_;
  std::map<std::size_t, Point<2>> nodes_;
};

}  // namespace

GmshSession::GmshSession() {
  if (open_sessions++ > 0) return;
  gmsh::initialize(0, nullptr, false);
  gmsh::option::setNumber("General.Terminal", 0);
  gmsh::option::setNumber("General.AbortOnError", 0);
  gmsh::option::setNumber("General.Verbosity", 2);  // errors and warnings reach the log, nothing else
}

GmshSession::~GmshSession() {
  if (--open_sessions == 0) gmsh::finalize();
}

template <int dim>
SimplexMesh<dim> read_gmsh(const std::filesystem::path& file) {
  expect_readable(file);
  return load<dim>(file, file.string(), file.extension() != ".msh", {});
}

template <int dim>
SimplexMesh<dim> read_gmsh_region(const std::filesystem::path& file, std::string_view region) {
  expect_readable(file);
  return load<dim>(file, file.string(), false, {}, region);
}

std::map<std::string, PhysicalBoundary, std::less<>> physical_boundaries(const std::filesystem::path& file,
                                                                         int curve_segments) {
  const std::string source = file.string();
  expect_readable(file);
  GmshSession session;
  const ErrorLog log;
  gmsh::clear();
  gmsh::open(source);
  log.throw_if_errors(source);
  const BoundaryReader reader(source, curve_segments);
  std::map<std::string, PhysicalBoundary, std::less<>> boundaries;
  for (const int group_dim : {1, 2}) {
    gmsh::vectorpair groups;
    gmsh::model::getPhysicalGroups(groups, group_dim);
    for (const auto& [d, group] : groups) {
      std::string name;
      gmsh::model::getPhysicalName(d, group, name);
      if (name.empty()) continue;
      std::vector<int> entities;
      gmsh::model::getEntitiesForPhysicalGroup(d, group, entities);
      PhysicalBoundary& boundary = boundaries[name];
      boundary.dimension = d;
      boundary.segments = d == 1 ? reader.curves(entities) : reader.surfaces_boundary(entities);
    }
  }
  return boundaries;
}

template <int dim>
SimplexMesh<dim> mesh_from_geo(std::string_view geo_text, const MeshSizeControls<dim>& sizes) {
  const TemporaryGeoFile file(geo_text);
  return load<dim>(file.path(), "<geo text>", true, sizes);
}

template <int dim>
void write_gmsh(const SimplexMesh<dim>& mesh, const std::filesystem::path& file) {
  write_gmsh<dim>(std::vector<const SimplexMesh<dim>*>{&mesh}, file);
}

template <int dim>
void write_gmsh(const std::vector<const SimplexMesh<dim>*>& meshes, const std::filesystem::path& file) {
  const std::string source = file.string();
  GmshSession session;
  const ErrorLog log;
  gmsh::clear();
  gmsh::model::add("wmbp");
  // Each mesh's nodes live on its first cell entity; cells go to one entity per region, tagged facets
  // to one entity per tag, each entity in the physical group of its tag so that read_gmsh finds them.
  GroupNumbers regions(dim), facet_tags(dim - 1);
  std::size_t next_node = 1, next_element = 1;
  int next_cell_entity = 1, next_facet_entity = 1;
  const auto add_elements = [&](int entity_dim, int entity, const std::vector<std::size_t>& nodes) {
    const std::size_t n = nodes.size() / static_cast<std::size_t>(entity_dim + 1);
    std::vector<std::size_t> element_tags(n);
    for (std::size_t& tag : element_tags) tag = next_element++;
    gmsh::model::mesh::addElementsByType(entity, linear_simplex_type(entity_dim), element_tags, nodes);
  };
  for (const SimplexMesh<dim>* mesh : meshes) {
    const std::size_t first_node = next_node;
    std::vector<std::size_t> node_tags(mesh->n_vertices());
    std::vector<double> coordinates(3 * mesh->n_vertices(), 0.0);
    for (Index v = 0; v < mesh->n_vertices(); ++v) {
      node_tags[v] = next_node++;
      for (int i = 0; i < dim; ++i) coordinates[3 * v + i] = mesh->vertex(v)[i];
    }
    const auto node = [first_node](Index v) { return first_node + static_cast<std::size_t>(v); };
    std::map<int, std::vector<std::size_t>> cells_by_region;
    for (Index c = 0; c < mesh->n_cells(); ++c)
      for (const Index v : mesh->cell(c)) cells_by_region[mesh->cell_region(c)].push_back(node(v));
    std::map<int, std::vector<std::size_t>> facets_by_tag;
    for (Index f = 0; f < mesh->n_facets(); ++f)
      if (mesh->facet_tag(f) != no_tag)
        for (const Index v : mesh->facet(f).vertices) facets_by_tag[mesh->facet_tag(f)].push_back(node(v));

    bool nodes_added = false;
    for (const auto& [region, nodes] : cells_by_region) {
      const int entity = next_cell_entity++;
      gmsh::model::addDiscreteEntity(dim, entity);
      if (!nodes_added) gmsh::model::mesh::addNodes(dim, entity, node_tags, coordinates);
      nodes_added = true;
      add_elements(dim, entity, nodes);
      if (region != no_tag) regions.add(entity, region, mesh->region_names().name(region));
    }
    for (const auto& [tag, nodes] : facets_by_tag) {
      const int entity = next_facet_entity++;
      gmsh::model::addDiscreteEntity(dim - 1, entity);
      add_elements(dim - 1, entity, nodes);
      facet_tags.add(entity, tag, mesh->facet_tag_names().name(tag));
    }
  }
  regions.define();
  facet_tags.define();
  gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
  gmsh::option::setNumber("Mesh.Binary", 0);
  gmsh::option::setNumber("Mesh.SaveAll", 1);  // cells without a region are written too
  gmsh::write(source);
  log.throw_if_errors(source);
  if (!std::filesystem::is_regular_file(file)) throw InputError({source, 0}, "", "the mesh file could not be written");
}

template SimplexMesh<2> read_gmsh(const std::filesystem::path&);
template SimplexMesh<3> read_gmsh(const std::filesystem::path&);
template SimplexMesh<2> mesh_from_geo(std::string_view, const MeshSizeControls<2>&);
template SimplexMesh<3> mesh_from_geo(std::string_view, const MeshSizeControls<3>&);
template void write_gmsh(const SimplexMesh<2>&, const std::filesystem::path&);
template void write_gmsh(const SimplexMesh<3>&, const std::filesystem::path&);
template SimplexMesh<2> read_gmsh_region(const std::filesystem::path&, std::string_view);
template SimplexMesh<3> read_gmsh_region(const std::filesystem::path&, std::string_view);
template void write_gmsh(const std::vector<const SimplexMesh<2>*>&, const std::filesystem::path&);
template void write_gmsh(const std::vector<const SimplexMesh<3>*>&, const std::filesystem::path&);

}  // namespace wmbp::mesh
