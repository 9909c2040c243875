#pragma once
// Rank 0's side of the pool on MPI: the worker ranks as evaluation slots, kJobsPerThread per
// evaluation thread of a worker rank; an EvaluationPool with one thread per slot hands
// the jobs out dynamically (a slot that finishes takes the next job) and gets each outcome
// back by its job id, so results never depend on which rank ran what or when it answered.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "evaluator/mpi_pool/transport.hpp"
#include "evaluator/pool/pool.hpp"

namespace eros::evaluator::mpi {

/// Jobs out at once per worker thread: while one runs, the next is already there, so the
/// round trip of a result and the next job (about 2 ms) is hidden behind the episode.
constexpr int kJobsPerThread = 2;

struct LivenessSettings {
  double heartbeat_s = 2;  ///< how often each side says it is still there
  double silence_s = 60;   ///< a peer silent this long is lost: the job ends
};

class RemoteWorkers {
 public:
  /// Waits (at most `liveness.silence_s`) for every worker rank's hello; aborts the job if
  /// one does not come. Starts the thread that receives for all slots.
  RemoteWorkers(Transport& transport, const LivenessSettings& liveness = {});
  /// Tells every worker to stop (after the last job is answered) and joins the receiver.
  ~RemoteWorkers();
  RemoteWorkers(const RemoteWorkers&) = delete;
  RemoteWorkers& operator=(const RemoteWorkers&) = delete;

  int slots() const { return static_cast<int>(slot_rank_.size()); }
  /// Evaluation threads over all worker ranks (slots / kJobsPerThread).
  int worker_threads() const { return slots() / kJobsPerThread; }
  int worker_ranks() const { return workers_; }
  /// The rank that slot `slot` belongs to.
  int rank_of(int slot) const { return slot_rank_.at(static_cast<std::size_t>(slot)); }
  /// Runs `job` on the slot's rank and waits for its outcome. Thread-safe (one call per slot).
  EvaluationOutcome run(int slot, const EvaluationJob& job);
  /// An EvaluationPool whose threads are these slots.
  EvaluationPool::Executor executor() {
    return [this](int slot, const EvaluationJob& job) { return run(slot, job); };
  }

 private:
  void receive_loop();
  void check_silence(std::chrono::steady_clock::time_point now);

  Transport& transport_;
  LivenessSettings liveness_;
  std::vector<int> slot_rank_;
  int workers_ = 0;
  std::mutex transport_mutex_;  ///< one thread at a time in the transport
  std::mutex mutex_;            ///< guards what follows
  std::vector<std::condition_variable> answered_;  ///< per slot: wakes only the slot whose job came back
  std::uint64_t next_id_ = 1;
  struct Sent {
    int rank, slot;
  };
  std::map<std::uint64_t, Sent> waiting_;  ///< sent and not yet answered, by job id
  std::map<std::uint64_t, EvaluationOutcome> answers_;
  std::vector<std::chrono::steady_clock::time_point> last_heard_;  ///< per rank
  bool stopping_ = false;
  std::thread receiver_;
};

}  // namespace eros::evaluator::mpi
