#pragma once
// The trace of an episode: a header line (joints, links, key-point names, the SLS's
// initial weights) and one JSON line per control tick, read from the episode's data after
// step_control (scripts/plot_episode.py draws Figs. 9–13 from it).

#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "evaluator/episode/episode.hpp"

namespace eros::evaluator {

/// A point fixed in one link (its frame), for stick figures: hips, knees, toes, hands...
struct KeyPoint {
  std::string name;
  int link;
  Eigen::Vector3d offset_m;
};
std::vector<KeyPoint> key_points(const robot_model::RobotModel& model);

class TraceWriter {
 public:
  /// Writes the header to `out`; `model` and `out` must outlive the writer.
  TraceWriter(std::ostream& out, const EpisodeModel& model);
  /// One line: the tick step_control has just prepared.
  void tick(const EpisodeData& data);

 private:
  std::ostream& out_;
  const EpisodeModel& model_;
  std::vector<KeyPoint> points_;
};

}  // namespace eros::evaluator
