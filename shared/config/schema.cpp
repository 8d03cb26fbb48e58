#include "config/schema.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

namespace wmbp::config {

std::string describe(ValueType type) {
  switch (type) {
    case ValueType::boolean: return "true or false";
    case ValueType::integer: return "an integer";
    case ValueType::real: return "a real number";
    case ValueType::text: return "a text";
    case ValueType::choice: return "one of the listed choices";
    case ValueType::file: return "a file path (relative to the case file)";
  }
  return "?";
}

bool Range::contains(double value) const {
  if (std::isnan(value)) return false;
  const bool above_min = min_open ? value > min : value >= min;
  const bool below_max = max_open ? value < max : value <= max;
  return above_min && below_max;
}

std::string Range::describe() const {
  const bool has_min = std::isfinite(min);
  const bool has_max = std::isfinite(max);
  if (has_min && has_max)
    return fmt::format("{}{}, {}{}", min_open ? "(" : "[", min, max, max_open ? ")" : "]");
  if (has_min) return fmt::format("{} {}", min_open ? ">" : ">=", min);
  if (has_max) return fmt::format("{} {}", max_open ? "<" : "<=", max);
  return "any number";
}

namespace {

bool same_spec(const KeySpec& a, const KeySpec& b) {
  return a.type == b.type && a.unit == b.unit && a.si_factor == b.si_factor &&
         a.default_value == b.default_value && a.choices == b.choices;
}

}  // namespace

void Schema::add(std::string_view model, KeySpec spec) {
  const std::string model_name(model);
  for (auto& entry : entries_) {
    if (entry.spec.path != spec.path || !same_spec(entry.spec, spec)) continue;
    if (std::find(entry.models.begin(), entry.models.end(), model_name) == entry.models.end())
      entry.models.push_back(model_name);
    return;
  }
  // Another spec of the path: only for models that do not read the path yet.
  for (const auto& entry : entries_)
    if (entry.spec.path == spec.path && (model_name.empty() || entry.read_by(model_name)))
      throw std::logic_error("schema key '" + spec.path + "' declared twice with different specs");
  entries_.push_back({std::move(spec), {model_name}});
}

void Schema::add_preset_key(std::string_view model, KeySpec spec, std::vector<Preset> presets) {
  spec.type = ValueType::choice;
  spec.choices.clear();
  for (const auto& preset : presets) spec.choices.push_back(preset.name);
  presets_[spec.path] = std::move(presets);
  add(model, std::move(spec));
}

bool Schema::Entry::read_by(std::string_view model) const {
  return std::any_of(models.begin(), models.end(), [&](const std::string& m) { return m.empty() || m == model; });
}

const KeySpec* Schema::find(std::string_view path, std::string_view model) const {
  for (const auto& entry : entries_)
    if (entry.spec.path == path && entry.read_by(model)) return &entry.spec;
  return nullptr;
}

bool Schema::used_by(std::string_view path, std::string_view model) const { return find(path, model) != nullptr; }

std::vector<const KeySpec*> Schema::keys_of(std::string_view model) const {
  std::vector<const KeySpec*> keys;
  for (const auto& entry : entries_)
    if (entry.read_by(model)) keys.push_back(&entry.spec);
  return keys;
}

std::vector<std::string> Schema::children_of(std::string_view section, std::string_view model) const {
  std::vector<std::string> children;
  std::set<std::string> seen;
  const std::string prefix = section.empty() ? std::string() : std::string(section) + ".";
  for (const auto* key : keys_of(model)) {
    if (key->path.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = key->path.substr(prefix.size());
    const std::string child = rest.substr(0, rest.find('.'));
    if (seen.insert(child).second) children.push_back(child);
  }
  return children;
}

bool Schema::is_section(std::string_view path) const {
  const std::string prefix = std::string(path) + ".";
  return std::any_of(entries_.begin(), entries_.end(), [&](const Entry& entry) {
    return entry.spec.path.compare(0, prefix.size(), prefix) == 0;
  });
}

const std::vector<Preset>* Schema::presets_of(std::string_view path) const {
  const auto found = presets_.find(path);
  return found == presets_.end() ? nullptr : &found->second;
}

std::vector<std::string> Schema::preset_keys() const {
  std::vector<std::string> keys;
  for (const auto& entry : entries_)
    if (presets_.count(entry.spec.path)) keys.push_back(entry.spec.path);
  return keys;
}

std::vector<std::string> Schema::models() const {
  std::vector<std::string> names;
  for (const auto& entry : entries_)
    for (const auto& model : entry.models)
      if (!model.empty() && std::find(names.begin(), names.end(), model) == names.end())
        names.push_back(model);
  return names;
}

}  // namespace wmbp::config
