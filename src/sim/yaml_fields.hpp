#pragma once

// Private to the sim module: typed, range-checked reading of YAML nodes that turns every problem into a
// ConfigError naming the key path (`world.obstacles[1].box.size`).

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vsnav::sim::detail {

/// An allowed interval for a number, and how to say it in a message: "(0, 5] m".
struct Range {
  double lo;
  double hi;
  bool lo_open = false;
  bool hi_open = false;
  std::string_view unit = "";

  bool contains(double value) const;
  std::string describe() const;
};

/// A YAML node and where it is in the file.
class Field {
 public:
  Field(YAML::Node node, std::string path) : node_(std::move(node)), path_(std::move(path)) {}

  const std::string& path() const { return path_; }
  const YAML::Node& node() const { return node_; }

  /// Throws unless this is a map whose keys are all in `allowed`.
  void expect_map(std::initializer_list<std::string_view> allowed) const;
  /// The entry `key` of a map, if present (and not null).
  std::optional<Field> find(std::string_view key) const;
  /// The entry `key` of a map; throws when it is missing.
  Field get(std::string_view key) const;
  /// The items of a sequence; throws when this is not one (or has fewer than `min_size` items).
  std::vector<Field> items(std::size_t min_size = 0) const;

  double number() const;
  double number(const Range& range) const;
  int integer(int lo, int hi) const;
  std::string text() const;
  bool boolean() const;
  /// [x, y] or [x, y, z].
  Eigen::Vector2d vector2() const;
  Eigen::Vector3d vector3() const;

 private:
  YAML::Node node_;
  std::string path_;
};

/// `map.key` as a number in `range`, or `fallback` when the key is absent.
double number_or(const Field& map, std::string_view key, double fallback, const Range& range);
/// The same for a `_deg` key, returned in radians (the range is in degrees).
double degrees_or(const Field& map, std::string_view key, double fallback_rad, const Range& range_deg);

}  // namespace vsnav::sim::detail
