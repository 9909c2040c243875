#pragma once
// --backend threads|mpi for the verbs that evaluate batches (evolve, serve): this machine's
// worker threads, or the ranks of an MPI job (rank 0 drives; every other rank evaluates).

#include <memory>
#include <optional>

#include "cli/common.hpp"
#include "evaluator/mpi_pool/remote_workers.hpp"
#include "evaluator/mpi_pool/transport.hpp"

namespace eros::cli {

void add_backend_options(cxxopts::Options& options);

/// The pool the verb evaluates on. With --backend mpi, constructing it on rank 0 waits for
/// every worker rank; it must go before the transport.
class Backend {
 public:
  /// Parses --backend, --threads and --peer-timeout. For mpi it starts MPI: on a worker
  /// rank, `worker_exit()` is then set and the verb must return it at once.
  explicit Backend(const cxxopts::ParseResult& args);
  ~Backend();
  std::optional<int> worker_exit() const { return worker_exit_; }
  bool mpi() const { return transport_ != nullptr; }
  /// The pool (made on first use, once the model is loaded).
  evaluator::EvaluationPool& pool(const robot_model::RobotModel& model);
  /// Episodes that run at once: the pool's threads, or every worker rank's threads.
  int evaluation_threads() const;

 private:
  int threads_ = 0;
  evaluator::mpi::LivenessSettings liveness_;
  std::optional<int> worker_exit_;
  std::unique_ptr<evaluator::mpi::Transport> transport_;
  std::unique_ptr<evaluator::mpi::RemoteWorkers> workers_;
  std::unique_ptr<evaluator::EvaluationPool> pool_;
};

}  // namespace eros::cli
