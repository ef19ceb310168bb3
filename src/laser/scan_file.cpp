#include "vsnav/laser/scan_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <optional>
#include <ostream>
#include <sstream>
#include <utility>

#include "vsnav/error.hpp"

namespace vsnav::laser {

namespace {

std::string_view trim(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front())) != 0) {
    text.remove_prefix(1);
  }
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())) != 0) {
    text.remove_suffix(1);
  }
  return text;
}

// One document of a YAML stream and the line [0-based] of the stream it starts on.
struct YamlDocument {
  std::size_t first_line = 0;
  std::string text;
};

// The documents of a YAML stream, split at the document markers (`---` starts one, `...` ends one, each at
// the start of a line, where the YAML spec forbids them inside content). yaml-cpp 0.7's LoadAll loops
// forever, allocating, on some malformed streams (`,a: {b`: jbeder/yaml-cpp#1040, fixed upstream in #1319
// after the version Debian 12 ships); YAML::Load on one document at a time ends with an error instead.
std::vector<YamlDocument> yaml_documents(std::string_view text) {
  std::vector<YamlDocument> documents(1);
  std::size_t line_number = 0;
  bool ended = false;       // after `...`: the next content starts a document of its own
  bool in_directives = false;  // `%YAML`, `%TAG` lines belong to the document whose `---` follows them
  for (std::size_t start = 0; start < text.size(); ++line_number) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    const std::string_view line = text.substr(start, end - start);
    start = end + 1;
    const auto is_marker = [&](std::string_view marker) {
      return line.substr(0, 3) == marker &&
             (line.size() == 3 || line[3] == ' ' || line[3] == '\t' || line[3] == '\r');
    };
    if (line.starts_with('%')) {
      if (!in_directives) {
        documents.push_back({line_number, {}});
        in_directives = true;
      }
      ended = false;
    } else if ((is_marker("---") && !in_directives) || (ended && !trim(line).empty())) {
      documents.push_back({line_number, {}});
      ended = false;
    }
    if (is_marker("---")) {
      in_directives = false;
    }
    if (is_marker("...")) {
      ended = true;
      continue;
    }
    documents.back().text.append(line).push_back('\n');
  }
  return documents;
}

std::string lower(std::string_view text) {
  std::string result(text);
  std::transform(result.begin(), result.end(), result.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return result;
}

// A decimal number, or nan / inf with an optional sign and YAML's leading dot (.nan, -.inf).
std::optional<double> parse_number(std::string_view text) {
  text = trim(text);
  if (text.empty()) {
    return std::nullopt;
  }
  double sign = 1.0;
  std::string_view body = text;
  if (body.front() == '+' || body.front() == '-') {
    sign = body.front() == '-' ? -1.0 : 1.0;
    body.remove_prefix(1);
  }
  const std::string word = lower(body);
  if (word == "nan" || word == ".nan") {
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (word == "inf" || word == ".inf" || word == "infinity") {
    return sign * std::numeric_limits<double>::infinity();
  }
  double value = 0.0;
  const auto [end, error] = std::from_chars(body.data(), body.data() + body.size(), value);
  if (error != std::errc() || end != body.data() + body.size()) {
    return std::nullopt;
  }
  return sign * value;
}

constexpr std::array<const char*, 5> kCsvHeader{"stamp", "angle_min", "angle_increment", "range_min", "range_max"};

std::string csv_field_name(std::size_t field) {
  return field < kCsvHeader.size() ? std::string(kCsvHeader[field]) : "range " + std::to_string(field - kCsvHeader.size());
}

// Runs validate() and names the place of the scan in the file when it fails.
void validate_at(const LaserScan& scan, const std::string& where) {
  try {
    validate(scan);
  } catch (const InputError& error) {
    throw InputError(where + ": " + error.what());
  }
}

// ---- YAML ----

// Where YAML text comes from: the source's name and the line of the whole text its document starts on (a
// node's mark counts from the start of its document).
struct YamlSource {
  std::string_view name;
  std::size_t first_line = 0;
};

// `source:line` [1-based, in the whole text] of `mark`; `source` alone for a null mark.
std::string where(const YamlSource& source, const YAML::Mark& mark) {
  std::string place(source.name);
  if (!mark.is_null()) {
    place.append(":").append(std::to_string(source.first_line + static_cast<std::size_t>(mark.line) + 1));
  }
  return place;
}

std::string where(const YamlSource& source, const YAML::Node& node) { return where(source, node.Mark()); }

double yaml_number(const YamlSource& source, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) {
    throw InputError(where(source, node) + ": field '" + key + "' must be a number");
  }
  const auto value = parse_number(node.Scalar());
  if (!value) {
    throw InputError(where(source, node) + ": field '" + key + "': '" + node.Scalar() + "' is not a number");
  }
  return *value;
}

double yaml_stamp(const YamlSource& source, const YAML::Node& stamp) {
  if (stamp.IsScalar()) {
    return yaml_number(source, stamp, "header.stamp");
  }
  if (!stamp.IsMap()) {
    throw InputError(where(source, stamp) + ": header.stamp must be seconds or {secs, nsecs} / {sec, nanosec}");
  }
  double seconds = 0.0;
  for (const auto& entry : stamp) {
    const std::string key = entry.first.as<std::string>();
    if (key == "secs" || key == "sec") {
      seconds += yaml_number(source, entry.second, "header.stamp." + key);
    } else if (key == "nsecs" || key == "nanosec") {
      seconds += 1e-9 * yaml_number(source, entry.second, "header.stamp." + key);
    } else {
      throw InputError(where(source, entry.first) + ": unknown field 'header.stamp." + key +
                       "' (expected secs and nsecs, or sec and nanosec)");
    }
  }
  return seconds;
}

LaserScan yaml_scan(const YamlSource& source, const YAML::Node& node) {
  if (!node.IsMap()) {
    throw InputError(where(source, node) + ": a scan must be a mapping with the sensor_msgs/LaserScan fields");
  }
  LaserScan scan;
  std::optional<double> angle_max;
  bool has_ranges = false;
  struct RequiredNumber {
    const char* key;
    double LaserScan::*field;
    bool present;
  };
  std::array<RequiredNumber, 4> required{{{"angle_min", &LaserScan::angle_min, false},
                                          {"angle_increment", &LaserScan::angle_increment, false},
                                          {"range_min", &LaserScan::range_min, false},
                                          {"range_max", &LaserScan::range_max, false}}};
  for (const auto& entry : node) {
    const std::string key = entry.first.as<std::string>();
    const YAML::Node& value = entry.second;
    const auto number = std::find_if(required.begin(), required.end(), [&](const auto& r) { return key == r.key; });
    if (number != required.end()) {
      scan.*(number->field) = yaml_number(source, value, key);
      number->present = true;
    } else if (key == "angle_max") {
      angle_max = yaml_number(source, value, key);
    } else if (key == "stamp") {
      scan.stamp = yaml_number(source, value, key);
    } else if (key == "ranges") {
      if (!value.IsSequence()) {
        throw InputError(where(source, value) + ": field 'ranges' must be a list of numbers");
      }
      scan.ranges.reserve(value.size());
      for (std::size_t i = 0; i < value.size(); ++i) {
        scan.ranges.push_back(yaml_number(source, value[i], "ranges[" + std::to_string(i) + "]"));
      }
      has_ranges = true;
    } else if (key == "header") {
      if (!value.IsMap()) {
        throw InputError(where(source, value) + ": field 'header' must be a mapping");
      }
      for (const auto& header_entry : value) {
        const std::string header_key = header_entry.first.as<std::string>();
        if (header_key == "stamp") {
          scan.stamp = yaml_stamp(source, header_entry.second);
        } else if (header_key != "seq" && header_key != "frame_id") {
          throw InputError(where(source, header_entry.first) + ": unknown field 'header." + header_key +
                           "' (expected stamp, seq, frame_id)");
        }
      }
    } else if (key != "time_increment" && key != "scan_time" && key != "intensities") {
      throw InputError(where(source, entry.first) + ": unknown field '" + key +
                       "' (sensor_msgs/LaserScan fields: header, angle_min, angle_max, angle_increment, "
                       "time_increment, scan_time, range_min, range_max, ranges, intensities; or stamp)");
    }
  }
  for (const RequiredNumber& number_field : required) {
    if (!number_field.present) {
      throw InputError(where(source, node) + ": the scan has no field '" + number_field.key + "'");
    }
  }
  if (!has_ranges) {
    throw InputError(where(source, node) + ": the scan has no field 'ranges'");
  }
  validate_at(scan, where(source, node));
  if (angle_max) {
    const double last_beam = scan.angle_max();
    if (std::abs(*angle_max - last_beam) > scan.angle_increment) {
      std::ostringstream message;
      message << where(source, node) << ": angle_max " << *angle_max << " rad disagrees with angle_min + (n − 1) · "
              << "angle_increment = " << last_beam << " rad for n = " << scan.ranges.size()
              << " ranges (truncated ranges, or a wrong increment?)";
      throw InputError(message.str());
    }
  }
  return scan;
}

}  // namespace

std::vector<LaserScan> parse_scan_csv(std::string_view text, std::string_view source) {
  std::vector<LaserScan> scans;
  std::size_t line_number = 0;
  std::size_t first_scan_line = 0;
  while (!text.empty()) {
    const std::size_t newline = text.find('\n');
    std::string_view line = text.substr(0, newline);
    text.remove_prefix(newline == std::string_view::npos ? text.size() : newline + 1);
    ++line_number;
    line = trim(line);
    if (line.empty() || line.front() == '#') {
      continue;
    }
    const std::string at = std::string(source) + ":" + std::to_string(line_number);
    std::vector<double> values;
    std::size_t field = 0;
    while (true) {
      const std::size_t comma = line.find(',');
      const std::string_view cell = line.substr(0, comma);
      const auto value = parse_number(cell);
      if (!value) {
        if (field == 0 && scans.empty() && lower(trim(cell)) == "stamp") {
          values.clear();  // a header row
          break;
        }
        throw InputError(at + ": field " + std::to_string(field + 1) + " (" + csv_field_name(field) + ") " +
                         (trim(cell).empty() ? std::string("is empty") : "'" + std::string(trim(cell)) + "' is not a number"));
      }
      values.push_back(*value);
      ++field;
      if (comma == std::string_view::npos) {
        break;
      }
      line.remove_prefix(comma + 1);
    }
    if (values.empty()) {
      continue;
    }
    if (values.size() < kCsvHeader.size() + 1) {
      throw InputError(at + ": " + std::to_string(values.size()) +
                       " fields; a scan line needs stamp, angle_min, angle_increment, range_min, range_max and at "
                       "least one range");
    }
    LaserScan scan{values[0], values[1], values[2], values[3], values[4],
                   std::vector<double>(values.begin() + kCsvHeader.size(), values.end())};
    validate_at(scan, at);
    if (!scans.empty() && scan.ranges.size() != scans.front().ranges.size()) {
      throw InputError(at + ": " + std::to_string(scan.ranges.size()) + " ranges, but the first scan (line " +
                       std::to_string(first_scan_line) + ") has " + std::to_string(scans.front().ranges.size()) +
                       " (a truncated line? one file holds the scans of one laser)");
    }
    if (scans.empty()) {
      first_scan_line = line_number;
    }
    scans.push_back(std::move(scan));
  }
  return scans;
}

std::vector<LaserScan> parse_scan_yaml(std::string_view text, std::string_view source) {
  std::vector<LaserScan> scans;
  for (const YamlDocument& document : yaml_documents(text)) {
    const YamlSource in_document{source, document.first_line};
    YAML::Node root;
    try {
      root = YAML::Load(document.text);
    } catch (const YAML::Exception& error) {
      throw InputError(where(in_document, error.mark) + ": not valid YAML (" + error.msg + ")");
    }
    try {
      if (root.IsNull()) {
        continue;  // an empty document, as after rostopic echo's final ---
      }
      if (root.IsSequence()) {
        for (const YAML::Node& item : root) {
          scans.push_back(yaml_scan(in_document, item));
        }
      } else {
        scans.push_back(yaml_scan(in_document, root));
      }
    } catch (const YAML::Exception& error) {  // a key that is not a string, say
      throw InputError(where(in_document, error.mark) + ": " + error.msg);
    }
  }
  return scans;
}

std::vector<LaserScan> read_scan_file(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    throw InputError("cannot read scan file " + path.string() + " (does it exist?)");
  }
  std::ostringstream contents;
  contents << file.rdbuf();
  const std::string extension = lower(path.extension().string());
  std::vector<LaserScan> scans;
  if (extension == ".csv") {
    scans = parse_scan_csv(contents.str(), path.string());
  } else if (extension == ".yaml" || extension == ".yml") {
    scans = parse_scan_yaml(contents.str(), path.string());
  } else {
    throw InputError("scan file " + path.string() + ": unknown extension '" + extension +
                     "' (use .csv or .yaml / .yml)");
  }
  if (scans.empty()) {
    throw InputError("scan file " + path.string() + " holds no scan");
  }
  return scans;
}

void write_scan_csv(std::ostream& out, std::span<const LaserScan> scans) {
  const auto flags = out.flags();
  const auto precision = out.precision();
  out << "# stamp, angle_min, angle_increment, range_min, range_max, ranges...\n";
  out << std::setprecision(17);
  const auto write = [&](double value) {
    if (std::isnan(value)) {
      out << "nan";
    } else if (std::isinf(value)) {
      out << (value > 0.0 ? "inf" : "-inf");
    } else {
      out << value;
    }
  };
  for (const LaserScan& scan : scans) {
    for (const double value : {scan.stamp, scan.angle_min, scan.angle_increment, scan.range_min, scan.range_max}) {
      write(value);
      out << ',';
    }
    for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
      write(scan.ranges[i]);
      out << (i + 1 < scan.ranges.size() ? ',' : '\n');
    }
  }
  out.flags(flags);
  out.precision(precision);
}

}  // namespace vsnav::laser
