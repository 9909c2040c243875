#include "evaluator/episode/evaluate.hpp"

#include <chrono>
#include <cmath>
#include <exception>
#include <string>

#include "evaluator/episode/genome_settings.hpp"

namespace eros::evaluator {
namespace {

// What the hooks throw must reach the caller; everything else becomes an invalid result.
struct HookFailed {
  std::exception_ptr error;
};

EpisodeResult invalid_result(const EpisodeSettings& settings, const Genome& genome, std::string reason) {
  EpisodeResult result;
  result.genome = genome;
  result.valid = false;
  result.reason = std::move(reason);
  result.fitness = FitnessAccumulator::worst(settings.fitness, settings.fall.max_tilt_rad);
  return result;
}

}  // namespace

GenomeEvaluation evaluate_genome(const robot_model::RobotModel& robot, const EpisodeSettings& settings,
                                 const Genome& genome, const EvaluationHooks& hooks) {
  GenomeEvaluation out;
  const auto start = std::chrono::steady_clock::now();
  std::optional<EpisodeModel> episode;
  try {
    episode.emplace(robot, settings_for(settings, genome));  // its extra genes set their settings
    TraceSink sink;
    if (hooks.trace) {
      try {
        sink = hooks.trace(*episode);
      } catch (...) {
        throw HookFailed{std::current_exception()};
      }
    }
    const TraceSink guarded = !sink ? TraceSink{} : [&sink](const EpisodeData& data) {
      try {
        sink(data);
      } catch (...) {
        throw HookFailed{std::current_exception()};
      }
    };
    out.result = run_episode(*episode, genome, guarded);
  } catch (const HookFailed& failed) {
    std::rethrow_exception(failed.error);
  } catch (const std::exception& e) {
    out.result = invalid_result(settings, genome, std::string("evaluation failed: ") + e.what());
  }
  if (!std::isfinite(out.result.fitness.total)) {  // the measurements stay; the fitness is the worst
    out.result.valid = false;
    out.result.reason = "non-finite fitness";
    out.result.fitness = FitnessAccumulator::worst(settings.fitness, settings.fall.max_tilt_rad);
  }
  out.wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (hooks.check_cpg && episode) {  // after wall_ms: that is the episode's time
    try {
      out.cpg = check_cpg(*episode, genome);
    } catch (const std::exception&) {  // a genome the network cannot take: no check to report
    }
  }
  if (hooks.finished && episode) hooks.finished(*episode, out);
  return out;
}

}  // namespace eros::evaluator
