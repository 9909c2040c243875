#include "cli/progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace eros::cli {

std::string duration_text(double seconds) {
  const long s = static_cast<long>(seconds);
  char text[32];
  std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return text;
}

ProgressLine::ProgressLine(std::string prefix, bool quiet, double every_s)
    : prefix_(std::move(prefix)), quiet_(quiet), terminal_(isatty(STDERR_FILENO) == 1), every_s_(every_s) {}

ProgressLine::~ProgressLine() {
  if (terminal_ && shown_) std::cerr << '\n';  // leave the refreshed line standing
}

double ProgressLine::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void ProgressLine::show(const std::string& text, bool force) {
  if (quiet_) return;
  const double now = elapsed_s();
  if (!terminal_ && !force && last_line_s_ >= 0 && now - last_line_s_ < every_s_) return;
  last_line_s_ = now;
  shown_ = true;
  if (terminal_)
    std::cerr << '\r' << prefix_ << ": " << text << "\033[K" << std::flush;  // erase what the last line left
  else
    std::cerr << prefix_ << ": " << text << std::endl;
}

}  // namespace eros::cli
