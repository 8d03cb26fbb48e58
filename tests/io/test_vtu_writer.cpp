// The ParaView output of io/vtu_writer.hpp, read back by a minimal VTK XML reader written here
// (attributes, base64 with its UInt64 byte-count header):
//   - counts, cell types and offsets of triangles and tetrahedra as VTK defines them;
//   - point and cell data come back bit for bit (binary doubles), e.g. 1/3 and 0.1, also arrays
//     much larger than the writer's buffer;
//   - the base64 of known bytes equals the standard encoding (RFC 4648, checked with Python's
//     base64.b64encode), so any VTK reader decodes it;
//   - the .pvd lists the datasets in order with exact times and is complete after every add().
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "io/vtu_writer.hpp"

namespace wmbp::io {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The value of attribute `name` in the XML start tag `tag`.
std::string attribute(const std::string& tag, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const auto start = tag.find(key);
  if (start == std::string::npos) return {};
  const auto begin = start + key.size();
  return tag.substr(begin, tag.find('"', begin) - begin);
}

std::vector<unsigned char> base64_decoded(const std::string& text) {
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<unsigned char> bytes;
  std::uint32_t group = 0;
  int bits = 0;
  for (const char c : text) {
    const auto value = alphabet.find(c);
    if (value == std::string::npos) continue;  // whitespace and '=' padding
    group = group << 6 | std::uint32_t(value);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      bytes.push_back((group >> bits) & 0xff);
    }
  }
  return bytes;
}

struct ReadArray {
  std::string type, name;
  int components = 1;
  std::vector<unsigned char> bytes;  ///< after the header, whose count must match them

  template <class T>
  std::vector<T> values() const {
    std::vector<T> out(bytes.size() / sizeof(T));
    std::memcpy(out.data(), bytes.data(), bytes.size());
    return out;
  }
};

struct ReadGrid {
  std::string piece_tag;
  std::map<std::string, ReadArray> arrays;  ///< by name: point and cell data, Points, connectivity, offsets, types
};

ReadGrid read_vtu(const fs::path& file) {
  const std::string xml = slurp(file);
  ReadGrid grid;
  const auto piece = xml.find("<Piece ");
  grid.piece_tag = xml.substr(piece, xml.find('>', piece) - piece);
  for (auto at = xml.find("<DataArray "); at != std::string::npos; at = xml.find("<DataArray ", at + 1)) {
    const auto tag_end = xml.find('>', at), close = xml.find("</DataArray>", tag_end);
    const std::string tag = xml.substr(at, tag_end - at);
    ReadArray array{attribute(tag, "type"), attribute(tag, "Name"), std::stoi(attribute(tag, "NumberOfComponents"))};
    EXPECT_EQ(attribute(tag, "format"), "binary");
    const auto raw = base64_decoded(xml.substr(tag_end + 1, close - tag_end - 1));
    std::uint64_t n_bytes = 0;
    std::memcpy(&n_bytes, raw.data(), sizeof n_bytes);
    EXPECT_EQ(n_bytes, raw.size() - sizeof n_bytes) << array.name;
    array.bytes.assign(raw.begin() + sizeof n_bytes, raw.end());
    grid.arrays[array.name] = array;
  }
  return grid;
}

fs::path scratch(const std::string& name) {
  const fs::path folder = fs::path(::testing::TempDir()) / name;
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

TEST(VtuWriter, TwoTrianglesRoundTripBitForBit) {
  // The unit square split along its diagonal, f = x + y / 3 at the points, a vector per point and
  // one value per cell.
  const std::vector<double> points{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  SimplexGrid grid(2, points, {0, 1, 2, 0, 2, 3});
  std::vector<double> f, vector;
  for (int p = 0; p < 4; ++p) {
    f.push_back(points[3 * p] + points[3 * p + 1] / 3.0);
    vector.insert(vector.end(), {0.1 * p, -1e-300, 1.0 / (p + 3.0)});
  }
  grid.add_point_data("f", 1, f);
  grid.add_point_data("velocity_m_s", 3, vector);
  grid.add_cell_data("fluid", 1, {1.0, 0.0});
  const fs::path file = scratch("wmbp-vtu-triangles") / "square.vtu";
  write_vtu(grid, file);

  const ReadGrid read = read_vtu(file);
  EXPECT_EQ(attribute(read.piece_tag, "NumberOfPoints"), "4");
  EXPECT_EQ(attribute(read.piece_tag, "NumberOfCells"), "2");
  EXPECT_EQ(read.arrays.at("Points").values<double>(), points);
  EXPECT_EQ(read.arrays.at("Points").components, 3);
  EXPECT_EQ(read.arrays.at("connectivity").values<std::int32_t>(), (std::vector<std::int32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(read.arrays.at("offsets").values<std::int32_t>(), (std::vector<std::int32_t>{3, 6}));
  EXPECT_EQ(read.arrays.at("types").values<std::uint8_t>(), (std::vector<std::uint8_t>{5, 5}));  // VTK_TRIANGLE
  EXPECT_EQ(read.arrays.at("f").values<double>(), f);
  EXPECT_EQ(read.arrays.at("f").values<double>()[2], 1.0 + 1.0 / 3.0);
  EXPECT_EQ(read.arrays.at("velocity_m_s").components, 3);
  EXPECT_EQ(read.arrays.at("velocity_m_s").values<double>(), vector);
  EXPECT_EQ(read.arrays.at("fluid").values<double>(), (std::vector<double>{1.0, 0.0}));

  // Point data precede cell data, each in its own section, as VTK expects.
  const std::string xml = slurp(file);
  EXPECT_LT(xml.find("<PointData>"), xml.find("Name=\"f\""));
  EXPECT_LT(xml.find("Name=\"velocity_m_s\""), xml.find("<CellData>"));
  EXPECT_LT(xml.find("<CellData>"), xml.find("Name=\"fluid\""));
  EXPECT_NE(xml.find(R"(<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian" header_type="UInt64">)"),
            std::string::npos);
}

TEST(VtuWriter, Base64IsTheStandardEncodingOfHeaderAndBytes) {
  // One triangle: its types array is the header 1 (8 bytes) and the byte 5, which Python's
  // base64.b64encode(struct.pack('<Q', 1) + bytes([5])) writes as AQAAAAAAAAAF; its offsets array
  // (header 4, Int32 3) is BAAAAAAAAAADAAAA; a Float64 0.1 with its header is CAAAAAAAAACamZmZmZm5Pw==.
  SimplexGrid grid(2, {0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2});
  grid.add_cell_data("c", 1, {0.1});
  const fs::path file = scratch("wmbp-vtu-base64") / "one.vtu";
  write_vtu(grid, file);
  const std::string xml = slurp(file);
  EXPECT_NE(xml.find("\n          AQAAAAAAAAAF\n"), std::string::npos) << xml;
  EXPECT_NE(xml.find("\n          BAAAAAAAAAADAAAA\n"), std::string::npos) << xml;
  EXPECT_NE(xml.find("\n          CAAAAAAAAACamZmZmZm5Pw==\n"), std::string::npos) << xml;
}

TEST(VtuWriter, ArraysLargerThanTheWriteBufferComeBackIntact) {
  // 40001 points in a fan of triangles: every array spans several of the writer's 64 KiB buffers,
  // and the byte counts (8 + 8 n, 8 + 4 n, 8 + n) leave every remainder modulo 3 across arrays.
  const int n = 40001;
  std::vector<double> points, f;
  std::vector<std::int32_t> cells;
  for (int p = 0; p < n; ++p) {
    points.insert(points.end(), {std::cos(1e-4 * p), std::sin(1e-4 * p), 0.0});
    f.push_back(p / 3.0 + 1e-9 * p * p);
  }
  for (int p = 1; p + 1 < n; ++p) cells.insert(cells.end(), {0, p, p + 1});
  SimplexGrid grid(2, points, cells);
  grid.add_point_data("f", 1, f);
  const fs::path file = scratch("wmbp-vtu-large") / "fan.vtu";
  write_vtu(grid, file);
  const ReadGrid read = read_vtu(file);
  EXPECT_EQ(read.arrays.at("Points").values<double>(), points);
  EXPECT_EQ(read.arrays.at("f").values<double>(), f);
  EXPECT_EQ(read.arrays.at("connectivity").values<std::int32_t>(), cells);
  EXPECT_EQ(read.arrays.at("types").values<std::uint8_t>(), std::vector<std::uint8_t>(n - 2, 5));
}

TEST(VtuWriter, TetrahedraCarryVtkType10AndOffsetsInStepsOfFour) {
  SimplexGrid grid(3, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1}, {0, 1, 2, 3, 1, 2, 3, 4});
  grid.add_point_data("p", 1, {1, 2, 3, 4, 5});
  const fs::path file = scratch("wmbp-vtu-tetrahedra") / "two.vtu";
  write_vtu(grid, file);
  const ReadGrid read = read_vtu(file);
  EXPECT_EQ(attribute(read.piece_tag, "NumberOfCells"), "2");
  EXPECT_EQ(read.arrays.at("types").values<std::uint8_t>(), (std::vector<std::uint8_t>{10, 10}));
  EXPECT_EQ(read.arrays.at("offsets").values<std::int32_t>(), (std::vector<std::int32_t>{4, 8}));
  EXPECT_EQ(read.arrays.at("p").values<double>(), (std::vector<double>{1, 2, 3, 4, 5}));
}

TEST(VtuWriter, ArraysOfTheWrongSizeAndCellsOutsideThePointsAreRejected) {
  SimplexGrid grid(2, {0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2});
  EXPECT_THROW(grid.add_point_data("v", 3, {1, 2, 3}), std::invalid_argument);
  EXPECT_THROW(grid.add_cell_data("c", 1, {1, 2}), std::invalid_argument);
  EXPECT_THROW(grid.add_point_data("a<b", 1, {1, 2, 3}), std::invalid_argument);
  EXPECT_THROW(SimplexGrid(2, {0, 0, 0, 1, 0, 0}, {0, 1, 2}), std::invalid_argument);
  EXPECT_THROW(SimplexGrid(4, {}, {}), std::invalid_argument);
}

TEST(PvdCollection, IsCompleteAfterEveryAddAndLeavesNoTemporaryFile) {
  const fs::path folder = scratch("wmbp-pvd");
  PvdCollection collection(folder / "fields.pvd");
  collection.add({{.time_s = 0.0, .part = 0, .file = "fields/fluid_000000.vtu", .name = "fluid"},
                  {.time_s = 0.0, .part = 1, .file = "fields/membrane_000000.vtu", .name = "membrane"}});
  const std::string header = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
                             "byte_order=\"LittleEndian\">\n  <Collection>\n";
  const std::string first =
      R"(    <DataSet timestep="0" group="" part="0" file="fields/fluid_000000.vtu" name="fluid"/>)" "\n"
      R"(    <DataSet timestep="0" group="" part="1" file="fields/membrane_000000.vtu" name="membrane"/>)" "\n";
  const std::string footer = "  </Collection>\n</VTKFile>\n";
  EXPECT_EQ(slurp(folder / "fields.pvd"), header + first + footer);

  // A resumed run starts from the entries written before and appends; 1/120 s keeps all its digits.
  PvdCollection resumed(folder / "fields.pvd", collection.entries());
  resumed.add({{.time_s = 1.0 / 120.0, .part = 0, .file = "fields/fluid_000042.vtu"}});
  EXPECT_EQ(slurp(folder / "fields.pvd"),
            header + first +
                R"(    <DataSet timestep="0.0083333333333333332" group="" part="0" file="fields/fluid_000042.vtu"/>)" "\n" +
                footer);
  EXPECT_EQ(std::stod("0.0083333333333333332"), 1.0 / 120.0);
  EXPECT_FALSE(fs::exists(folder / "fields.pvd.tmp"));
}

}  // namespace
}  // namespace wmbp::io
