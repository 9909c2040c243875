#pragma once
// The JSON-lines event log of an evolution (docs/events.md): one object per line, each
// with "event" and "schema", flushed as written.

#include <cstdint>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>


namespace eros::evaluator {

constexpr int kEventSchema = 1;

/// Fields that depend on the machine or the moment, not on the inputs: left out when two
/// event files are compared for determinism.
inline const char* const kTimingFields[] = {"wall_ms", "wall_s", "evaluations_per_s", "started_utc", "threads",
                                            "host_threads"};

class EventWriter {
 public:
  /// Opens `path` for appending after truncating it to `keep_bytes` (0: a new file).
  /// Holds an exclusive lock on `path`.lock while it lives, so that a second process
  /// cannot write the same file. Throws std::runtime_error naming the file when it cannot
  /// be opened or is locked.
  EventWriter(const std::string& path, std::uint64_t keep_bytes);
  ~EventWriter();
  EventWriter(const EventWriter&) = delete;
  EventWriter& operator=(const EventWriter&) = delete;
  EventWriter(EventWriter&& other) noexcept;
  /// Writes one event line (adds "schema") and flushes it.
  void write(nlohmann::json event);
  /// Bytes in the file after the last write.
  std::uint64_t bytes() const { return bytes_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::ofstream out_;
  std::uint64_t bytes_ = 0;
  int lock_fd_ = -1;
};

/// The current time as ISO 8601 UTC ("2026-12-13T23:06:47Z").
std::string utc_now();

/// Removes the timing fields from an event (recursively), for comparisons.
nlohmann::json without_timing(nlohmann::json event);

}  // namespace eros::evaluator
