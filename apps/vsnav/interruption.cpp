#include "interruption.hpp"

#include <csignal>

namespace vsnav::cli {

namespace {

// Only a lock-free flag may be touched by a signal handler.
volatile std::sig_atomic_t g_signal = 0;

using Handler = void (*)(int);
Handler g_previous_int = SIG_DFL;
Handler g_previous_term = SIG_DFL;

extern "C" void on_stop_signal(int signal) {
  g_signal = signal;
  // A second signal ends the process: whoever presses Ctrl-C twice means it.
  std::signal(signal, SIG_DFL);
}

}  // namespace

Interruption::Interruption() {
  g_signal = 0;
  g_previous_int = std::signal(SIGINT, on_stop_signal);
  g_previous_term = std::signal(SIGTERM, on_stop_signal);
}

Interruption::~Interruption() {
  std::signal(SIGINT, g_previous_int == SIG_ERR ? SIG_DFL : g_previous_int);
  std::signal(SIGTERM, g_previous_term == SIG_ERR ? SIG_DFL : g_previous_term);
}

bool Interruption::requested() { return g_signal != 0; }

int Interruption::signal_number() { return g_signal; }

const char* Interruption::signal_name() {
  switch (g_signal) {
    case SIGINT:
      return "SIGINT";
    case SIGTERM:
      return "SIGTERM";
    default:
      return "no signal";
  }
}

int Interruption::exit_code() { return 128 + g_signal; }

}  // namespace vsnav::cli
