#include "vsnav/navigation/route_folder.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <initializer_list>
#include <numbers>
#include <string>
#include <string_view>
#include <system_error>

#include <opencv2/imgcodecs.hpp>

#include "vsnav/error.hpp"
#include "vsnav/vision/image_io.hpp"

namespace vsnav::navigation {

namespace {

constexpr int kRouteVersion = 1;

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }
double degrees(double radians) { return radians * 180.0 / std::numbers::pi; }

// A node of route.yaml and its key path; every problem is a ConfigError naming both.
class RouteField {
 public:
  RouteField(YAML::Node node, std::string path, const std::string& file)
      : node_(std::move(node)), path_(std::move(path)), file_(file) {}

  [[noreturn]] void fail(const std::string& problem) const {
    throw ConfigError(path_, problem + " (in " + file_ + ")");
  }

  void expect_map(std::initializer_list<std::string_view> allowed) const {
    if (!node_.IsMap()) {
      fail("expected a map");
    }
    for (const auto& entry : node_) {
      const std::string key = entry.first.as<std::string>();
      bool known = false;
      std::string names;
      for (const std::string_view name : allowed) {
        known = known || key == name;
        names += (names.empty() ? "" : ", ") + std::string(name);
      }
      if (!known) {
        child(key).fail("unknown key (known: " + names + ")");
      }
    }
  }

  std::optional<RouteField> find(std::string_view key) const {
    const YAML::Node value = node_[std::string(key)];
    if (!value || value.IsNull()) {
      return std::nullopt;
    }
    return child(key);
  }

  RouteField get(std::string_view key) const {
    std::optional<RouteField> value = find(key);
    if (!value) {
      child(key).fail("missing");
    }
    return *value;
  }

  std::vector<RouteField> items() const {
    if (!node_.IsSequence()) {
      fail("expected a list");
    }
    std::vector<RouteField> result;
    for (std::size_t i = 0; i < node_.size(); ++i) {
      result.emplace_back(node_[i], path_ + "[" + std::to_string(i) + "]", file_);
    }
    return result;
  }

  double number() const {
    double value = 0.0;
    if (!node_.IsScalar() || !YAML::convert<double>::decode(node_, value) || !std::isfinite(value)) {
      fail("expected a finite number");
    }
    return value;
  }

  std::string text() const {
    if (!node_.IsScalar()) {
      fail("expected a text");
    }
    return node_.as<std::string>();
  }

  Eigen::Vector2d pair() const {
    const std::vector<RouteField> values = items();
    if (values.size() != 2) {
      fail("expected two numbers [a, b]");
    }
    return {values[0].number(), values[1].number()};
  }

 private:
  RouteField child(std::string_view key) const {
    return RouteField(node_[std::string(key)], path_.empty() ? std::string(key) : path_ + "." + std::string(key), file_);
  }

  YAML::Node node_;
  std::string path_;
  const std::string& file_;
};

KeyView read_key_view(const RouteField& entry, const std::filesystem::path& folder) {
  entry.expect_map({"landmark", "image", "corners", "landmark_size", "from_previous"});
  KeyView key;
  if (const std::optional<RouteField> landmark = entry.find("landmark")) {
    key.landmark = landmark->text();
  }
  const RouteField image = entry.get("image");
  const std::filesystem::path image_file = folder / image.text();
  try {
    key.reference_image = vision::load_grey_image(image_file.string());
  } catch (const InputError& e) {
    image.fail(e.what());
  }
  const RouteField corners = entry.get("corners");
  const std::vector<RouteField> points = corners.items();
  if (points.size() != 4) {
    corners.fail("expected 4 corners [[x, y], …] (top-left, top-right, bottom-right, bottom-left), got " +
                 std::to_string(points.size()));
  }
  for (std::size_t i = 0; i < 4; ++i) {
    key.reference_corners[i] = points[i].pair();
  }
  if (const std::optional<RouteField> size = entry.find("landmark_size")) {
    key.landmark_size = size->pair();
  }
  const RouteField pose = entry.get("from_previous");
  pose.expect_map({"x", "y", "heading_deg"});
  key.previous_T_key = {pose.get("x").number(), pose.get("y").number(), radians(pose.get("heading_deg").number())};
  return key;
}

// The YAML document of `file_name`; ConfigError naming the file and the line when it is not valid YAML.
YAML::Node load_yaml(const std::string& file_name) {
  try {
    return YAML::LoadFile(file_name);
  } catch (const YAML::Exception& e) {
    throw ConfigError(file_name, "not valid YAML: " + e.msg + " at line " + std::to_string(e.mark.line + 1));
  }
}

std::string key_image_name(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "key_%02zu.png", index);
  return name;
}

}  // namespace

Route load_route(const std::filesystem::path& folder) {
  const std::filesystem::path file = folder / kRouteFileName;
  const std::string file_name = file.string();
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    throw ConfigError(file_name, "no route here: a route folder holds route.yaml and its key views' images");
  }
  const YAML::Node root = load_yaml(file_name);
  const RouteField top(root, "", file_name);
  top.expect_map({"version", "key_views"});
  const RouteField version = top.get("version");
  if (version.number() != kRouteVersion) {
    version.fail("this vsnav reads route version " + std::to_string(kRouteVersion));
  }
  Route route;
  for (const RouteField& entry : top.get("key_views").items()) {
    route.key_views.push_back(read_key_view(entry, folder));
  }
  try {
    validate(route);
  } catch (const InputError& e) {
    const std::string message = e.what();
    const std::size_t colon = message.find(": ");
    throw ConfigError(message.substr(0, colon), message.substr(colon + 2) + " (in " + file_name + ")");
  }
  return route;
}

void save_route(const Route& route, const std::filesystem::path& folder) {
  validate(route);
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) {
    throw InputError("cannot create the route folder '" + folder.string() + "': " + error.message());
  }
  YAML::Emitter out;
  out.SetDoublePrecision(10);
  out << YAML::BeginMap << YAML::Key << "version" << YAML::Value << kRouteVersion;
  out << YAML::Key << "key_views" << YAML::Value << YAML::BeginSeq;
  for (std::size_t i = 0; i < route.key_views.size(); ++i) {
    const KeyView& key = route.key_views[i];
    const std::string image_name = key_image_name(i);
    const std::filesystem::path image_file = folder / image_name;
    if (!cv::imwrite(image_file.string(), key.reference_image)) {
      throw InputError("cannot write the key view image '" + image_file.string() + "'");
    }
    out << YAML::BeginMap;
    if (!key.landmark.empty()) {
      out << YAML::Key << "landmark" << YAML::Value << key.landmark;
    }
    out << YAML::Key << "image" << YAML::Value << image_name;
    out << YAML::Key << "corners" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const Eigen::Vector2d& corner : key.reference_corners) {
      out << YAML::Flow << YAML::BeginSeq << corner.x() << corner.y() << YAML::EndSeq;
    }
    out << YAML::EndSeq;
    if (key.landmark_size) {
      out << YAML::Key << "landmark_size" << YAML::Value << YAML::Flow << YAML::BeginSeq << key.landmark_size->x()
          << key.landmark_size->y() << YAML::EndSeq;
    }
    out << YAML::Key << "from_previous" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "x"
        << YAML::Value << key.previous_T_key.x << YAML::Key << "y" << YAML::Value << key.previous_T_key.y << YAML::Key
        << "heading_deg" << YAML::Value << degrees(key.previous_T_key.theta) << YAML::EndMap;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  const std::filesystem::path file = folder / kRouteFileName;
  std::ofstream stream(file);
  stream << "# vsnav route: key views in the order they are driven (docs/navigation.md, \"Routes\")\n"
         << out.c_str() << "\n";
  if (!stream) {
    throw InputError("cannot write '" + file.string() + "'");
  }
}

std::map<std::string, Eigen::Vector2d> load_landmark_sizes(const std::filesystem::path& file) {
  const std::string file_name = file.string();
  std::error_code error;
  if (!std::filesystem::is_regular_file(file, error)) {
    throw InputError("cannot read the landmark sizes '" + file_name + "'");
  }
  const YAML::Node root = load_yaml(file_name);
  const RouteField top(root, "", file_name);
  if (!root.IsMap()) {
    top.fail("expected a map of landmark names to [width, height] in metres");
  }
  std::map<std::string, Eigen::Vector2d> sizes;
  for (const auto& entry : root) {
    const std::string name = entry.first.as<std::string>();
    const RouteField size = top.get(name);
    const Eigen::Vector2d value = size.pair();
    if (!(value.x() > 0.0 && value.y() > 0.0)) {
      size.fail("a size is two lengths > 0 [m]: width, height");
    }
    sizes.emplace(name, value);
  }
  return sizes;
}

}  // namespace vsnav::navigation
