// The command-line parser of `vsnav` (apps/vsnav: configure_app, the same application main() parses with)
// on arbitrary arguments, NUL-separated in the input. Parsing either selects a command or throws CLI11's
// ParseError (which main turns into exit 2 with a message); the selected action is not run: running
// missions is the other harnesses' and the CLI tests' business.
//
// The application is built once per 10 000 inputs (building its eight subcommands was most of an input's time) and
// parsed again for every input: CLI11 supports parsing more than once (App::clear forgets every result, and
// parse clears a parsed app itself), and what parsing decides depends only on the arguments (the validators
// and option counts; the values bound to the commands' option structs are written, never read, while parsing).
// The rebuild bounds one thing clear() keeps: CLI11 2.1's record of the parse order (App::parse_order, which
// nothing reads) grows by every option parsed.

#include <CLI/CLI.hpp>
#include <memory>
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
  struct Parser {
    CLI::App app{vsnav::cli::kAppDescription, "vsnav"};
    vsnav::cli::Dispatch dispatch;
    Parser() { vsnav::cli::configure_app(app, dispatch); }
  };
  static std::unique_ptr<Parser> parser;
  static int parses = 0;
  if (parses++ % 10'000 == 0) {
    parser = std::make_unique<Parser>();
  }
  CLI::App& app = parser->app;
  app.clear();
  parser->dispatch.action = nullptr;
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
  } catch (const CLI::ParseError&) {
  }
  return 0;
}
