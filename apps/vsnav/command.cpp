#include "command.hpp"

#include <exception>
#include <iostream>

#include "vsnav/error.hpp"

namespace vsnav::cli {

int run_action(const std::function<int()>& action) {
  try {
    return action();
  } catch (const ConfigError& e) {
    std::cerr << "vsnav: " << e.what() << "\n";
    return kExitUsage;
  } catch (const InputError& e) {
    std::cerr << "vsnav: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "vsnav: internal error: " << e.what()
              << "\nThis is a bug in vsnav; please report it with the command line that caused it.\n";
    return kExitInternal;
  }
}

}  // namespace vsnav::cli
