#include "evaluator/server/line_reader.hpp"

#include <poll.h>
#include <unistd.h>

#include <cerrno>

namespace eros::evaluator {

LineReader::Status LineReader::next(std::string& line, int timeout_ms) {
  for (;;) {
    const std::size_t newline = buffer_.find('\n', start_);
    if (newline != std::string::npos) {
      const std::size_t begin = start_;
      start_ = newline + 1;
      const bool skip = discarding_;
      discarding_ = false;
      std::size_t end = newline;
      if (end > begin && buffer_[end - 1] == '\r') --end;  // CRLF: the '\r' is not part of the line
      if (skip) continue;
      if (end - begin > max_) return Status::too_long;
      line.assign(buffer_, begin, end - begin);
      return Status::line;
    }
    // Drop what has been consumed (rarely, so that many short lines stay linear).
    if (start_ > 0 && (start_ >= buffer_.size() || start_ > 65536)) {
      buffer_.erase(0, start_);
      start_ = 0;
    }
    if (discarding_) {
      buffer_.clear();
      start_ = 0;
    }
    if (buffer_.size() - start_ > max_ + 1) {  // + 1: a trailing '\r' may still belong to a CRLF
      buffer_.clear();
      start_ = 0;
      discarding_ = true;
      return Status::too_long;
    }
    if (eof_) {
      if (buffer_.size() == start_ || discarding_) return Status::eof;
      line.assign(buffer_, start_, std::string::npos);  // a last line without its newline
      buffer_.clear();
      start_ = 0;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (line.size() > max_) return Status::too_long;
      return Status::line;
    }
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, timeout_ms);
    if (ready == 0) return Status::timeout;
    if (ready < 0) {
      if (errno == EINTR) return Status::timeout;
      return Status::error;
    }
    char chunk[65536];
    const ssize_t n = ::read(fd_, chunk, sizeof chunk);
    if (n == 0) {
      eof_ = true;
    } else if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      if (errno == ECONNRESET) {
        eof_ = true;
        continue;
      }
      return Status::error;
    } else {
      buffer_.append(chunk, static_cast<std::size_t>(n));
    }
  }
}

}  // namespace eros::evaluator
