#include "axisym/pump_fields.hpp"

#include <fmt/format.h>

#include <chrono>
#include <stdexcept>
#include <unordered_map>

namespace wmbp::axisym {
namespace {

constexpr int fluid_part = 0, membrane_part = 1;
constexpr const char* part_names[] = {"fluid", "membrane"};

/// fields/fluid_000042.vtu: relative to the collection's folder.
std::string level_file(int part, int step) { return fmt::format("fields/{}_{:06d}.vtu", part_names[part], step); }

void append_point(std::vector<double>& points, const Point<2>& x) { points.insert(points.end(), {x[0], x[1], 0.0}); }

/// (a, b, 0) per point: a 2D vector as the 3-component vector ParaView's filters take.
std::vector<double> planar_vectors(const Eigen::VectorXd& a, const Eigen::VectorXd& b, std::size_t n_points) {
  std::vector<double> vectors(3 * n_points, 0.0);
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    vectors[3 * i] = a[i];
    vectors[3 * i + 1] = b[i];
  }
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

io::SimplexGrid fluid_grid(const physics::CutUnsteadyFlowSolver<2, fem::Axisymmetric>& flow) {
  const cut::FluidDomain<2>& domain = flow.domain();
  const mesh::SimplexMesh<2>& background = domain.mesh();
  std::vector<double> points;
  points.reserve(3 * std::size_t(domain.n_dofs()));
  for (mesh::Index dof = 0; dof < domain.n_dofs(); ++dof) append_point(points, domain.dof_point(dof));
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
      if (added) append_point(points, background.vertex(v));
      cells.push_back(entry->second);
    }
    fluid.push_back(0.0);
    cut.push_back(0.0);
  }
  const std::size_t n_points = points.size() / 3;
  io::SimplexGrid grid(2, std::move(points), std::move(cells));
  grid.add_point_data("velocity_m_s", 3, planar_vectors(flow.component(0), flow.component(1), n_points));
  std::vector<double> pressure(n_points, 0.0);
  const Eigen::VectorXd p = flow.component(2);
  std::copy(p.begin(), p.end(), pressure.begin());
  grid.add_point_data("pressure_Pa", 1, std::move(pressure));
  grid.add_cell_data("fluid", 1, std::move(fluid));
  grid.add_cell_data("cut", 1, std::move(cut));
  return grid;
}

io::SimplexGrid membrane_grid(const structure::ElasticStructure<2, fem::Axisymmetric>& membrane,
                              const Eigen::VectorXd& displacement) {
  const mesh::SimplexMesh<2>& mesh = membrane.dofs().mesh();
  std::vector<double> points;
  points.reserve(3 * std::size_t(mesh.n_vertices()));
  for (const Point<2>& x : mesh.vertices()) append_point(points, x);
  std::vector<std::int32_t> cells;
  cells.reserve(3 * std::size_t(mesh.n_cells()));
  for (const auto& cell : mesh.cells()) cells.insert(cells.end(), cell.begin(), cell.end());
  io::SimplexGrid grid(2, std::move(points), std::move(cells));
  // The scalar dof of vertex v is v (fem::DofMap), so the vertex values are the first
  // n_vertices entries of each component block.
  const fem::BlockLayout layout = structure::displacement_layout(membrane.dofs());
  const mesh::Index n = mesh.n_vertices();
  grid.add_point_data("displacement_m", 3,
                      planar_vectors(displacement.segment(layout.global(0, 0), n),
                                     displacement.segment(layout.global(1, 0), n), std::size_t(n)));
  grid.add_cell_data("von_mises_Pa", 1, membrane.cell_von_mises(displacement));
  return grid;
}

PumpFieldOutput::PumpFieldOutput(const std::filesystem::path& directory, FieldLevels levels,
                                 std::span<const pump::PumpSample> samples_so_far)
    : directory_(directory),
      levels_(levels),
      collection_(directory / collection_name, written_levels(directory, levels, samples_so_far)) {
  std::filesystem::create_directories(directory_ / "fields");
  collection_.write();
}

void PumpFieldOutput::write(int step, const AxisymmetricPump& pump) {
  if (!levels_.includes(step)) return;
  const auto start = std::chrono::steady_clock::now();
  const double time = pump.time();
  io::write_vtu(fluid_grid(pump.solver().flow()), directory_ / level_file(fluid_part, step));
  io::write_vtu(membrane_grid(pump.membrane(), pump.solver().structure_state().displacement),
                directory_ / level_file(membrane_part, step));
  // The collection names a level only once both its files are complete.
  collection_.add({{time, fluid_part, level_file(fluid_part, step), part_names[fluid_part]},
                   {time, membrane_part, level_file(membrane_part, step), part_names[membrane_part]}});
  ++levels_written_;
  write_time_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace wmbp::axisym
