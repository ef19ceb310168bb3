// The command-line parser of `vsnav` (apps/vsnav: configure_app, the same application main() parses with)
// on arbitrary arguments, NUL-separated in the input. Parsing either selects a command or throws CLI11's
// ParseError (which main turns into exit 2 with a message); the selected action is not run: running
// missions is the other harnesses' and the CLI tests' business.
//
// The application is built once per process (building its eight subcommands was most of an input's time) and
// parsed again for every input: CLI11 supports parsing more than once (App::clear forgets every result, and
// parse clears a parsed app itself), and what parsing decides depends only on the arguments (the validators
// and option counts; the values bound to the commands' option structs are written, never read, while parsing).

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
  static CLI::App app{vsnav::cli::kAppDescription, "vsnav"};
  static vsnav::cli::Dispatch dispatch;
  static const bool configured = (vsnav::cli::configure_app(app, dispatch), true);
  (void)configured;
  app.clear();
  dispatch.action = nullptr;
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError&) {
  }
  return 0;
}
