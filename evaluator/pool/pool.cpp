#include "evaluator/pool/pool.hpp"

#include <algorithm>
#include <exception>

#include "evaluator/episode/evaluate.hpp"

namespace eros::evaluator {

// One evaluate() call: its outcomes and the finished indices not yet reported.
struct Batch {
  std::vector<EvaluationOutcome> outcomes;
  std::vector<std::size_t> finished;
  std::size_t remaining = 0;
  std::condition_variable done;
  std::atomic<bool> abandoned{false};  ///< the caller's callback threw: skip the rest
};

EvaluationPool::EvaluationPool(const robot_model::RobotModel& model, int threads, Executor executor)
    : model_(model), executor_(std::move(executor)) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (int t = 0; t < threads; ++t) workers_.emplace_back([this, t] { work(t); });
}

EvaluationPool::~EvaluationPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& w : workers_) w.join();
}

EvaluationOutcome EvaluationPool::evaluate_one(const robot_model::RobotModel& model, const EvaluationJob& job) {
  EvaluationHooks hooks;
  hooks.check_cpg = job.check_cpg;
  GenomeEvaluation evaluation = evaluate_genome(model, *job.settings, job.genome, hooks);
  EvaluationOutcome out;
  out.result = std::move(evaluation.result);
  out.wall_ms = evaluation.wall_ms;
  out.cpg = evaluation.cpg;
  return out;
}

void EvaluationPool::work(int slot) {
  for (;;) {
    Task task;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (queue_.empty()) return;  // stopping
      task = queue_.front();
      queue_.pop_front();
    }
    EvaluationOutcome outcome;
    if ((task.cancel && task.cancel->load()) || task.batch->abandoned.load()) {
      outcome.cancelled = true;
      outcome.result.valid = false;
      outcome.result.reason = "cancelled";
    } else {
      outcome = executor_ ? executor_(slot, *task.job) : evaluate_one(model_, *task.job);
      ++evaluations_done_;
    }
    // Notify under the lock: once remaining reaches 0 the caller may return and destroy the batch.
    std::lock_guard<std::mutex> lock(mutex_);
    task.batch->outcomes[task.index] = std::move(outcome);
    task.batch->finished.push_back(task.index);
    --task.batch->remaining;
    task.batch->done.notify_all();
  }
}

std::vector<EvaluationOutcome> EvaluationPool::evaluate(
    const std::vector<EvaluationJob>& jobs, const std::function<void(std::size_t, const EvaluationOutcome&)>& on_done,
    const std::atomic<bool>* cancel) {
  Batch batch;
  batch.outcomes.resize(jobs.size());
  batch.remaining = jobs.size();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (std::size_t i = 0; i < jobs.size(); ++i) queue_.push_back({&jobs[i], i, &batch, cancel});
  }
  wake_.notify_all();
  std::exception_ptr failure;
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    batch.done.wait(lock, [&] { return !batch.finished.empty() || batch.remaining == 0; });
    std::vector<std::size_t> ready;
    ready.swap(batch.finished);
    const bool all_done = batch.remaining == 0;
    lock.unlock();
    if (on_done && !failure) {
      try {
        for (std::size_t i : ready) on_done(i, batch.outcomes[i]);
      } catch (...) {
        // Workers still hold pointers into this batch and `jobs`: skip what has not started,
        // wait for the rest, then pass the exception on.
        failure = std::current_exception();
        batch.abandoned = true;
      }
    }
    lock.lock();
    if (all_done && batch.finished.empty()) break;
  }
  if (failure) std::rethrow_exception(failure);
  return std::move(batch.outcomes);
}

std::size_t EvaluationPool::queue_depth() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return queue_.size();
}

}  // namespace eros::evaluator
