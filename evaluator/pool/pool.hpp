#pragma once
// A pool of worker threads that evaluate episodes. Each evaluation builds its own fresh
// Bullet world inside the worker (28 µs against a 0.4 s episode: reuse could save at most
// 0.01 %, and a fresh world is always bit-identical), so results do not depend on which
// thread ran what. Several GA runs can share one pool: a batch is any list of jobs.

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "evaluator/episode/episode.hpp"

namespace eros::evaluator {

/// One evaluation: everything it depends on (an episode is a pure function of these).
struct EvaluationJob {
  Genome genome;
  const EpisodeSettings* settings = nullptr;  ///< must outlive the batch
  bool check_cpg = false;  ///< also run the CPG check (check_cpg) where the episode runs
};

struct EvaluationOutcome {
  EpisodeResult result;
  double wall_ms = 0;
  bool cancelled = false;  ///< skipped because its batch was cancelled before it started
  std::optional<cpg::CpgOscillation> cpg;  ///< when the job asked for it and the check ran
};

class EvaluationPool {
 public:
  /// How a worker thread runs a job: by default evaluate_one on this machine; the pool on
  /// MPI runs it on another rank instead (`slot`: the worker thread's number, in [0, threads)).
  using Executor = std::function<EvaluationOutcome(int slot, const EvaluationJob& job)>;

  /// `threads` = 0 takes every hardware thread.
  EvaluationPool(const robot_model::RobotModel& model, int threads = 0, Executor executor = {});
  ~EvaluationPool();
  EvaluationPool(const EvaluationPool&) = delete;
  EvaluationPool& operator=(const EvaluationPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()); }

  /// Evaluates every job; the outcome i belongs to job i. `on_done(i, outcome)` (optional)
  /// is called as each finishes, from the calling thread, in completion order.
  /// A job that throws (a bad genome, a bug) becomes an invalid result with the worst fitness.
  /// While `*cancel` is true, jobs not yet started are skipped (outcome.cancelled); running
  /// ones finish. Several threads may call evaluate() at once: their jobs share the workers.
  std::vector<EvaluationOutcome> evaluate(const std::vector<EvaluationJob>& jobs,
                                          const std::function<void(std::size_t, const EvaluationOutcome&)>& on_done = {},
                                          const std::atomic<bool>* cancel = nullptr);

  std::size_t queue_depth() const;           ///< jobs waiting for a worker
  std::uint64_t evaluations_done() const { return evaluations_done_.load(); }  ///< since the pool started, not cancelled

  /// One job on the calling thread: what a worker does.
  static EvaluationOutcome evaluate_one(const robot_model::RobotModel& model, const EvaluationJob& job);

 private:
  struct Task {
    const EvaluationJob* job;
    std::size_t index;
    struct Batch* batch;
    const std::atomic<bool>* cancel;
  };
  void work(int slot);
  const robot_model::RobotModel& model_;
  Executor executor_;
  mutable std::mutex mutex_;
  std::atomic<std::uint64_t> evaluations_done_{0};
  std::condition_variable wake_;
  std::deque<Task> queue_;
  bool stopping_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace eros::evaluator
