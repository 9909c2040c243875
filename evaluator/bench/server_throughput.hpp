#pragma once
// Throughput of the server against the pool it wraps: the same batch evaluated by calling
// EvaluationPool::evaluate in process, and sent as one request through Server::serve over
// a socket (parsing, result lines, the client reading them), back to back per repeat.

#include <functional>

#include "evaluator/bench/stat.hpp"
#include "robot_model/robot_model.hpp"

namespace eros::evaluator {

struct ServerThroughputSettings {
  int evaluations = 16;           ///< genomes per batch
  double episode_seconds = 2.0;
  int threads = 0;                ///< 0: every hardware thread
  int repeats = 5;
};

struct ServerThroughput {
  int threads = 0, evaluations = 0;
  Stat in_process_eval_per_s;
  Stat server_eval_per_s;
  Stat ratio;  ///< server / in process, per repeat
};

/// `before_repeat` (may be empty) is told the repeat (from 1) about to start, and how many.
ServerThroughput measure_server_throughput(const robot_model::RobotModel& model, const ServerThroughputSettings& settings,
                                           const std::function<void(int repeat, int repeats)>& before_repeat = {});

}  // namespace eros::evaluator
