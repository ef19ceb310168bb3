#include "yaml_fields.hpp"

#include <cmath>
#include <sstream>

#include "vsnav/error.hpp"
#include "vsnav/geometry/angle.hpp"

namespace vsnav::sim::detail {

namespace {

std::string format_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string kind_of(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Map:
      return "a map";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Scalar:
      return "'" + node.Scalar() + "'";
    case YAML::NodeType::Null:
      return "nothing";
    default:
      return "an undefined value";
  }
}

}  // namespace

bool Range::contains(double value) const {
  const bool above = lo_open ? value > lo : value >= lo;
  const bool below = hi_open ? value < hi : value <= hi;
  return std::isfinite(value) && above && below;
}

std::string Range::describe() const {
  // Appended piece by piece: g++ 12 warns falsely (-Wrestrict) on "literal" + std::string chains.
  std::string text(lo_open ? "(" : "[");
  text += format_number(lo);
  text += ", ";
  text += format_number(hi);
  text += hi_open ? ")" : "]";
  if (!unit.empty()) {
    text += ' ';
    text += unit;
  }
  return text;
}

void Field::expect_map(std::initializer_list<std::string_view> allowed) const {
  if (!node_.IsMap()) {
    throw ConfigError(path_, "expected a map of keys, got " + kind_of(node_));
  }
  for (const auto& entry : node_) {
    // A key YAML allows but no scenario has: empty (`: 1`, `~: 1`, an anchor alone), a list or a map. yaml-cpp
    // would throw its own exception converting it (found by the scenario fuzz harness).
    if (!entry.first.IsScalar()) {
      throw ConfigError(path_.empty() ? "(file)" : path_, "keys must be names, got " + kind_of(entry.first) + " as a key");
    }
    const std::string key = entry.first.Scalar();
    bool known = false;
    for (std::string_view name : allowed) {
      known = known || key == name;
    }
    if (!known) {
      std::string list;
      for (std::string_view name : allowed) {
        list += (list.empty() ? "" : ", ") + std::string(name);
      }
      throw ConfigError(path_.empty() ? key : path_ + "." + key, "unknown key (allowed here: " + list + ")");
    }
  }
}

std::optional<Field> Field::find(std::string_view key) const {
  const std::string name(key);
  const YAML::Node child = node_[name];
  if (!child.IsDefined() || child.IsNull()) {
    return std::nullopt;
  }
  return Field(child, path_.empty() ? name : path_ + "." + name);
}

Field Field::get(std::string_view key) const {
  auto child = find(key);
  if (!child) {
    const std::string name(key);
    throw ConfigError(path_.empty() ? name : path_ + "." + name, "missing (this key is required)");
  }
  return *child;
}

std::vector<Field> Field::items(std::size_t min_size) const {
  if (!node_.IsSequence()) {
    throw ConfigError(path_, "expected a list, got " + kind_of(node_));
  }
  if (node_.size() < min_size) {
    throw ConfigError(path_, "expected at least " + std::to_string(min_size) + " items, got " +
                                 std::to_string(node_.size()));
  }
  std::vector<Field> result;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    result.emplace_back(node_[i], path_ + "[" + std::to_string(i) + "]");
  }
  return result;
}

double Field::number() const {
  if (!node_.IsScalar()) {
    throw ConfigError(path_, "expected a number, got " + kind_of(node_));
  }
  double value = 0.0;
  if (!YAML::convert<double>::decode(node_, value) || !std::isfinite(value)) {
    throw ConfigError(path_, "expected a finite number, got " + kind_of(node_));
  }
  return value;
}

double Field::number(const Range& range) const {
  const double value = number();
  if (!range.contains(value)) {
    throw ConfigError(path_, "must be in " + range.describe() + ", got " + format_number(value));
  }
  return value;
}

int Field::integer(int lo, int hi) const {
  const double value = number();
  if (value != std::floor(value)) {
    throw ConfigError(path_, "expected a whole number, got " + format_number(value));
  }
  if (value < lo || value > hi) {
    throw ConfigError(path_, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                                 format_number(value));
  }
  return static_cast<int>(value);
}

std::string Field::text() const {
  if (!node_.IsScalar()) {
    throw ConfigError(path_, "expected a text, got " + kind_of(node_));
  }
  return node_.Scalar();
}

bool Field::boolean() const {
  bool value = false;
  if (!node_.IsScalar() || !YAML::convert<bool>::decode(node_, value)) {
    throw ConfigError(path_, "expected true or false, got " + kind_of(node_));
  }
  return value;
}

Eigen::Vector2d Field::vector2() const {
  if (!node_.IsSequence() || node_.size() != 2) {
    throw ConfigError(path_, "expected a list of 2 numbers [x, y], got " + kind_of(node_));
  }
  const auto values = items();
  return {values[0].number(), values[1].number()};
}

Eigen::Vector3d Field::vector3() const {
  if (!node_.IsSequence() || node_.size() != 3) {
    throw ConfigError(path_, "expected a list of 3 numbers [x, y, z], got " + kind_of(node_));
  }
  const auto values = items();
  return {values[0].number(), values[1].number(), values[2].number()};
}

double number_or(const Field& map, std::string_view key, double fallback, const Range& range) {
  const auto field = map.find(key);
  return field ? field->number(range) : fallback;
}

double degrees_or(const Field& map, std::string_view key, double fallback_rad, const Range& range_deg) {
  const auto field = map.find(key);
  return field ? geometry::deg_to_rad(field->number(range_deg)) : fallback_rad;
}

}  // namespace vsnav::sim::detail
