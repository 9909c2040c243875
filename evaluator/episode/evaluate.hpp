#pragma once
// One genome evaluated, the one way every caller does it (the pool's workers, and through
// them evolution and the server; `eros eval`): the genome's extra genes written into their
// settings (settings_for), the episode built and run, the CPG checked beside it.

#include <functional>
#include <optional>

#include "evaluator/episode/episode.hpp"

namespace eros::evaluator {

struct GenomeEvaluation {
  EpisodeResult result;
  double wall_ms = 0;                      ///< building and running the episode (not the CPG check)
  std::optional<cpg::CpgOscillation> cpg;  ///< when asked for and the network could take the genome
};

/// What a caller adds around the evaluation; all optional.
struct EvaluationHooks {
  bool check_cpg = false;  ///< also run check_cpg (12 s of the network alone) after the episode
  /// Called once the episode's model is built, before it runs: the sink it returns sees every
  /// tick (a trace).
  std::function<TraceSink(const EpisodeModel&)> trace;
  /// Called at the end, while the model still exists (a trace's closing line).
  std::function<void(const EpisodeModel&, const GenomeEvaluation&)> finished;
};

/// Never throws for a genome or settings the episode cannot take, or a bug inside it: that
/// becomes an invalid result with the worst fitness ("evaluation failed: ..."), and so does a
/// non-finite fitness, so that an optimiser never sees a NaN. A trace that cannot be written
/// (TraceWriteFailed, from the hooks) passes through.
GenomeEvaluation evaluate_genome(const robot_model::RobotModel& robot, const EpisodeSettings& settings,
                                 const Genome& genome, const EvaluationHooks& hooks = {});

}  // namespace eros::evaluator
