#include "config/case.hpp"

#include <algorithm>
#include <memory>
#include <ostream>

#include <fmt/format.h>

#include "config/yaml_input.hpp"

namespace wmbp::config {
namespace {

/// A value as written by the user, before it is checked against its key's spec.
struct RawValue {
  std::string text;
  bool is_scalar = true;
  InputLocation where;
  std::string origin;
};

std::string allowed_values(const KeySpec& spec) {
  const std::string unit = spec.unit.empty() ? "" : " [" + spec.unit + "]";
  switch (spec.type) {
    case ValueType::boolean: return "true, false";
    case ValueType::integer:
    case ValueType::real: return spec.range.describe() + unit;
    case ValueType::choice: return fmt::format("{}", fmt::join(spec.choices, ", "));
    case ValueType::text: return "any text";
    case ValueType::file: return "the path of an existing file, relative to the case file";
  }
  return "";
}

Value parse_value(const KeySpec& spec, const RawValue& raw) {
  const auto fail = [&](const std::string& problem) -> InputError {
    return InputError(raw.where, spec.path, problem, allowed_values(spec));
  };
  if (!raw.is_scalar) throw fail("expected " + describe(spec.type) + ", got a list or mapping");
  switch (spec.type) {
    case ValueType::boolean:
      if (const auto value = parse_boolean(raw.text)) return *value;
      throw fail(fmt::format("'{}' is not true or false", raw.text));
    case ValueType::integer: {
      const auto value = parse_integer(raw.text);
      if (!value) throw fail(fmt::format("'{}' is not an integer", raw.text));
      if (!spec.range.contains(static_cast<double>(*value))) throw fail(fmt::format("{} is out of range", *value));
      return *value;
    }
    case ValueType::real: {
      const auto value = parse_real(raw.text);
      if (!value) throw fail(fmt::format("'{}' is not a number", raw.text));
      if (!spec.range.contains(*value)) throw fail(fmt::format("{} is out of range", *value));
      return *value;
    }
    case ValueType::choice:
      if (std::find(spec.choices.begin(), spec.choices.end(), raw.text) == spec.choices.end()) {
        std::string problem = fmt::format("'{}' is not a valid choice", raw.text);
        if (const auto guess = closest_match(raw.text, spec.choices)) problem += fmt::format(" (did you mean '{}'?)", *guess);
        throw fail(problem);
      }
      return raw.text;
    case ValueType::text:
    case ValueType::file: return raw.text;
  }
  throw fail("unsupported type");
}

/// Reads the user's keys of `model` from the case file, rejecting anything the model does not read.
class CaseFileReader {
 public:
  CaseFileReader(const Schema& schema, const YamlInput& input, std::string model)
      : schema_(schema), input_(input), model_(std::move(model)) {}

  std::vector<std::pair<std::string, RawValue>> read() {
    walk(input_.root(), "");
    return std::move(values_);
  }

 private:
  void walk(const YAML::Node& map, const std::string& section) {
    std::vector<std::string> seen;
    for (const auto& item : map) {
      const std::string key = item.first.Scalar();
      const std::string path = section.empty() ? key : section + "." + key;
      if (std::find(seen.begin(), seen.end(), key) != seen.end())
        throw InputError(input_.where(item.first), path, "key given twice");
      seen.push_back(key);
      if (schema_.used_by(path, model_)) {
        values_.emplace_back(path, RawValue{item.second.IsScalar() ? item.second.Scalar() : "",
                                            item.second.IsScalar(), input_.where(item.second), "case file"});
      } else if (schema_.is_section(path) && !schema_.children_of(path, model_).empty()) {
        if (!item.second.IsMap())
          throw InputError(input_.where(item.second), path, "is a section and needs a mapping of keys",
                           fmt::format("{}", fmt::join(schema_.children_of(path, model_), ", ")));
        walk(item.second, path);
      } else {
        throw unknown(input_.where(item.first), section, key);
      }
    }
  }

  InputError unknown(const InputLocation& where, const std::string& section, const std::string& key) const {
    const auto allowed = schema_.children_of(section, model_);
    std::string problem = fmt::format("unknown key for model '{}'", model_);
    if (const auto guess = closest_match(key, allowed)) problem += fmt::format(" (did you mean '{}'?)", *guess);
    return InputError(where, section.empty() ? key : section + "." + key, problem,
                      fmt::format("{}{}", section.empty() ? "" : "in '" + section + "': ", fmt::join(allowed, ", ")));
  }

  const Schema& schema_;
  const YamlInput& input_;
  std::string model_;
  std::vector<std::pair<std::string, RawValue>> values_;
};

std::pair<std::string, RawValue> parse_override(const std::string& text) {
  const InputLocation where{"--set " + text, 0};
  const auto equals = text.find('=');
  if (equals == std::string::npos || equals == 0)
    throw InputError(where, "", "an override must read key.path=value", "e.g. --set heart.E_max=1.2");
  return {text.substr(0, equals), RawValue{text.substr(equals + 1), true, where, "--set"}};
}

const RawValue* find_raw(const std::vector<std::pair<std::string, RawValue>>& values, std::string_view path) {
  // The last occurrence wins, so that a later --set overrides an earlier one.
  const RawValue* found = nullptr;
  for (const auto& [key, raw] : values)
    if (key == path) found = &raw;
  return found;
}

std::string determine_model(const Schema& schema, const YamlInput& input,
                            const std::vector<std::pair<std::string, RawValue>>& overrides) {
  const KeySpec* spec = schema.find("model", "");
  RawValue raw;
  if (const auto* from_override = find_raw(overrides, "model")) {
    raw = *from_override;
  } else if (const YAML::Node node = input.root()["model"]) {
    raw = {node.IsScalar() ? node.Scalar() : "", node.IsScalar(), input.where(node), "case file"};
  } else {
    throw InputError({input.path().string(), 1}, "model", "missing required key", allowed_values(*spec));
  }
  return std::get<std::string>(parse_value(*spec, raw));
}

/// Resolves a file value against the directory of the case file (or the working directory for
/// --set values) and checks that it exists.
std::string resolve_file(const KeySpec& spec, const Setting& setting, const std::filesystem::path& case_file) {
  const std::string& text = std::get<std::string>(setting.value);
  if (text.empty()) return text;
  std::filesystem::path path(text);
  if (path.is_relative()) {
    const bool from_case_file = setting.origin == "case file";
    path = (from_case_file ? case_file.parent_path() : std::filesystem::current_path()) / path;
  }
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
    throw InputError(setting.where, spec.path, fmt::format("file '{}' not found (looked for {})", text, path.string()),
                     allowed_values(spec));
  return std::filesystem::weakly_canonical(path).string();
}

Case read_case(const Schema& schema, const YamlInput& input, const std::vector<std::string>& overrides) {
  const std::filesystem::path& file = input.path();
  if (!input.root().IsMap())
    throw InputError({file.string(), 1}, "", "a case file is a mapping of keys",
                     fmt::format("{}", fmt::join(schema.children_of("", ""), ", ")));

  std::vector<std::pair<std::string, RawValue>> override_values;
  for (const auto& text : overrides) override_values.push_back(parse_override(text));

  const std::string model = determine_model(schema, input, override_values);
  for (const auto& [path, raw] : override_values)
    if (!schema.used_by(path, model))
      throw InputError(raw.where, path, fmt::format("unknown key for model '{}'", model),
                       "a key listed by `wmbp schema --model " + model + "`");

  const auto file_values = CaseFileReader(schema, input, model).read();
  std::map<std::string, Setting, std::less<>> settings;
  const auto set_from = [&](const std::string& path, const RawValue& raw) {
    settings[path] = Setting{parse_value(*schema.find(path, model), raw), raw.origin, raw.where};
  };

  for (const KeySpec* spec : schema.keys_of(model))
    if (spec->default_value) settings[spec->path] = Setting{*spec->default_value, "default", {file.string(), 0}};
  settings["name"] = Setting{file.stem().string(), "default (case file name)", {file.string(), 0}};

  // Presets first, so that values written in the file or on the command line override them.
  for (const auto& preset_key : schema.preset_keys()) {
    if (!schema.used_by(preset_key, model)) continue;
    const RawValue* chosen = find_raw(override_values, preset_key);
    if (!chosen) chosen = find_raw(file_values, preset_key);
    if (chosen) set_from(preset_key, *chosen);
    const std::string& name = std::get<std::string>(settings.at(preset_key).value);
    for (const auto& preset : *schema.presets_of(preset_key)) {
      if (preset.name != name) continue;
      for (const auto& [path, value] : preset.values)
        settings[path] = Setting{value, "preset " + name, settings.at(preset_key).where};
    }
  }
  // A value overridden on the command line is not checked: the override replaces it.
  for (const auto& [path, raw] : file_values)
    if (!find_raw(override_values, path)) set_from(path, raw);
  for (const auto& [path, raw] : override_values) set_from(path, raw);

  const std::string& name = std::get<std::string>(settings.at("name").value);
  if (name.empty() || name == "." || name == ".." || name.find('/') != std::string::npos)
    throw InputError(settings.at("name").where, "name", fmt::format("'{}' cannot name a results folder", name),
                     "a plain name without '/'");

  for (const KeySpec* spec : schema.keys_of(model)) {
    auto found = settings.find(spec->path);
    if (found == settings.end())
      throw InputError({file.string(), 0}, spec->path, "missing required key (" + spec->doc + ")",
                       allowed_values(*spec));
    if (spec->type == ValueType::file) found->second.value = resolve_file(*spec, found->second, file);
  }
  return Case(schema, std::filesystem::absolute(file), std::move(settings));
}

}  // namespace

std::string to_yaml(const Value& value) {
  return std::visit(
      [](const auto& v) -> std::string {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) return v ? "true" : "false";
        else if constexpr (std::is_same_v<T, std::string>) {
          std::string quoted = "\"";
          for (const char c : v) quoted += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
          return quoted + "\"";
        } else return fmt::format("{}", v);
      },
      value);
}

Case load_case(const Schema& schema, const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  return read_case(schema, YamlInput::load(file), overrides);
}

Case parse_case(const Schema& schema, const std::string& text, const std::filesystem::path& directory,
                const std::vector<std::string>& overrides) {
  return read_case(schema, YamlInput::parse(text, directory / "(in-memory case)"), overrides);
}

Case::Case(const Schema& schema, std::filesystem::path file, std::map<std::string, Setting, std::less<>> settings)
    : schema_(&schema), file_(std::move(file)), settings_(std::move(settings)) {}

const Setting& Case::setting(std::string_view path) const {
  const auto found = settings_.find(path);
  if (found == settings_.end())
    throw std::logic_error(fmt::format("case key '{}' read but not declared for model '{}'", path,
                                       std::get<std::string>(settings_.at("model").value)));
  return found->second;
}

bool Case::flag(std::string_view path) const { return std::get<bool>(setting(path).value); }
long long Case::integer(std::string_view path) const { return std::get<long long>(setting(path).value); }
double Case::real(std::string_view path) const { return std::get<double>(setting(path).value); }
double Case::si(std::string_view path) const { return real(path) * schema_->find(path, model())->si_factor; }
const std::string& Case::text(std::string_view path) const { return std::get<std::string>(setting(path).value); }
std::filesystem::path Case::path(std::string_view path) const { return text(path); }
const InputLocation& Case::where(std::string_view path) const { return setting(path).where; }

namespace {

/// Keys of one section in first-declaration order, with sub-sections nested, for YAML output.
struct SectionTree {
  std::vector<std::string> order;  // child names
  std::map<std::string, const KeySpec*> keys;
  std::map<std::string, std::unique_ptr<SectionTree>> sections;

  void insert(const KeySpec* spec, std::string_view rest) {
    const auto dot = rest.find('.');
    const std::string head(rest.substr(0, dot));
    if (!keys.count(head) && !sections.count(head)) order.push_back(head);
    if (dot == std::string_view::npos) {
      keys[head] = spec;
    } else {
      auto& child = sections[head];
      if (!child) child = std::make_unique<SectionTree>();
      child->insert(spec, rest.substr(dot + 1));
    }
  }
};

void write_tree(std::ostream& out, const SectionTree& tree, const std::map<std::string, Setting, std::less<>>& settings,
                int depth) {
  const std::string indent(2 * depth, ' ');
  for (const auto& name : tree.order) {
    if (const auto key = tree.keys.find(name); key != tree.keys.end()) {
      const KeySpec& spec = *key->second;
      const Setting& setting = settings.at(spec.path);
      const std::string unit = spec.unit.empty() ? "" : "[" + spec.unit + "] ";
      out << fmt::format("{}{}: {}  # {}{} ({})\n", indent, name, to_yaml(setting.value), unit, spec.doc, setting.origin);
    } else {
      out << indent << name << ":\n";
      write_tree(out, *tree.sections.at(name), settings, depth + 1);
    }
  }
}

}  // namespace

void Case::write_used(std::ostream& out) const {
  out << "# Every parameter used by this run, defaults included: `wmbp run` on this file reproduces it.\n";
  SectionTree root;
  for (const KeySpec* spec : schema_->keys_of(model())) root.insert(spec, spec->path);
  write_tree(out, root, settings_, 0);
}

}  // namespace wmbp::config
