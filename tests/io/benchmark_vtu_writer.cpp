// Speed of io::write_vtu on triangle grids of the pump's fluid dataset kind (a 3-vector and a scalar
// per point, two scalars per cell), from the default pump mesh (~4k cells) to 1M cells: wall time
// per file and throughput. Prints figures, asserts nothing (ctest label `benchmark`).
#include "io/vtu_writer.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <filesystem>

namespace {

/// An n x n square of 2 n^2 triangles with smooth point and cell data.
wmbp::io::SimplexGrid square_grid(int n) {
  std::vector<double> points;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) points.insert(points.end(), {double(i) / n, double(j) / n, 0.0});
  std::vector<std::int32_t> cells;
  const auto at = [n](int i, int j) { return std::int32_t(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      cells.insert(cells.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j), at(i + 1, j + 1), at(i, j + 1)});
  const std::size_t n_points = points.size() / 3, n_cells = cells.size() / 3;
  std::vector<double> vector(3 * n_points), scalar(n_points);
  for (std::size_t p = 0; p < n_points; ++p) {
    vector[3 * p] = std::sin(points[3 * p]);
    vector[3 * p + 1] = std::cos(points[3 * p + 1]);
    scalar[p] = points[3 * p] * points[3 * p + 1];
  }
  wmbp::io::SimplexGrid grid(2, std::move(points), std::move(cells));
  grid.add_point_data("velocity_m_s", 3, std::move(vector));
  grid.add_point_data("pressure_Pa", 1, std::move(scalar));
  grid.add_cell_data("fluid", 1, std::vector<double>(n_cells, 1.0));
  grid.add_cell_data("cut", 1, std::vector<double>(n_cells, 0.0));
  return grid;
}

}  // namespace

int main() {
  const auto file = std::filesystem::temp_directory_path() / "wmbp-benchmark.vtu";
  fmt::print("{:>10} {:>10} {:>12} {:>10} {:>10}\n", "cells", "points", "file [MB]", "ms/file", "MB/s");
  for (const int n : {45, 141, 447, 707}) {
    const auto grid = square_grid(n);
    const int repeats = n < 200 ? 20 : 3;
    const auto start = std::chrono::steady_clock::now();
    for (int r = 0; r < repeats; ++r) wmbp::io::write_vtu(grid, file);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() / repeats;
    const double megabytes = std::filesystem::file_size(file) / 1e6;
    fmt::print("{:>10} {:>10} {:>12.2f} {:>10.2f} {:>10.0f}\n", grid.n_cells(), grid.n_points(), megabytes,
               1e3 * seconds, megabytes / seconds);
  }
  std::filesystem::remove(file);
}
