#pragma once
/// The case-file schema, declared in code: every key a model reads, with its type, unit, default,
/// allowed range and one line of documentation. Validation, `wmbp schema` and `case.used.yaml` are
/// all generated from it, so the documentation cannot drift from what the code reads.
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace wmbp::config {

enum class ValueType { boolean, integer, real, text, choice, file };

/// A value as written by the user: bool, integer, real (in the key's user unit) or text.
using Value = std::variant<bool, long long, double, std::string>;

/// Name of a type as shown in messages ("a real number", "one of ...").
std::string describe(ValueType type);

/// Closed or open numeric interval of allowed values (user units).
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range at_least(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }

  bool contains(double value) const;
  /// e.g. "> 0", "[1, 200]", "any number".
  std::string describe() const;
};

/// One key of a case file.
struct KeySpec {
  std::string path;                    ///< dotted path, e.g. "heart.E_max"
  ValueType type = ValueType::real;
  std::string unit;                    ///< user unit as written in case files; empty: dimensionless
  double si_factor = 1.0;              ///< user value x si_factor = SI value
  std::optional<Value> default_value;  ///< absent: required, unless a preset provides it
  Range range;                         ///< for integer and real keys
  std::vector<std::string> choices;    ///< for choice keys
  std::string doc;
};

/// A named set of values for keys without their own default (e.g. `circulation.preset: simaan2009`).
struct Preset {
  std::string name;
  std::string doc;
  std::vector<std::pair<std::string, Value>> values;
};

class Schema {
 public:
  /// Declares a key read by `model` ("" = every model). A key may be declared by several models
  /// with the same spec, or with a spec of their own (default, range, doc: e.g. a mesh size of 2D
  /// and of 3D); declaring a key twice for one model with different specs, or a common key again
  /// with another spec, is a programming error.
  void add(std::string_view model, KeySpec spec);

  /// Declares a choice key whose choices are presets supplying values of other keys.
  void add_preset_key(std::string_view model, KeySpec spec, std::vector<Preset> presets);

  /// The spec of `path` that `model` reads (a common key: any model), or nullptr.
  const KeySpec* find(std::string_view path, std::string_view model) const;
  /// Whether `model` reads `path`.
  bool used_by(std::string_view path, std::string_view model) const;
  /// Every key read by `model`, in declaration order.
  std::vector<const KeySpec*> keys_of(std::string_view model) const;
  /// Immediate children of a section ("" = top level) that `model` reads, for "allowed:" messages.
  std::vector<std::string> children_of(std::string_view section, std::string_view model) const;
  /// Whether `path` names a section (a prefix of declared keys) rather than a key.
  bool is_section(std::string_view path) const;

  /// The presets of a preset key, or nullptr.
  const std::vector<Preset>* presets_of(std::string_view path) const;
  /// Preset keys in declaration order.
  std::vector<std::string> preset_keys() const;
  /// All models for which keys have been declared (besides the common ones).
  std::vector<std::string> models() const;

 private:
  struct Entry {
    KeySpec spec;
    std::vector<std::string> models;
    bool read_by(std::string_view model) const;
  };
  std::vector<Entry> entries_;
  std::map<std::string, std::vector<Preset>, std::less<>> presets_;
};

}  // namespace wmbp::config
