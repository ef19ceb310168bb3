// The command-line parser of `vsnav` (apps/vsnav: configure_app, the same application main() parses with)
// on arbitrary arguments, NUL-separated in the input. Parsing either selects a command or throws CLI11's
// ParseError (which main turns into exit 2 with a message); the selected action is not run: running
// missions is the other harnesses' and the CLI tests' business.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "commands.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> arguments{"vsnav"};
  const std::string text = vsnav::fuzz::as_text(data, size);
  for (std::size_t start = 0; start <= text.size() && arguments.size() < 64;) {
    const auto end = std::min(text.find('\0', start), text.size());
    arguments.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  std::vector<char*> argv;
  for (auto& argument : arguments) {
    argv.push_back(argument.data());
  }
  CLI::App app{vsnav::cli::kAppDescription, "vsnav"};
  vsnav::cli::Dispatch dispatch;
  vsnav::cli::configure_app(app, dispatch);
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError&) {
  }
  return 0;
}
