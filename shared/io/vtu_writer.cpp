#include "io/vtu_writer.hpp"

#include <array>
#include <bit>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <utility>

#include <fmt/format.h>

namespace wmbp::io {
namespace {

// VTK cell types of the linear simplices (vtkCellType.h).
constexpr std::uint8_t vtk_triangle = 5;
constexpr std::uint8_t vtk_tetrahedron = 10;

constexpr const char* byte_order = std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian";

/// Names and file names go into XML attributes unescaped: reject what would need escaping.
void require_attribute_text(const std::string& text, const char* what) {
  if (text.find_first_of("<>&\"") != std::string::npos)
    throw std::invalid_argument(fmt::format("{} '{}' must not contain <, >, & or \"", what, text));
}

void require_attribute_text(const PvdEntry& entry) {
  require_attribute_text(entry.file, "collection file");
  require_attribute_text(entry.name, "collection block name");
}

/// A .vtu being written: text, and binary arrays in VTK's inline encoding (base64 of the UInt64
/// byte count followed by the raw bytes, in one base64 stream: the uncompressed layout
/// vtkXMLDataParser reads). Everything goes through one fixed buffer straight to the file: on a
/// virtual machine the page faults of building a whole file in fresh memory cost more than
/// the encoding.
class VtuFile {
 public:
  explicit VtuFile(const std::filesystem::path& file) : name_(file.string()), file_(std::fopen(file.c_str(), "wb")) {
    if (!file_) throw std::runtime_error("cannot write " + name_);
  }
  ~VtuFile() {
    if (file_) std::fclose(file_);
  }
  VtuFile(const VtuFile&) = delete;
  VtuFile& operator=(const VtuFile&) = delete;

  template <class... Args>
  void text(fmt::format_string<Args...> format, Args&&... args) {
    fmt::memory_buffer formatted;
    fmt::format_to(std::back_inserter(formatted), format, std::forward<Args>(args)...);
    if (used_ + formatted.size() > buffer_.size()) flush();
    if (formatted.size() > buffer_.size()) {
      failed_ |= std::fwrite(formatted.data(), 1, formatted.size(), file_) != formatted.size();
      return;
    }
    std::memcpy(buffer_.data() + used_, formatted.data(), formatted.size());
    used_ += formatted.size();
  }

  template <class T>
  void binary(std::span<const T> values) {
    const std::uint64_t n_bytes = values.size_bytes();
    encode(std::as_bytes(std::span(&n_bytes, 1)));
    encode(std::as_bytes(values));
    finish_base64();
  }

  /// Flushes and closes; std::runtime_error if anything failed.
  void close() {
    flush();
    const bool closed = std::fclose(std::exchange(file_, nullptr)) == 0;
    if (!closed || failed_) throw std::runtime_error("writing " + name_ + " failed (disk full?)");
  }

 private:
  static constexpr char alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

  void flush() {
    failed_ |= std::fwrite(buffer_.data(), 1, used_, file_) != used_;
    used_ = 0;
  }

  /// Four characters of three bytes, with '=' for the bytes beyond `count`.
  void put_group(const unsigned char* bytes, std::size_t count) {
    if (used_ + 4 > buffer_.size()) flush();
    const std::uint32_t group = std::uint32_t(bytes[0]) << 16 | (count > 1 ? std::uint32_t(bytes[1]) << 8 : 0) |
                                (count > 2 ? bytes[2] : 0);
    char* out = buffer_.data() + used_;
    out[0] = alphabet[group >> 18];
    out[1] = alphabet[(group >> 12) & 63];
    out[2] = count > 1 ? alphabet[(group >> 6) & 63] : '=';
    out[3] = count > 2 ? alphabet[group & 63] : '=';
    used_ += 4;
  }

  /// Appends bytes to the base64 stream; up to two wait in carry_ for the next call.
  void encode(std::span<const std::byte> data) {
    auto bytes = reinterpret_cast<const unsigned char*>(data.data());
    std::size_t size = data.size();
    while (carried_ > 0 && carried_ < 3 && size > 0) {
      carry_[carried_++] = *bytes++;
      --size;
    }
    if (carried_ == 3) {
      put_group(carry_.data(), 3);
      carried_ = 0;
    }
    while (size >= 3) {
      // As many whole groups as the buffer holds, in one tight loop.
      if (buffer_.size() - used_ < 4) flush();
      const std::size_t groups = std::min(size / 3, (buffer_.size() - used_) / 4);
      char* out = buffer_.data() + used_;
      for (std::size_t g = 0; g < groups; ++g, bytes += 3, out += 4) {
        const std::uint32_t group = std::uint32_t(bytes[0]) << 16 | std::uint32_t(bytes[1]) << 8 | bytes[2];
        out[0] = alphabet[group >> 18];
        out[1] = alphabet[(group >> 12) & 63];
        out[2] = alphabet[(group >> 6) & 63];
        out[3] = alphabet[group & 63];
      }
      used_ += 4 * groups;
      size -= 3 * groups;
    }
    for (; size > 0; --size) carry_[carried_++] = *bytes++;
  }

  /// Ends the base64 stream of an array: the bytes left over, padded.
  void finish_base64() {
    if (carried_ > 0) put_group(carry_.data(), carried_);
    carried_ = 0;
  }

  std::string name_;
  std::FILE* file_;
  std::array<char, 1 << 16> buffer_;
  std::size_t used_ = 0;
  std::array<unsigned char, 3> carry_{};
  std::size_t carried_ = 0;
  bool failed_ = false;
};

template <class T>
void data_array(VtuFile& out, const char* type, const std::string& name, int components, std::span<const T> values) {
  out.text(R"(        <DataArray type="{}" Name="{}" NumberOfComponents="{}" format="binary">)" "\n          ", type,
           name, components);
  out.binary(values);
  out.text("\n        </DataArray>\n");
}

void data_section(VtuFile& out, const char* section, const std::vector<DataArray>& arrays) {
  out.text("      <{}>\n", section);
  for (const auto& array : arrays)
    data_array(out, "Float64", array.name, array.components, std::span<const double>(array.values));
  out.text("      </{}>\n", section);
}

void check_array(const std::string& name, int components, std::size_t values, std::size_t entities, const char* per) {
  require_attribute_text(name, "data array name");
  if (components < 1 || values != std::size_t(components) * entities)
    throw std::invalid_argument(fmt::format("data array '{}' has {} values for {} components per {} and {} {}s", name,
                                            values, components, per, entities, per));
}

/// Writes `text` to `file` in one go; std::runtime_error if it cannot.
void write_file(const std::filesystem::path& file, std::span<const char> text) {
  std::FILE* out = std::fopen(file.c_str(), "wb");
  if (!out) throw std::runtime_error("cannot write " + file.string());
  const bool written = std::fwrite(text.data(), 1, text.size(), out) == text.size();
  if (std::fclose(out) != 0 || !written) throw std::runtime_error("writing " + file.string() + " failed (disk full?)");
}

}  // namespace

SimplexGrid::SimplexGrid(int cell_dimension, std::vector<double> points, std::vector<std::int32_t> cells)
    : cell_dimension_(cell_dimension), points_(std::move(points)), cells_(std::move(cells)) {
  if (cell_dimension_ != 2 && cell_dimension_ != 3)
    throw std::invalid_argument(
        fmt::format("simplices of dimension {}: only triangles (2) and tetrahedra (3)", cell_dimension_));
  if (points_.size() % 3 != 0) throw std::invalid_argument("points need three coordinates each");
  if (cells_.size() % (cell_dimension_ + 1) != 0)
    throw std::invalid_argument(fmt::format("cells need {} point indices each", cell_dimension_ + 1));
  for (const std::int32_t p : cells_)
    if (p < 0 || std::size_t(p) >= n_points())
      throw std::invalid_argument(fmt::format("cell point {} is not one of the {} points", p, n_points()));
}

void SimplexGrid::add_point_data(std::string name, int components, std::vector<double> values) {
  check_array(name, components, values.size(), n_points(), "point");
  point_data_.push_back({std::move(name), components, std::move(values)});
}

void SimplexGrid::add_cell_data(std::string name, int components, std::vector<double> values) {
  check_array(name, components, values.size(), n_cells(), "cell");
  cell_data_.push_back({std::move(name), components, std::move(values)});
}

void write_vtu(const SimplexGrid& grid, const std::filesystem::path& file) {
  const std::size_t vertices_per_cell = grid.cell_dimension() + 1;
  std::vector<std::int32_t> offsets(grid.n_cells());
  for (std::size_t c = 0; c < offsets.size(); ++c) offsets[c] = std::int32_t((c + 1) * vertices_per_cell);
  const std::vector<std::uint8_t> types(grid.n_cells(), grid.cell_dimension() == 2 ? vtk_triangle : vtk_tetrahedron);

  VtuFile out(file);
  out.text("<?xml version=\"1.0\"?>\n"
           R"(<VTKFile type="UnstructuredGrid" version="1.0" byte_order="{}" header_type="UInt64">)" "\n"
           "  <UnstructuredGrid>\n"
           R"(    <Piece NumberOfPoints="{}" NumberOfCells="{}">)" "\n",
           byte_order, grid.n_points(), grid.n_cells());
  data_section(out, "PointData", grid.point_data());
  data_section(out, "CellData", grid.cell_data());
  out.text("      <Points>\n");
  data_array(out, "Float64", "Points", 3, grid.points());
  out.text("      </Points>\n      <Cells>\n");
  data_array(out, "Int32", "connectivity", 1, grid.cells());
  data_array(out, "Int32", "offsets", 1, std::span<const std::int32_t>(offsets));
  data_array(out, "UInt8", "types", 1, std::span<const std::uint8_t>(types));
  out.text("      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n");
  out.close();
}

PvdCollection::PvdCollection(std::filesystem::path file, std::vector<PvdEntry> entries)
    : file_(std::move(file)), entries_(std::move(entries)) {
  for (const auto& entry : entries_) require_attribute_text(entry);
}

void PvdCollection::add(std::vector<PvdEntry> entries) {
  for (auto& entry : entries) {
    require_attribute_text(entry);
    entries_.push_back(std::move(entry));
  }
  write();
}

void PvdCollection::write() const {
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out),
                 "<?xml version=\"1.0\"?>\n"
                 R"(<VTKFile type="Collection" version="0.1" byte_order="{}">)" "\n  <Collection>\n",
                 byte_order);
  // 17 significant digits: the double of a level's time exactly.
  for (const auto& entry : entries_)
    fmt::format_to(std::back_inserter(out), R"(    <DataSet timestep="{:.17g}" group="" part="{}" file="{}"{}/>)" "\n",
                   entry.time_s, entry.part, entry.file,
                   entry.name.empty() ? std::string() : fmt::format(R"( name="{}")", entry.name));
  out.append(std::string_view("  </Collection>\n</VTKFile>\n"));
  // A reader never sees a half-written collection: rename() replaces the old file atomically.
  std::filesystem::path temporary = file_;
  temporary += ".tmp";
  write_file(temporary, std::span<const char>(out.data(), out.size()));
  std::error_code error;
  std::filesystem::rename(temporary, file_, error);
  if (error) throw std::runtime_error(fmt::format("cannot replace {}: {}", file_.string(), error.message()));
}

}  // namespace wmbp::io
