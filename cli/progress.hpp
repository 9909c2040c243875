#pragma once
// Progress on stderr for long commands (evolve, bench): one line that refreshes in place on a
// terminal; under a log or a batch job, a plain line at most every `every_s` seconds (and
// whenever a caller forces one: the first and the last). Never on stdout: the results stay
// clean JSON lines.

#include <chrono>
#include <string>

namespace eros::cli {

/// "H:MM:SS".
std::string duration_text(double seconds);

class ProgressLine {
 public:
  /// `prefix` starts every line ("eros bench"); `quiet` silences it all.
  ProgressLine(std::string prefix, bool quiet, double every_s);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  /// Shows `text`; off a terminal only if `every_s` has passed since the last line, or `force`.
  void show(const std::string& text, bool force = false);
  /// Seconds since construction.
  double elapsed_s() const;

 private:
  std::string prefix_;
  bool quiet_, terminal_;
  double every_s_;
  double last_line_s_ = -1;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace eros::cli
