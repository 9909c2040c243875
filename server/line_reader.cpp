#include "server/line_reader.hpp"

#include <poll.h>
#include <unistd.h>

#include <cerrno>

namespace eros::server {

LineReader::Status LineReader::next(std::string& line, int timeout_ms) {
  for (;;) {
    const std::size_t newline = buffer_.find('\n');
    if (newline != std::string::npos) {
      const bool skip = discarding_;
      discarding_ = false;
      if (skip || newline > max_) {
        buffer_.erase(0, newline + 1);
        if (skip) continue;
        return Status::too_long;
      }
      line.assign(buffer_, 0, newline);
      buffer_.erase(0, newline + 1);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      return Status::line;
    }
    if (discarding_) buffer_.clear();
    if (buffer_.size() > max_) {
      buffer_.clear();
      discarding_ = true;
      return Status::too_long;
    }
    if (eof_) {
      if (buffer_.empty() || discarding_) return Status::eof;
      line.swap(buffer_);  // a last line without its newline
      buffer_.clear();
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

}  // namespace eros::server
