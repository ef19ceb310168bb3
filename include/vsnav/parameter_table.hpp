#pragma once

// One binding per parameter: its key path, the field it sets, its range, its unit and what it means, declared
// once by the module that owns the parameter. The same table sets a value from text (a YAML file, `--set`),
// checks every value against its range (a ConfigError naming the key path), lists the keys and writes the docs'
// parameter tables (`vsnav config --markdown`), the defaults read from a default-built parameter struct. A table
// takes another module's table under a prefix (`include`), so that key paths compose instead of being rewritten.

#include <algorithm>
#include <charconv>
#include <cctype>
#include <cmath>
#include <functional>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "vsnav/error.hpp"
#include "vsnav/parameter_checks.hpp"

namespace vsnav {

/// The values a number may take; a value that is not finite is never inside.
class Range {
 public:
  static Range any() { return {Kind::any, 0.0, 0.0}; }
  static Range positive() { return {Kind::positive, 0.0, 0.0}; }
  static Range non_negative() { return {Kind::non_negative, 0.0, 0.0}; }
  static Range at_least(double lo) { return {Kind::at_least, lo, 0.0}; }
  static Range closed(double lo, double hi) { return {Kind::closed, lo, hi}; }
  static Range left_open(double lo, double hi) { return {Kind::left_open, lo, hi}; }
  static Range right_open(double lo, double hi) { return {Kind::right_open, lo, hi}; }
  static Range open(double lo, double hi) { return {Kind::open, lo, hi}; }
  /// 0 (a feature switched off) or at least `lo`.
  static Range zero_or_at_least(double lo) { return {Kind::zero_or_at_least, lo, 0.0}; }

  bool contains(double value) const {
    if (!std::isfinite(value)) {
      return false;
    }
    switch (kind_) {
      case Kind::any:
        return true;
      case Kind::positive:
        return value > 0.0;
      case Kind::non_negative:
        return value >= 0.0;
      case Kind::at_least:
        return value >= lo_;
      case Kind::closed:
        return value >= lo_ && value <= hi_;
      case Kind::left_open:
        return value > lo_ && value <= hi_;
      case Kind::right_open:
        return value >= lo_ && value < hi_;
      case Kind::open:
        return value > lo_ && value < hi_;
      case Kind::zero_or_at_least:
        return value == 0.0 || value >= lo_;
    }
    return false;
  }

  /// Throws ConfigError (`root.key: must be …, got …`) for a value outside; a unit of a name ("m", "rad/s")
  /// goes into the message.
  void check(double value, std::string_view root, std::string_view key, std::string_view unit) const {
    if (!contains(value)) {
      std::string problem = "must be ";
      problem += describe();
      if (!unit.empty() && std::isalpha(static_cast<unsigned char>(unit.front()))) {  // not "1", "1/m"
        problem += ' ';
        problem += unit;
      }
      problem += " (got ";
      problem += format_number(value);
      problem += ')';
      throw ConfigError(join_key(root, key), problem);
    }
  }

  /// For people and the docs: "> 0", ">= 0", ">= 2", "in [0, 1]", "in (0, 1]", "in [0, 1)", "in (0, 1)", "finite".
  std::string describe() const {
    switch (kind_) {
      case Kind::any:
        return "finite";
      case Kind::positive:
        return "> 0";
      case Kind::non_negative:
        return ">= 0";
      case Kind::at_least:
        return ">= " + format_number(lo_);
      case Kind::closed:
        return "in [" + format_number(lo_) + ", " + format_number(hi_) + "]";
      case Kind::left_open:
        return "in (" + format_number(lo_) + ", " + format_number(hi_) + "]";
      case Kind::right_open:
        return "in [" + format_number(lo_) + ", " + format_number(hi_) + ")";
      case Kind::open:
        return "in (" + format_number(lo_) + ", " + format_number(hi_) + ")";
      case Kind::zero_or_at_least:
        return "0 or >= " + format_number(lo_);
    }
    return "";
  }

 private:
  enum class Kind { any, positive, non_negative, at_least, closed, left_open, right_open, open, zero_or_at_least };
  Range(Kind kind, double lo, double hi) : kind_(kind), lo_(lo), hi_(hi) {}

  Kind kind_;
  double lo_;
  double hi_;
};

/// One value given as text, with the key path it was given for (the messages name it).
class ParameterText {
 public:
  ParameterText(std::string key_path, std::string_view value) : key_path_(std::move(key_path)), value_(value) {}

  const std::string& key_path() const { return key_path_; }
  std::string text() const { return std::string(value_); }

  double number() const { return number_of(value_); }

  /// A whole number that the integer type of the field holds, in [lowest, highest].
  double whole(double lowest, double highest) const {
    const double value = number();
    if (value != std::floor(value) || value < lowest || value > highest) {
      throw ConfigError(key_path_, "must be a whole number (got " + std::string(value_) + ")");
    }
    return value;
  }

  bool boolean() const {
    if (value_ == "true") {
      return true;
    }
    if (value_ == "false") {
      return false;
    }
    throw ConfigError(key_path_, "must be true or false (got '" + std::string(value_) + "')");
  }

  /// A list of numbers: "a, b, …", optionally in brackets (a YAML sequence arrives joined by commas).
  std::vector<double> numbers() const {
    std::string_view list = value_;
    if (list.size() >= 2 && list.front() == '[' && list.back() == ']') {
      list = list.substr(1, list.size() - 2);
    }
    std::vector<double> result;
    while (!list.empty()) {
      const std::size_t comma = list.find(',');
      std::string_view item = list.substr(0, comma);
      while (!item.empty() && item.front() == ' ') {
        item.remove_prefix(1);
      }
      while (!item.empty() && item.back() == ' ') {
        item.remove_suffix(1);
      }
      result.push_back(number_of(item));
      if (comma == std::string_view::npos) {
        break;
      }
      list.remove_prefix(comma + 1);
    }
    if (result.empty()) {
      throw ConfigError(key_path_, "expected a list of numbers, e.g. [1.0, 0.8] (got '" + std::string(value_) + "')");
    }
    return result;
  }

 private:
  double number_of(std::string_view text) const {
    double result = 0.0;
    const char* begin = text.data();
    const char* end = text.data() + text.size();
    if (!text.empty() && *begin == '+') {
      ++begin;
    }
    const auto [stop, error] = std::from_chars(begin, end, result);
    if (text.empty() || error != std::errc() || stop != end) {
      throw ConfigError(key_path_, "'" + std::string(text) + "' is not a number");
    }
    return result;
  }

  std::string key_path_;
  std::string_view value_;
};

/// One parameter of a `Params` struct.
template <typename Params>
struct ParameterBinding {
  std::string key;      //!< dotted, relative to the table's root
  std::string unit;     //!< "m", "rad/s", "1" for a ratio or a count, "" for names and switches
  std::string range;    //!< the values it takes, for people ("> 0", "in [0, 1]", "escape or straight-line")
  std::string meaning;  //!< one line
  bool list = false;    //!< the value is a list of numbers (a YAML sequence)
  std::function<void(Params&, const ParameterText&)> set;
  std::function<std::string(const Params&)> show;  //!< the value as a user writes it
  /// Throws ConfigError naming `root.key` for a value out of its range; empty when every value is allowed.
  std::function<void(const Params&, std::string_view root, std::string_view key)> check;
};

/// The parameters of a `Params` struct. A field is given as a callable that returns a reference to it for both
/// `Params&` and `const Params&`: a generic lambda, `[](auto& p) -> auto& { return p.merge.small_gap_distance; }`.
template <typename Params>
class ParameterTable {
 public:
  using Binding = ParameterBinding<Params>;

  /// A real number in `range`, with its unit ("1" for a ratio).
  template <typename Field>
  ParameterTable& number(std::string key, Field field, Range range, std::string unit, std::string meaning) {
    const std::string unit_text = unit;
    return add({std::move(key), std::move(unit), range.describe(), std::move(meaning), false,
                [field](Params& p, const ParameterText& v) { field(p) = v.number(); },
                [field](const Params& p) { return format_number(field(p)); },
                [field, range, unit_text](const Params& p, std::string_view root, std::string_view name) {
                  range.check(field(p), root, name, unit_text);
                }});
  }

  /// A whole number (a count, an iteration budget) in `range`.
  template <typename Field>
  ParameterTable& whole(std::string key, Field field, Range range, std::string meaning) {
    return add({std::move(key), "1", "whole, " + range.describe(), std::move(meaning), false,
                [field](Params& p, const ParameterText& v) {
                  using Value = std::remove_reference_t<decltype(field(p))>;
                  const double lowest = std::numeric_limits<Value>::lowest();
                  const double highest =
                      std::min(static_cast<double>(std::numeric_limits<Value>::max()), 9007199254740992.0);  // 2⁵³
                  field(p) = static_cast<Value>(v.whole(lowest, highest));
                },
                [field](const Params& p) { return std::to_string(field(p)); },
                [field, range](const Params& p, std::string_view root, std::string_view name) {
                  range.check(static_cast<double>(field(p)), root, name, "");
                }});
  }

  /// true or false.
  template <typename Field>
  ParameterTable& flag(std::string key, Field field, std::string meaning) {
    return add({std::move(key), "", "true or false", std::move(meaning), false,
                [field](Params& p, const ParameterText& v) { field(p) = v.boolean(); },
                [field](const Params& p) { return std::string(field(p) ? "true" : "false"); }, {}});
  }

  /// One of a set of names: `from_name(text, key_path)` throws ConfigError for an unknown one, `to_name(value)`
  /// gives a value's name; `names` lists them for people.
  template <typename Field, typename FromName, typename ToName>
  ParameterTable& choice(std::string key, Field field, FromName from_name, ToName to_name, std::string names,
                         std::string meaning) {
    return add({std::move(key), "", std::move(names), std::move(meaning), false,
                [field, from_name](Params& p, const ParameterText& v) { field(p) = from_name(v.text(), v.key_path()); },
                [field, to_name](const Params& p) { return std::string(to_name(field(p))); }, {}});
  }

  /// A name checked where it is used (a law, a feature type): `names` says which for people.
  template <typename Field>
  ParameterTable& name(std::string key, Field field, std::string names, std::string meaning) {
    return add({std::move(key), "", std::move(names), std::move(meaning), false,
                [field](Params& p, const ParameterText& v) { field(p) = v.text(); },
                [field](const Params& p) { return std::string(field(p)); }, {}});
  }

  /// A list of numbers, each in `each`.
  template <typename Field>
  ParameterTable& numbers(std::string key, Field field, Range each, std::string unit, std::string meaning) {
    const std::string unit_text = unit;
    return add({std::move(key), std::move(unit), "a list, each " + each.describe(), std::move(meaning), true,
                [field](Params& p, const ParameterText& v) { field(p) = v.numbers(); },
                [field](const Params& p) {
                  std::string shown;
                  for (const double value : field(p)) {
                    shown += (shown.empty() ? "[" : ", ") + format_number(value);
                  }
                  return shown + "]";
                },
                [field, each, unit_text](const Params& p, std::string_view root, std::string_view name) {
                  if (field(p).empty()) {
                    throw ConfigError(join_key(root, name), "must hold at least one value");
                  }
                  for (const double value : field(p)) {
                    each.check(value, root, name, unit_text);
                  }
                }});
  }

  /// A condition between parameters (d₊ > d₀): `check(params, root)` throws ConfigError naming `root.<key>`.
  ParameterTable& rule(std::function<void(const Params&, std::string_view root)> check) {
    rules_.push_back(std::move(check));
    return *this;
  }

  /// Every parameter and rule of `table` (another module's), under `prefix`, for the sub-struct `field` returns;
  /// but the keys in the sections of `left_out` (parameters that this struct sets itself).
  template <typename Sub, typename Field>
  ParameterTable& include(const std::string& prefix, Field field, const ParameterTable<Sub>& table,
                          const std::vector<std::string>& left_out = {}) {
    for (const auto& sub_rule : table.rules()) {
      rules_.push_back([field, prefix, sub_rule](const Params& p, std::string_view root) {
        sub_rule(field(p), prefix.empty() ? std::string(root) : join_key(root, prefix));
      });
    }
    for (const ParameterBinding<Sub>& sub : table.bindings()) {
      const auto holds_key = [&sub](const std::string& section) {
        return ParameterTable<Sub>::in_section(sub.key, section);
      };
      if (std::any_of(left_out.begin(), left_out.end(), holds_key)) {
        continue;
      }
      add({join_key(prefix, sub.key), sub.unit, sub.range, sub.meaning, sub.list,
           [field, set = sub.set](Params& p, const ParameterText& v) { set(field(p), v); },
           [field, show = sub.show](const Params& p) { return show(field(p)); },
           sub.check ? std::function<void(const Params&, std::string_view, std::string_view)>(
                           [field, check = sub.check](const Params& p, std::string_view root, std::string_view name) {
                             check(field(p), root, name);
                           })
                     : nullptr});
    }
    return *this;
  }

  const std::vector<Binding>& bindings() const { return bindings_; }
  const std::vector<std::function<void(const Params&, std::string_view)>>& rules() const { return rules_; }

  const Binding* find(std::string_view key) const {
    for (const Binding& binding : bindings_) {
      if (binding.key == key) {
        return &binding;
      }
    }
    return nullptr;
  }

  /// Sets `key` from text; `root` prefixes the key path of the messages. Throws ConfigError for an unknown key
  /// (naming the known ones near it) and a value that does not parse; ranges are checked by validate().
  void set(Params& params, std::string_view key, std::string_view value, std::string_view root) const {
    const Binding* binding = find(key);
    if (!binding) {
      throw ConfigError(join_key(root, key), "unknown parameter (" + known_near(key) + ")");
    }
    binding->set(params, ParameterText(join_key(root, key), value));
  }

  /// Checks every value against its range, in the table's order, then the rules; `root` prefixes the key paths.
  void validate(const Params& params, std::string_view root) const {
    for (const Binding& binding : bindings_) {
      if (binding.check) {
        binding.check(params, root, binding.key);
      }
    }
    for (const auto& check : rules_) {
      check(params, root);
    }
  }

  std::vector<std::string> keys() const {
    std::vector<std::string> keys;
    for (const Binding& binding : bindings_) {
      keys.push_back(binding.key);
    }
    return keys;
  }

  /// Whether `key` lies in `section` ("" holds every key): `avoidance` holds `avoidance.d0`, not `avoidance_x`.
  static bool in_section(std::string_view key, std::string_view section) {
    return section.empty() ||
           (key.starts_with(section) && (key.size() == section.size() || key[section.size()] == '.'));
  }

  /// The docs' table of the keys under `section` ("" for all): key (with `root`), default, unit, range, meaning.
  std::string markdown(std::string_view root, std::string_view section = "") const {
    return markdown(Params{}, root, section, "default");
  }

  /// The same table with the values of `values`, their column headed `value_label`.
  std::string markdown(const Params& values, std::string_view root, std::string_view section,
                       std::string_view value_label) const {
    std::string table =
        "| key | " + std::string(value_label) + " | unit | range | meaning |\n| --- | --- | --- | --- | --- |\n";
    for (const Binding& binding : bindings_) {
      if (in_section(binding.key, section)) {
        table += "| `" + join_key(root, binding.key) + "` | " + binding.show(values) + " | " +
                 (binding.unit.empty() ? "—" : binding.unit) + " | " + binding.range + " | " + binding.meaning + " |\n";
      }
    }
    return table;
  }

 private:
  ParameterTable& add(Binding binding) {
    bindings_.push_back(std::move(binding));
    return *this;
  }

  // "known keys: …" of the section of `key`, or "known sections: …" when there is none.
  std::string known_near(std::string_view key) const {
    const std::string_view section = key.substr(0, key.find('.'));
    std::string known;
    for (const Binding& binding : bindings_) {
      const std::string& candidate = binding.key;
      if (candidate.starts_with(section) && (candidate.size() == section.size() || candidate[section.size()] == '.')) {
        known += (known.empty() ? "" : ", ") + candidate;
      }
    }
    if (!known.empty()) {
      return "known keys: " + known;
    }
    std::vector<std::string> sections;
    for (const Binding& binding : bindings_) {
      const std::string top = binding.key.substr(0, binding.key.find('.'));
      if (std::find(sections.begin(), sections.end(), top) == sections.end()) {
        sections.push_back(top);
      }
    }
    std::sort(sections.begin(), sections.end());
    for (const std::string& top : sections) {
      known += (known.empty() ? "" : ", ") + top;
    }
    return "known sections: " + known;
  }

  std::vector<Binding> bindings_;
  std::vector<std::function<void(const Params&, std::string_view)>> rules_;
};

}  // namespace vsnav
