#pragma once
/// Fields for ParaView: VTK XML unstructured grids (.vtu) of linear simplices (triangles, tetrahedra)
/// with point and cell data, and the ParaView collection (.pvd) that lists them by time.
///
/// Every data array is inline binary: a UInt64 byte count and the values in the machine's byte
/// order (declared in the file), base64-encoded (VTK's `format="binary"`), so doubles round-trip
/// bit for bit; a file is streamed through one fixed buffer (about 0.7 GB/s,
/// tests/io/benchmark_vtu_writer). Points have three coordinates: a 2D grid has z = 0.
///
/// Sample use:
///   io::SimplexGrid grid(2, points, triangles);        // x,y,z per point; 3 vertices per triangle
///   grid.add_point_data("velocity_m_s", 3, velocity);  // a vector: 3 values per point
///   grid.add_cell_data("fluid", 1, fluid);
///   io::write_vtu(grid, folder / "fields/fluid_000003.vtu");
///   io::PvdCollection collection(folder / "fields.pvd");
///   collection.add({{.time_s = t, .part = 0, .file = "fields/fluid_000003.vtu"}});  // rewrites the .pvd
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace wmbp::io {

/// A named array of `components` values per point or per cell, component-minor:
/// values[i * components + c].
struct DataArray {
  std::string name;
  int components = 1;
  std::vector<double> values;
};

/// An unstructured grid of linear simplices of one dimension.
class SimplexGrid {
 public:
  /// `cell_dimension` 2 (triangles) or 3 (tetrahedra); `points` x,y,z per point [m];
  /// `cells` cell_dimension + 1 point indices per cell. std::invalid_argument if they do not fit.
  SimplexGrid(int cell_dimension, std::vector<double> points, std::vector<std::int32_t> cells);

  int cell_dimension() const { return cell_dimension_; }
  std::size_t n_points() const { return points_.size() / 3; }
  std::size_t n_cells() const { return cells_.size() / (cell_dimension_ + 1); }
  std::span<const double> points() const { return points_; }
  std::span<const std::int32_t> cells() const { return cells_; }

  /// Adds a point (cell) array: 1 component for a scalar, 3 for a vector ParaView can warp by.
  /// std::invalid_argument if `values` does not hold `components` values per point (cell).
  void add_point_data(std::string name, int components, std::vector<double> values);
  void add_cell_data(std::string name, int components, std::vector<double> values);
  const std::vector<DataArray>& point_data() const { return point_data_; }
  const std::vector<DataArray>& cell_data() const { return cell_data_; }

 private:
  int cell_dimension_;
  std::vector<double> points_;
  std::vector<std::int32_t> cells_;
  std::vector<DataArray> point_data_;
  std::vector<DataArray> cell_data_;
};

/// Writes `grid` as a .vtu file. Throws std::runtime_error if the file cannot be written.
void write_vtu(const SimplexGrid& grid, const std::filesystem::path& file);

/// One dataset of a collection: a file at a time, as part `part` of that time's multiblock.
struct PvdEntry {
  double time_s = 0.0;
  int part = 0;
  std::string file;  ///< relative to the folder of the .pvd
  std::string name;  ///< the block's name in ParaView (the DataSet's `name`); may be empty
};

/// A ParaView collection that grows while a run goes on. Every add() rewrites the whole .pvd to
/// a temporary file and renames it over the old one, so a run stopped at any point (Ctrl-C, a
/// numerical failure, a crash) leaves a valid collection of the datasets written before.
class PvdCollection {
 public:
  /// The collection `file` with `entries` already in it (a resumed run); nothing is written yet.
  explicit PvdCollection(std::filesystem::path file, std::vector<PvdEntry> entries = {});

  /// Appends the datasets of one time and rewrites the file. Throws std::runtime_error if it cannot.
  void add(std::vector<PvdEntry> entries);
  /// Rewrites the file with the entries so far.
  void write() const;
  const std::vector<PvdEntry>& entries() const { return entries_; }
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
  std::vector<PvdEntry> entries_;
};

}  // namespace wmbp::io
