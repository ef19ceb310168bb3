// Progress of long work on stderr (DESIGN.md: a progress bar on a terminal, plain lines otherwise, so that logs
// and CI output stay readable). Hand-written because it is a few lines: a dependency would be larger than it.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace vsnav::cli {

class Progress {
 public:
  /// `label` starts every plain line ("batch", "run"); `enabled` false (--quiet) shows nothing.
  Progress(std::string label, bool enabled = true);

  /// Counted work: the bar with "done/total what" on a terminal, a plain line "label: done/total what"
  /// otherwise.
  void count(std::size_t done, std::size_t total, const std::string& what);
  /// Work measured by a fraction in [0, 1]: the bar with `status` on a terminal (redrawn at most 10 times a
  /// second), nothing otherwise (use note for lines that logs should have).
  void status(double fraction, const std::string& status);
  /// A line for every reader: above the bar on a terminal, plain otherwise.
  void note(const std::string& line);
  /// Ends the bar's line on a terminal.
  void finish();

 private:
  void draw(double fraction, const std::string& text);
  void clear_bar();

  std::string label_;
  bool enabled_;
  bool terminal_;
  bool bar_shown_ = false;
  std::chrono::steady_clock::time_point last_draw_{};
};

}  // namespace vsnav::cli
