// SIGINT and SIGTERM as requests to stop: while an Interruption is alive, the first such signal only sets a
// flag that long work polls (it then stops cleanly and writes what it has); a second one ends the process at
// once, as the default handlers would. Hand-written: a few lines of <csignal>.
#pragma once

namespace vsnav::cli {

class Interruption {
 public:
  /// Installs the handlers; the destructor puts back the ones found.
  Interruption();
  ~Interruption();
  Interruption(const Interruption&) = delete;
  Interruption& operator=(const Interruption&) = delete;

  /// A signal asked to stop.
  static bool requested();
  /// The signal that asked (SIGINT, SIGTERM), 0 for none.
  static int signal_number();
  /// "SIGINT", "SIGTERM".
  static const char* signal_name();
  /// The exit status a shell gives a process that this signal ended: 128 + the signal's number.
  static int exit_code();
};

}  // namespace vsnav::cli
