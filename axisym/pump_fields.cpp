#include "axisym/pump_fields.hpp"

#include <fmt/format.h>

#include <array>
#include <chrono>
#include <stdexcept>
#include <unordered_map>

namespace wmbp::axisym {
namespace {

constexpr int fluid_part = 0, membrane_part = 1;
constexpr const char* part_names[] = {"fluid", "membrane"};

/// fields/fluid_000042.vtu: relative to the collection's folder.
std::string level_file(int part, int step) { return fmt::format("fields/{}_{:06d}.vtu", part_names[part], step); }

/// x, y and z (0 in 2D) of a point.
template <int dim>
void append_point(std::vector<double>& points, const Point<dim>& x) {
  for (int i = 0; i < 3; ++i) points.push_back(i < dim ? x[i] : 0.0);
}

/// The components' values as the 3-component vectors ParaView's filters take ((a, b, 0) in 2D), on
/// the first points; zeros on the others.
std::vector<double> point_vectors(std::span<const Eigen::VectorXd> components, std::size_t n_points) {
  std::vector<double> vectors(3 * n_points, 0.0);
  for (std::size_t c = 0; c < components.size(); ++c)
    for (Eigen::Index i = 0; i < components[c].size(); ++i) vectors[3 * i + c] = components[c][i];
  return vectors;
}

/// The entries of the levels up to the last of `samples` whose files exist: those a run resumed
/// from its checkpoint wrote before (it writes its later ones again).
std::vector<io::PvdEntry> written_levels(const std::filesystem::path& directory, const FieldLevels& levels,
                                         std::span<const pump::PumpSample> samples) {
  if (levels.every_steps <= 0)
    throw std::invalid_argument(fmt::format("fields every {} steps: must be > 0", levels.every_steps));
  std::vector<io::PvdEntry> written;
  for (std::size_t n = 0; n < samples.size(); ++n)
    if (levels.includes(int(n)))
      for (const int part : {fluid_part, membrane_part})
        if (std::filesystem::exists(directory / level_file(part, int(n))))
          written.push_back({samples[n].time_s, part, level_file(part, int(n)), part_names[part]});
  return written;
}

}  // namespace

template <int dim, class Coords>
io::SimplexGrid fluid_grid(const physics::CutUnsteadyFlowSolver<dim, Coords>& flow) {
  const cut::FluidDomain<dim>& domain = flow.domain();
  const mesh::SimplexMesh<dim>& background = domain.mesh();
  std::vector<double> points;
  points.reserve(3 * std::size_t(domain.n_dofs()));
  for (mesh::Index dof = 0; dof < domain.n_dofs(); ++dof) append_point<dim>(points, domain.dof_point(dof));
  std::vector<std::int32_t> cells;
  std::vector<double> fluid, cut;
  for (cut::ActiveIndex a = 0; a < domain.n_active(); ++a) {
    for (const mesh::Index dof : domain.cell_dofs(a)) cells.push_back(dof);
    fluid.push_back(1.0);
    cut.push_back(domain.is_whole_cell(a) ? 0.0 : 1.0);
  }
  // A cell without fluid shows zeros: a hidden vertex dof is held at zero (CutFlowSpace) and
  // serves as is; a vertex whose dof a cut neighbour uses gets a point of its own.
  std::unordered_map<mesh::Index, std::int32_t> zero_point;
  for (mesh::Index c = 0; c < background.n_cells(); ++c) {
    if (domain.component_count(c) > 0) continue;
    for (const mesh::Index v : background.cell(c)) {
      if (domain.is_hidden(v)) {
        cells.push_back(v);
        continue;
      }
      const auto [entry, added] = zero_point.try_emplace(v, std::int32_t(points.size() / 3));
      if (added) append_point<dim>(points, background.vertex(v));
      cells.push_back(entry->second);
    }
    fluid.push_back(0.0);
    cut.push_back(0.0);
  }
  const std::size_t n_points = points.size() / 3;
  io::SimplexGrid grid(dim, std::move(points), std::move(cells));
  std::array<Eigen::VectorXd, dim> velocity;
  for (int c = 0; c < dim; ++c) velocity[c] = flow.component(c);
  grid.add_point_data("velocity_m_s", 3, point_vectors(velocity, n_points));
  std::vector<double> pressure(n_points, 0.0);
  const Eigen::VectorXd p = flow.component(dim);
  std::copy(p.begin(), p.end(), pressure.begin());
  grid.add_point_data("pressure_Pa", 1, std::move(pressure));
  grid.add_cell_data("fluid", 1, std::move(fluid));
  grid.add_cell_data("cut", 1, std::move(cut));
  return grid;
}

template <int dim, class Coords>
io::SimplexGrid membrane_grid(const structure::ElasticStructure<dim, Coords>& membrane,
                              const Eigen::VectorXd& displacement) {
  const mesh::SimplexMesh<dim>& mesh = membrane.dofs().mesh();
  std::vector<double> points;
  points.reserve(3 * std::size_t(mesh.n_vertices()));
  for (const Point<dim>& x : mesh.vertices()) append_point<dim>(points, x);
  std::vector<std::int32_t> cells;
  cells.reserve((dim + 1) * std::size_t(mesh.n_cells()));
  for (const auto& cell : mesh.cells()) cells.insert(cells.end(), cell.begin(), cell.end());
  io::SimplexGrid grid(dim, std::move(points), std::move(cells));
  // The scalar dof of vertex v is v (fem::DofMap), so the vertex values are the first
  // n_vertices entries of each component block.
  const fem::BlockLayout layout = structure::displacement_layout(membrane.dofs());
  const mesh::Index n = mesh.n_vertices();
  std::array<Eigen::VectorXd, dim> vertex_displacement;
  for (int c = 0; c < dim; ++c) vertex_displacement[c] = displacement.segment(layout.global(c, 0), n);
  grid.add_point_data("displacement_m", 3, point_vectors(vertex_displacement, std::size_t(n)));
  grid.add_cell_data("von_mises_Pa", 1, membrane.cell_von_mises(displacement));
  return grid;
}

template io::SimplexGrid fluid_grid(const physics::CutUnsteadyFlowSolver<2, fem::Axisymmetric>&);
template io::SimplexGrid fluid_grid(const physics::CutUnsteadyFlowSolver<3, fem::Cartesian<3>>&);
template io::SimplexGrid membrane_grid(const structure::ElasticStructure<2, fem::Axisymmetric>&, const Eigen::VectorXd&);
template io::SimplexGrid membrane_grid(const structure::ElasticStructure<3, fem::Cartesian<3>>&, const Eigen::VectorXd&);

PumpFieldOutput::PumpFieldOutput(const std::filesystem::path& directory, FieldLevels levels,
                                 std::span<const pump::PumpSample> samples_so_far)
    : directory_(directory),
      levels_(levels),
      collection_(directory / collection_name, written_levels(directory, levels, samples_so_far)) {
  std::filesystem::create_directories(directory_ / "fields");
  collection_.write();
}

void PumpFieldOutput::write_level(int step, double time, const io::SimplexGrid& fluid, const io::SimplexGrid& membrane,
                                  std::chrono::steady_clock::time_point start) {
  io::write_vtu(fluid, directory_ / level_file(fluid_part, step));
  io::write_vtu(membrane, directory_ / level_file(membrane_part, step));
  // The collection names a level only once both its files are complete.
  collection_.add({{time, fluid_part, level_file(fluid_part, step), part_names[fluid_part]},
                   {time, membrane_part, level_file(membrane_part, step), part_names[membrane_part]}});
  ++levels_written_;
  write_time_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace wmbp::axisym
