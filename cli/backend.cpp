#include "cli/backend.hpp"

#include <csignal>

#include "evaluator/mpi_pool/mpi_module.hpp"
#include "evaluator/mpi_pool/worker.hpp"

namespace eros::cli {

void add_backend_options(cxxopts::Options& options) {
  options.add_options("Backend")
      ("backend", "Where batches are evaluated: threads (this machine) or mpi (the ranks of `mpirun -n N eros ...`: "
                  "rank 0 drives, the others evaluate; docs/scaling.md)",
       cxxopts::value<std::string>()->default_value("threads"))
      ("threads", "Worker threads; with --backend mpi, per worker rank (default: all hardware threads; with mpi: 1)",
       cxxopts::value<std::string>())
      ("peer-timeout", "With --backend mpi: seconds a silent rank is waited for before the job ends",
       cxxopts::value<std::string>()->default_value("60"));
}

Backend::Backend(const cxxopts::ParseResult& args) {
  const std::string backend = string_option(args, "backend");
  if (backend != "threads" && backend != "mpi")
    throw UsageError("--backend must be 'threads' or 'mpi', got '" + backend + "'");
  const bool mpi = backend == "mpi";
  threads_ = args.count("threads") ? integer_option(args, "threads") : (mpi ? 1 : 0);
  if (threads_ < 0 || threads_ > 1024) throw UsageError("--threads must be in [0, 1024] (0: all hardware threads)");
  liveness_.silence_s = number_option(args, "peer-timeout");
  if (!(liveness_.silence_s >= 1 && liveness_.silence_s <= 86400))
    throw UsageError("--peer-timeout must be in [1, 86400] seconds");
  liveness_.heartbeat_s = std::min(2.0, liveness_.silence_s / 4);
  if (!mpi) return;
  transport_ = evaluator::mpi::start_mpi();
  if (transport_->rank() == 0) return;
  // A worker: rank 0 alone reads settings and files and writes output; a signal is rank 0's
  // to handle (it finishes its generation on these workers), so the workers ignore it.
  for (int s : {SIGINT, SIGTERM, SIGUSR1}) std::signal(s, SIG_IGN);
  const robot_model::RobotModel model = load_model(args);
  worker_exit_ = evaluator::mpi::run_worker(model, *transport_, threads_, liveness_);
}

Backend::~Backend() {
  const bool had_workers = workers_ != nullptr;
  pool_.reset();     // its threads are done with the workers
  workers_.reset();  // tells the worker ranks to stop
  // Rank 0 stopped before it had a pool (bad settings, say): the workers need telling too,
  // or MPI_Finalize would wait for them until their peer timeout.
  if (transport_ && transport_->rank() == 0 && !had_workers)
    for (int r = 1; r < transport_->size(); ++r) transport_->send(r, evaluator::mpi::Tag::stop, {});
}

int Backend::evaluation_threads() const {
  if (workers_) return workers_->worker_threads();
  return pool_ ? pool_->threads() : 0;
}

evaluator::EvaluationPool& Backend::pool(const robot_model::RobotModel& model) {
  if (!pool_) {
    if (transport_) {
      workers_ = std::make_unique<evaluator::mpi::RemoteWorkers>(*transport_, liveness_);
      pool_ = std::make_unique<evaluator::EvaluationPool>(model, workers_->slots(), workers_->executor());
    } else {
      pool_ = std::make_unique<evaluator::EvaluationPool>(model, threads_);
    }
  }
  return *pool_;
}

}  // namespace eros::cli
