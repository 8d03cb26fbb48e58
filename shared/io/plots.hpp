#pragma once
/// Line plots of CSV columns drawn by gnuplot (Debian package gnuplot-nox) into SVG files. The
/// gnuplot script is kept next to the figures so an engineer can restyle them.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace wmbp::io {

/// How a series is drawn: computed curves as lines, measured data as markers.
enum class PlotStyle { lines, points, lines_and_points };

/// One curve: column `y` against column `x` of a CSV file with a header row.
struct PlotSeries {
  std::filesystem::path data;
  std::string x;
  std::string y;
  std::string label;
  PlotStyle style = PlotStyle::lines;
  /// Column of ± errors of x, drawn as horizontal error bars (a mean and its standard error);
  /// empty: none.
  std::string x_error;
};

struct Plot {
  std::string file_stem;  ///< output is <file_stem>.svg
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<PlotSeries> series;
};

/// Renders all plots with one gnuplot process into `directory`. Returns an explanation when the
/// figures could not be drawn (gnuplot missing or failing); the run itself goes on without them.
std::optional<std::string> render_plots(const std::vector<Plot>& plots, const std::filesystem::path& directory);

}  // namespace wmbp::io
