// Case files: schema defaults, presets, precedence of case file and --set, units, case.used.yaml.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "config/case.hpp"
#include "config/common_keys.hpp"
#include "config/yaml_input.hpp"

namespace wmbp::config {
namespace {

/// A small schema in the shape of a real model: a preset key, keys it provides, keys with defaults.
Schema test_schema() {
  Schema schema;
  declare_common_keys(schema);
  schema.add_preset_key("lumped", {.path = "body.preset", .default_value = std::string("adult"), .doc = "body preset"},
                        {{"adult", "adult", {{"body.mass", 70.0}, {"body.height", 1.75}}},
                         {"child", "child", {{"body.mass", 25.0}, {"body.height", 1.2}}}});
  schema.add("lumped", {.path = "body.mass", .type = ValueType::real, .unit = "kg", .range = Range::positive(), .doc = "mass"});
  schema.add("lumped", {.path = "body.height", .type = ValueType::real, .unit = "cm", .si_factor = 0.01,
                        .range = Range::positive(), .doc = "height"});
  schema.add("lumped", {.path = "run.steps", .type = ValueType::integer, .default_value = 10LL, .range = Range::closed(1, 100),
                        .doc = "steps"});
  schema.add("lumped", {.path = "run.fast", .type = ValueType::boolean, .default_value = false, .doc = "fast"});
  return schema;
}

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::path(::testing::TempDir()) / name;
  std::ofstream(path) << text;
  return path;
}

TEST(Case, DefaultsPresetsFileAndOverridesInThatOrder) {
  const Schema schema = test_schema();
  const auto file = write("order.yaml", "model: lumped\nbody:\n  preset: child\n  height: 130\nrun:\n  fast: yes\n");
  const Case c = load_case(schema, file, {"run.steps=42"});
  EXPECT_EQ(c.name(), "order");  // the file stem when no name is given
  EXPECT_DOUBLE_EQ(c.real("body.mass"), 25.0);       // from the preset
  EXPECT_DOUBLE_EQ(c.real("body.height"), 130.0);    // the case file overrides the preset
  EXPECT_DOUBLE_EQ(c.si("body.height"), 1.30);       // unit conversion cm -> m
  EXPECT_EQ(c.integer("run.steps"), 42);             // --set overrides everything
  EXPECT_TRUE(c.flag("run.fast"));
  EXPECT_EQ(c.where("body.height").line, 4);
  EXPECT_EQ(c.where("run.steps").file, "--set run.steps=42");
}

TEST(Case, UsedCaseReadsBackToTheSameValues) {
  const Schema schema = test_schema();
  const Case original = load_case(schema, write("roundtrip.yaml", "name: \"quoted \\\"name\\\"\"\nmodel: lumped\nbody:\n  mass: 0.1\n"));
  std::ostringstream used;
  original.write_used(used);
  const Case again = load_case(schema, write("roundtrip.used.yaml", used.str()));
  for (const KeySpec* key : schema.keys_of("lumped")) {
    if (key->type == ValueType::real) {
      EXPECT_EQ(again.real(key->path), original.real(key->path)) << key->path;
    } else if (key->type == ValueType::text) {
      EXPECT_EQ(again.text(key->path), original.text(key->path)) << key->path;
    }
  }
  EXPECT_EQ(again.name(), "quoted \"name\"");
  EXPECT_NE(used.str().find("height: 1.75  # [cm] height (preset adult)"), std::string::npos) << used.str();
}

TEST(Case, IntegerKeysRejectFractionsAndRangesAreInclusive) {
  const Schema schema = test_schema();
  const auto file = write("integer.yaml", "model: lumped\n");
  EXPECT_THROW(load_case(schema, file, {"run.steps=2.5"}), InputError);
  EXPECT_EQ(load_case(schema, file, {"run.steps=100"}).integer("run.steps"), 100);
  EXPECT_THROW(load_case(schema, file, {"run.steps=101"}), InputError);
}

TEST(Case, InMemoryCaseText) {
  const Case c = parse_case(test_schema(), "model: lumped\nbody:\n  mass: 3\n", ".");
  EXPECT_DOUBLE_EQ(c.real("body.mass"), 3.0);
}

TEST(Case, AKeyOfTwoModelsMayHaveASpecForEach) {
  // As mesh.membrane_cells_through_thickness in 2D (axisym) and 3D (sector3d): one path, each
  // model's own default and range.
  Schema schema = test_schema();
  schema.add("axisym", {.path = "run.steps", .type = ValueType::integer, .default_value = 500LL,
                        .range = Range::closed(100, 1000), .doc = "steps"});
  EXPECT_EQ(load_case(schema, write("lumped-steps.yaml", "model: lumped\n")).integer("run.steps"), 10);
  const auto axisym = write("axisym-steps.yaml", "model: axisym\n");
  EXPECT_EQ(load_case(schema, axisym).integer("run.steps"), 500);
  EXPECT_THROW(load_case(schema, axisym, {"run.steps=50"}), InputError);
  EXPECT_EQ(schema.find("run.steps", "axisym")->range.min, 100.0);
  // A model reads one spec of a key, and a common key has only one.
  EXPECT_THROW(schema.add("lumped", {.path = "run.steps", .type = ValueType::integer, .default_value = 20LL}),
               std::logic_error);
  EXPECT_THROW(schema.add("flow", {.path = "name", .type = ValueType::text, .default_value = std::string("x")}),
               std::logic_error);
}

TEST(YamlInput, NumbersAreParsedStrictly) {
  EXPECT_EQ(parse_real("1e-3"), 1e-3);
  EXPECT_EQ(parse_real("+2.5"), 2.5);
  EXPECT_FALSE(parse_real("2.5 mmHg"));
  EXPECT_FALSE(parse_real("nan"));
  EXPECT_FALSE(parse_integer("3.0"));
  EXPECT_EQ(closest_match("E_mx", {"E_max", "E_min", "V0"}), "E_max");
  EXPECT_FALSE(closest_match("frequency", {"E_max", "V0"}));
}

}  // namespace
}  // namespace wmbp::config
