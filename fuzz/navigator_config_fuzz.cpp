// The navigator's configuration (navigation/navigator_config.hpp) on arbitrary input: the text before a line
// `--set` is the `navigator:` YAML, each line after it one `--set KEY=VALUE` assignment. Either a
// configuration comes out or a ConfigError / InputError naming the key.

#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "vsnav/error.hpp"
#include "vsnav/navigation/navigator_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = vsnav::fuzz::as_text(data, size);
  const auto separator = text.find("\n--set\n");
  const std::string yaml = text.substr(0, separator);
  std::vector<std::string> assignments;
  if (separator != std::string::npos) {
    std::string rest = text.substr(separator + 7);
    for (std::size_t start = 0; start <= rest.size();) {
      const auto end = std::min(rest.find('\n', start), rest.size());
      assignments.push_back(rest.substr(start, end - start));
      start = end + 1;
    }
  }
  try {
    const auto config = vsnav::navigation::parse_navigator_config(yaml);
    (void)vsnav::navigation::apply_overrides(config, assignments);
  } catch (const vsnav::ConfigError&) {
  } catch (const vsnav::InputError&) {
  }
  return 0;
}
