#pragma once
/// Fields of a pump run for ParaView (`output.fields_every`), of every fidelity: OUTDIR/fields.pvd
/// lists, for every written time level n, two datasets of that time (the PVD's `part` 0 and 1):
///   fields/fluid_NNNNNN.vtu     the background mesh (triangles in (r,z), tetrahedra in 3D) as the
///                               cut's XFEM P1 space sees it
///                               (cut::FluidDomain): one point per dof at its vertex, the active
///                               cells by their dofs, so the point data are the solver's own nodal
///                               values, continuous through the fluid and with one copy per side of a
///                               wall thinner than a cell; the cells without fluid (inside the holder,
///                               ring or membrane) on points of their own carrying zeros. Point data:
///                               velocity_m_s ((u_r, u_z, 0) in 2D), pressure_Pa; cell data: fluid (1 active,
///                               0 no fluid), cut (1 where the interface crosses the cell: the values
///                               there are the fluid's polynomial extended over the whole cell).
///   fields/membrane_NNNNNN.vtu  the membrane's Lagrangian mesh in the reference configuration, its
///                               linear vertices only (a P2 displacement at its vertices): point data
///                               displacement_m ((d_r, d_z, 0) in 2D) for ParaView's "Warp By Vector", cell
///                               data von_mises_Pa at the cell centroids (structure/von_mises.hpp,
///                               the stress behind the blood-damage summary).
/// Coordinates in metres, (r, z, 0) in 2D; times in seconds. The .pvd is rewritten after every level, so
/// an interrupted or failed run leaves a valid collection of what it wrote.
#include "fsi/monolithic_fsi_solver.hpp"
#include "io/vtu_writer.hpp"
#include "pump/pump_history.hpp"

#include <chrono>
#include <filesystem>
#include <span>

namespace wmbp::axisym {

/// The fluid dataset of the current time level of `flow` (see above).
template <int dim, class Coords>
io::SimplexGrid fluid_grid(const physics::CutUnsteadyFlowSolver<dim, Coords>& flow);
/// The membrane dataset of `membrane` at `displacement` (displacement_layout of its dofs) [m].
template <int dim, class Coords>
io::SimplexGrid membrane_grid(const structure::ElasticStructure<dim, Coords>& membrane,
                              const Eigen::VectorXd& displacement);

/// Which time levels a run writes: every `every_steps` from `first_step` on (every_steps > 0).
struct FieldLevels {
  int every_steps = 3;
  int first_step = 0;

  bool includes(int step) const { return step >= first_step && (step - first_step) % every_steps == 0; }
};

class PumpFieldOutput {
 public:
  inline static const std::filesystem::path collection_name = "fields.pvd";

  /// Writes the `levels` of a run into `directory` (every_steps > 0, else std::invalid_argument).
  /// A resumed run passes the samples of the levels so far (`samples[n]` of level n): the levels up
  /// to the last of them already written stay in the collection.
  PumpFieldOutput(const std::filesystem::path& directory, FieldLevels levels,
                  std::span<const pump::PumpSample> samples_so_far = {});

  /// Writes the current time level of `pump` (a scene: AxisymmetricPump, sector3d::SectorPump),
  /// level `step`, if it is one of those to write.
  template <class Scene>
  void write(int step, const Scene& pump) {
    if (!levels_.includes(step)) return;
    const auto start = std::chrono::steady_clock::now();
    write_level(step, pump.time(), fluid_grid(pump.solver().flow()),
                membrane_grid(pump.membrane(), pump.solver().structure_state().displacement), start);
  }

  /// Levels in the collection.
  int levels() const { return int(collection_.entries().size()) / 2; }
  /// Levels written by this object and the wall time they took [s].
  int levels_written() const { return levels_written_; }
  /// The levels it writes.
  const FieldLevels& schedule() const { return levels_; }
  double write_time_s() const { return write_time_s_; }

 private:
  void write_level(int step, double time_s, const io::SimplexGrid& fluid, const io::SimplexGrid& membrane,
                   std::chrono::steady_clock::time_point start);

  std::filesystem::path directory_;
  FieldLevels levels_;
  io::PvdCollection collection_;
  int levels_written_ = 0;
  double write_time_s_ = 0.0;
};

}  // namespace wmbp::axisym
