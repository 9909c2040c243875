#pragma once
// The trace of an episode: a header line (joints, links and their collision shapes, sole
// sensors, key-point names, the SLS's initial weights, the terrain), one JSON line per
// control tick, read from the episode's data after step_control, and a closing line with
// the episode's result (scripts/plot_episode.py draws Figs. 9–13 from it, scripts/replay.py
// shows it in 3D; docs/events.md lists the fields).

#include <cstdint>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "evaluator/episode/episode.hpp"

namespace eros::evaluator {

/// A point fixed in one link (its frame), for stick figures: hips, knees, toes, hands...
struct KeyPoint {
  std::string name;
  int link;
  Eigen::Vector3d offset_m;
};
std::vector<KeyPoint> key_points(const robot_model::RobotModel& model);

/// A trace line could not be written (a full disk, say); the lines before it are complete.
class TraceWriteFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class TraceWriter {
 public:
  /// Writes the header to `out`; `model` and `out` must outlive the writer. Every line is
  /// flushed and checked: a failed write throws TraceWriteFailed.
  TraceWriter(std::ostream& out, const EpisodeModel& model);
  /// One line: the tick step_control has just prepared.
  void tick(const EpisodeData& data);
  /// The closing line: {"event": "trace_result", ...result} (the fields of `eros eval`).
  void finish(const nlohmann::json& result);
  /// Bytes and lines written and flushed in full so far (a file cut after a failure can be
  /// truncated to these).
  std::uint64_t complete_bytes() const { return complete_bytes_; }
  long complete_lines() const { return complete_lines_; }

 private:
  void write_line(const std::string& line);

  std::ostream& out_;
  std::uint64_t complete_bytes_ = 0;
  long complete_lines_ = 0;
  const EpisodeModel& model_;
  std::vector<KeyPoint> points_;
};

}  // namespace eros::evaluator
