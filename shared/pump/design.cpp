#include "pump/design.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "config/yaml_input.hpp"
#include "core/errors.hpp"

namespace wmbp::pump {
namespace {

using config::Range;
using config::YamlInput;

/// The sections of a parametric design; a design with `geometry:` has only description and geometry.
const std::vector<std::string> sections{"description", "outlet",  "lower_flange", "upper_flange", "housing", "inlet",
                                        "stator",      "magnet_ring", "membrane",  "holder"};

/// Reads the sections of a design file; every value goes through YamlInput, which names file, line
/// and key in its messages.
class DesignReader {
 public:
  explicit DesignReader(const std::filesystem::path& file) : input_(YamlInput::load(file)) {}

  Design read() {
    const YAML::Node& root = input_.root();
    input_.expect_map(root, "");
    Design d;
    d.file = input_.path();
    if (root["geometry"]) {
      input_.expect_keys(root, "", {"description", "geometry"});
      d.description = input_.text(root, "", "description", std::string());
      d.geometry = geometry_file(root["geometry"]);
      return d;
    }
    input_.expect_keys(root, "", sections);
    d.description = input_.text(root, "", "description", std::string());
    {
      const auto s = section("outlet", {"radius", "z"});
      d.outlet = {.radius = real(s, "outlet", "radius", Range::positive()), .z = real(s, "outlet", "z", Range())};
    }
    {
      const auto s = section("lower_flange", {"inner_z", "cone_outer_radius", "outer_z"});
      d.lower_flange = {.inner_z = real(s, "lower_flange", "inner_z", Range()),
                        .cone_outer_radius = real(s, "lower_flange", "cone_outer_radius", Range::positive()),
                        .outer_z = real(s, "lower_flange", "outer_z", Range())};
    }
    {
      const auto s = section("upper_flange", {"inner_radius", "inner_z", "outer_radius", "outer_z"});
      d.upper_flange = {.inner_radius = real(s, "upper_flange", "inner_radius", Range::non_negative()),
                        .inner_z = real(s, "upper_flange", "inner_z", Range()),
                        .outer_radius = real(s, "upper_flange", "outer_radius", Range::positive()),
                        .outer_z = real(s, "upper_flange", "outer_z", Range())};
    }
    {
      const auto s = section("housing", {"inner_radius", "top_z"});
      d.housing = {.inner_radius = real(s, "housing", "inner_radius", Range::positive()),
                   .top_z = real(s, "housing", "top_z", Range())};
    }
    {
      const auto s = section("inlet", {"radius", "top_z"});
      d.inlet = {.radius = real(s, "inlet", "radius", Range::positive()), .top_z = real(s, "inlet", "top_z", Range())};
    }
    {
      const auto s = section("stator", {"radius", "top_z", "corner_radius"});
      d.stator = {.radius = real(s, "stator", "radius", Range::positive()),
                  .top_z = real(s, "stator", "top_z", Range()),
                  .corner_radius = real(s, "stator", "corner_radius", Range::non_negative())};
    }
    {
      const auto s = section("magnet_ring", {"inner_radius", "outer_radius", "bottom_z", "top_z", "corner_radius"});
      d.magnet_ring = {.inner_radius = real(s, "magnet_ring", "inner_radius", Range::positive()),
                       .outer_radius = real(s, "magnet_ring", "outer_radius", Range::positive()),
                       .bottom_z = real(s, "magnet_ring", "bottom_z", Range()),
                       .top_z = real(s, "magnet_ring", "top_z", Range()),
                       .corner_radius = real(s, "magnet_ring", "corner_radius", Range::non_negative())};
    }
    {
      const auto s = section("membrane", {"inner_radius", "outer_radius", "mid_z", "thickness_inner", "thickness_outer"});
      d.membrane = {.inner_radius = real(s, "membrane", "inner_radius", Range::positive()),
                    .outer_radius = real(s, "membrane", "outer_radius", Range::positive()),
                    .mid_z = real(s, "membrane", "mid_z", Range()),
                    .thickness_inner = real(s, "membrane", "thickness_inner", Range::positive()),
                    .thickness_outer = real(s, "membrane", "thickness_outer", Range::positive())};
    }
    d.holder = read_holder();
    check(d);
    return d;
  }

 private:
  YAML::Node section(const std::string& name, const std::vector<std::string>& keys) const {
    const YAML::Node node = input_.root()[name];
    if (!node)
      throw InputError(input_.where(input_.root()), name, "missing required section",
                       fmt::format("a mapping with {}", fmt::join(keys, ", ")));
    input_.expect_map(node, name);
    input_.expect_keys(node, name, keys);
    return node;
  }

  /// The `geometry:` file, relative to the design file: a gmsh .geo or .msh that exists.
  std::filesystem::path geometry_file(const YAML::Node& node) const {
    const std::string name = input_.text(input_.root(), "", "geometry");
    const std::filesystem::path file = input_.path().parent_path() / name;
    const std::string extension = file.extension().string();
    if (extension == ".stl" || extension == ".STL")
      throw InputError(input_.where(node), "geometry",
                       "an STL file is a 3D surface; the axisymmetric model needs the (r, z) cross-section (STL "
                       "geometry belongs to the 3D solvers, issue 7)",
                       "a gmsh .geo or .msh file of the cross-section");
    if (extension != ".geo" && extension != ".msh")
      throw InputError(input_.where(node), "geometry", fmt::format("'{}' is neither a .geo nor a .msh file", name),
                       "a gmsh .geo or .msh file of the cross-section");
    std::error_code error;
    if (!std::filesystem::is_regular_file(file, error))
      throw InputError(input_.where(node), "geometry", fmt::format("file not found: {}", file.string()),
                       "a .geo or .msh file, relative to the design file");
    return file;
  }

  double real(const YAML::Node& map, std::string_view section, std::string_view key, const Range& range) const {
    const double value = input_.real(map, section, key, range);
    where_[fmt::format("{}.{}", section, key)] = input_.where(map[std::string(key)]);
    return value;
  }

  Holder read_holder() const {
    const YAML::Node node = input_.root()["holder"];
    if (!node) throw InputError(input_.where(input_.root()), "holder", "missing required section", "a mapping with shape: annulus|j_wall");
    input_.expect_map(node, "holder");
    const std::string shape = input_.text(node, "holder", "shape");
    Holder h;
    if (shape == "annulus") {
      input_.expect_keys(node, "holder", {"shape", "inner_radius", "outer_radius", "bottom_z", "top_z"});
      h.shape = HolderShape::annulus;
      h.bottom_z = real(node, "holder", "bottom_z", Range());
    } else if (shape == "j_wall") {
      input_.expect_keys(node, "holder", {"shape", "inner_radius", "outer_radius", "top_z", "bend_outer_radius",
                                          "bend_inner_radius"});
      h.shape = HolderShape::j_wall;
      h.bend_outer_radius = real(node, "holder", "bend_outer_radius", Range::positive());
      h.bend_inner_radius = real(node, "holder", "bend_inner_radius", Range::non_negative());
    } else {
      throw InputError(input_.where(node["shape"]), "holder.shape", fmt::format("unknown holder shape '{}'", shape),
                       "annulus, j_wall");
    }
    h.inner_radius = real(node, "holder", "inner_radius", Range::positive());
    h.outer_radius = real(node, "holder", "outer_radius", Range::positive());
    h.top_z = real(node, "holder", "top_z", Range());
    return h;
  }

  /// Throws InputError at `key` unless `holds`; `problem` says what is wrong, `allowed` the bound.
  void require(bool holds, const std::string& key, const std::string& problem, const std::string& allowed) const {
    if (!holds) throw InputError(where_.at(key), key, problem, allowed);
  }

  /// Dimensions that are valid alone but must fit together to make a pump; each message names the
  /// key to change and the bound that key has to respect.
  void check(const Design& d) const {
    const auto& o = d.outlet;
    const auto& lf = d.lower_flange;
    const auto& uf = d.upper_flange;
    const auto& h = d.housing;
    const auto& s = d.stator;
    const auto& ring = d.magnet_ring;
    const auto& m = d.membrane;
    const auto& holder = d.holder;
    const auto bound = [](const char* relation, double value) { return fmt::format("{} {:.6g} mm", relation, value); };

    // The fixed outline, from the outlet upwards.
    require(lf.inner_z > o.z, "lower_flange.inner_z", "the outlet channel has no length", bound(">", o.z));
    require(lf.cone_outer_radius > o.radius, "lower_flange.cone_outer_radius", "the cone ends inside the outlet channel",
            bound(">", o.radius));
    require(lf.outer_z > o.z, "lower_flange.outer_z", "the flange lies below the outlet boundary", bound(">", o.z));
    require(h.inner_radius > lf.cone_outer_radius, "housing.inner_radius", "the housing cuts the lower flange's cone",
            bound(">", lf.cone_outer_radius));
    require(uf.outer_radius > uf.inner_radius, "upper_flange.outer_radius", "the cone needs two distinct radii",
            bound(">", uf.inner_radius));
    require(uf.z_at(0.0) > lf.inner_z, "upper_flange.inner_z", "the pump head is closed on the axis (the upper flange "
            "meets the lower one)", fmt::format("a cone above z = {:.6g} mm on the axis", lf.inner_z));
    require(s.radius < h.inner_radius, "stator.radius", "the stator touches the housing", bound("<", h.inner_radius));
    require(s.radius > o.radius, "stator.radius", "the stator must cover the outlet channel", bound(">", o.radius));
    require(uf.z_at(s.radius) > lf.outer_z && uf.z_at(s.radius) > lf.inner_z, "upper_flange.outer_z",
            "the upper flange meets the lower one under the stator", "a cone above the lower flange");
    require(s.top_z > uf.z_at(s.radius) + 2.0 * s.corner_radius, "stator.top_z",
            "the stator's side is shorter than its two rounded corners", bound(">", uf.z_at(s.radius) + 2.0 * s.corner_radius));
    require(s.corner_radius < s.radius / 2.0, "stator.corner_radius", "too large for the stator", bound("<", s.radius / 2.0));
    require(h.top_z > s.top_z, "housing.top_z", "the stator reaches the housing top", bound(">", s.top_z));
    require(d.inlet.radius < h.inner_radius, "inlet.radius", "wider than the housing", bound("<", h.inner_radius));
    require(d.inlet.top_z > h.top_z, "inlet.top_z", "the inlet channel has no length", bound(">", h.top_z));

    // The membrane between the flanges: both surfaces are linear in r and the flanges piecewise linear,
    // so the gaps are smallest at the membrane's ends or at the cone's kink.
    require(m.outer_radius > m.inner_radius, "membrane.outer_radius", "not beyond the inner radius", bound(">", m.inner_radius));
    require(m.outer_radius < h.inner_radius, "membrane.outer_radius", "the membrane reaches the housing", bound("<", h.inner_radius));
    const auto lower_flange_z = [&](double r) {
      return r >= lf.cone_outer_radius ? lf.outer_z
                                       : lf.inner_z + (r - o.radius) * (lf.outer_z - lf.inner_z) / (lf.cone_outer_radius - o.radius);
    };
    for (const double r : {m.inner_radius, m.outer_radius, std::clamp(lf.cone_outer_radius, m.inner_radius, m.outer_radius)}) {
      const double half = m.thickness_at(r) / 2.0;
      require(m.mid_z - half > lower_flange_z(r), "membrane.mid_z",
              fmt::format("the membrane crosses the lower flange at r = {:.6g} mm", r), bound(">", lower_flange_z(r) + half));
      if (r <= s.radius)
        require(m.mid_z + half < uf.z_at(r), "membrane.mid_z",
                fmt::format("the membrane crosses the upper flange at r = {:.6g} mm", r), bound("<", uf.z_at(r) - half));
    }
    if (m.outer_radius > s.radius) {
      const double half = m.thickness_at(s.radius) / 2.0;
      require(m.mid_z + half < uf.z_at(s.radius), "membrane.mid_z", "the membrane crosses the upper flange at the stator's edge",
              bound("<", uf.z_at(s.radius) - half));
    }

    // The magnet ring beside the stator, inside the housing, above the pump head.
    require(ring.inner_radius > s.radius, "magnet_ring.inner_radius", "no clearance to the stator", bound(">", s.radius));
    require(ring.outer_radius > ring.inner_radius, "magnet_ring.outer_radius", "not beyond the inner radius",
            bound(">", ring.inner_radius));
    require(ring.outer_radius < h.inner_radius, "magnet_ring.outer_radius", "no clearance to the housing", bound("<", h.inner_radius));
    require(ring.top_z > ring.bottom_z, "magnet_ring.top_z", "not above the bottom", bound(">", ring.bottom_z));
    require(ring.top_z < h.top_z, "magnet_ring.top_z", "the ring reaches the housing top", bound("<", h.top_z));
    require(ring.bottom_z > m.mid_z + m.thickness_outer / 2.0, "magnet_ring.bottom_z", "the ring overlaps the membrane",
            bound(">", m.mid_z + m.thickness_outer / 2.0));
    require(ring.corner_radius <= std::min(ring.outer_radius - ring.inner_radius, ring.top_z - ring.bottom_z) / 2.0,
            "magnet_ring.corner_radius", "larger than half the ring's smallest side",
            bound("<=", std::min(ring.outer_radius - ring.inner_radius, ring.top_z - ring.bottom_z) / 2.0));

    // The holder, bonded to the membrane rim.
    const double rim_bottom = m.mid_z - m.thickness_outer / 2.0, rim_top = m.mid_z + m.thickness_outer / 2.0;
    require(holder.outer_radius > holder.inner_radius, "holder.outer_radius", "not beyond the inner radius",
            bound(">", holder.inner_radius));
    require(holder.outer_radius < h.inner_radius, "holder.outer_radius", "no clearance to the housing", bound("<", h.inner_radius));
    if (holder.shape == HolderShape::annulus) {
      require(holder.inner_radius == m.outer_radius, "holder.inner_radius", "the holder's inner face must be the membrane rim",
              bound("=", m.outer_radius));
      require(holder.bottom_z < rim_bottom, "holder.bottom_z", "the holder must enclose the membrane rim", bound("<", rim_bottom));
      require(holder.top_z > rim_top, "holder.top_z", "the holder must enclose the membrane rim", bound(">", rim_top));
      require(holder.bottom_z > lf.outer_z, "holder.bottom_z", "the holder touches the lower flange", bound(">", lf.outer_z));
      if (holder.inner_radius < s.radius)
        require(holder.top_z < uf.z_at(holder.inner_radius), "holder.top_z", "the holder touches the upper flange",
                bound("<", uf.z_at(holder.inner_radius)));
      require(holder.top_z < ring.bottom_z || holder.inner_radius >= ring.outer_radius || holder.outer_radius <= ring.inner_radius,
              "holder.top_z", "the holder overlaps the magnet ring", bound("<", ring.bottom_z));
    } else {
      require(holder.inner_radius > s.radius, "holder.inner_radius", "the J wall leaves no inner vein to the stator",
              bound(">", s.radius));
      require(holder.outer_radius - holder.bend_outer_radius >= m.outer_radius, "holder.bend_outer_radius",
              "the outer arc of the bend would start inside the membrane", bound("<=", holder.outer_radius - m.outer_radius));
      require(holder.inner_radius - holder.bend_inner_radius >= m.outer_radius, "holder.bend_inner_radius",
              "the inner arc of the bend would start inside the membrane", bound("<=", holder.inner_radius - m.outer_radius));
      require(holder.top_z > rim_bottom + holder.bend_outer_radius && holder.top_z > rim_top + holder.bend_inner_radius,
              "holder.top_z", "the wall is shorter than its bend", bound(">", rim_bottom + holder.bend_outer_radius));
      require(holder.top_z <= ring.bottom_z, "holder.top_z", "the wall rises into the magnet ring", bound("<=", ring.bottom_z));
      require(rim_bottom > lf.outer_z, "membrane.mid_z", "the J's foot touches the lower flange", bound(">", lf.outer_z + m.thickness_outer / 2.0));
    }
  }

  YamlInput input_;
  mutable std::map<std::string, InputLocation> where_;
};

}  // namespace

Design load_design(const std::filesystem::path& file) { return DesignReader(file).read(); }

}  // namespace wmbp::pump
