#include "progress.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <utility>

namespace vsnav::cli {

namespace {
constexpr int kBarWidth = 30;
constexpr auto kRedrawInterval = std::chrono::milliseconds(100);
}  // namespace

Progress::Progress(std::string label, bool enabled)
    : label_(std::move(label)), enabled_(enabled), terminal_(isatty(STDERR_FILENO) != 0) {}

void Progress::draw(double fraction, const std::string& text) {
  const double clamped = std::clamp(fraction, 0.0, 1.0);
  const int filled = static_cast<int>(clamped * kBarWidth + 0.5);
  std::fprintf(stderr, "\r[%s%s] %-60.60s", std::string(static_cast<std::size_t>(filled), '#').c_str(),
               std::string(static_cast<std::size_t>(kBarWidth - filled), ' ').c_str(), text.c_str());
  std::fflush(stderr);
  bar_shown_ = true;
  last_draw_ = std::chrono::steady_clock::now();
}

void Progress::clear_bar() {
  if (bar_shown_) {
    std::fprintf(stderr, "\r%*s\r", kBarWidth + 63, "");
    bar_shown_ = false;
  }
}

void Progress::count(std::size_t done, std::size_t total, const std::string& what) {
  if (!enabled_) {
    return;
  }
  const std::string text = std::to_string(done) + "/" + std::to_string(total) + " " + what;
  if (terminal_) {
    draw(total > 0 ? static_cast<double>(done) / static_cast<double>(total) : 1.0, text);
    if (done == total) {
      finish();
    }
  } else {
    std::fprintf(stderr, "%s: %s\n", label_.c_str(), text.c_str());
  }
}

void Progress::status(double fraction, const std::string& status) {
  if (!enabled_ || !terminal_ || std::chrono::steady_clock::now() - last_draw_ < kRedrawInterval) {
    return;
  }
  draw(fraction, status);
}

void Progress::note(const std::string& line) {
  if (!enabled_) {
    return;
  }
  clear_bar();
  std::fprintf(stderr, "%s: %s\n", label_.c_str(), line.c_str());
}

void Progress::finish() {
  if (enabled_ && terminal_ && bar_shown_) {
    std::fprintf(stderr, "\n");
    bar_shown_ = false;
  }
}

}  // namespace vsnav::cli
