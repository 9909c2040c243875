#pragma once
// Reads newline-terminated lines from a file descriptor with a bound on line length: a
// longer line is reported once and skipped up to its newline, never buffered whole.

#include <cstddef>
#include <string>

namespace eros::evaluator {

class LineReader {
 public:
  LineReader(int fd, std::size_t max_line_bytes) : fd_(fd), max_(max_line_bytes) {}
  enum class Status { line, too_long, eof, error, timeout };
  /// The next line (without its newline or a trailing '\r'); waits at most `timeout_ms`.
  Status next(std::string& line, int timeout_ms);

 private:
  int fd_;
  std::size_t max_;
  std::string buffer_;
  std::size_t start_ = 0;    ///< where the unread part of buffer_ begins
  bool discarding_ = false;  ///< inside a too-long line: drop bytes up to its newline
  bool eof_ = false;
};

}  // namespace eros::evaluator
