#pragma once
// How long a side of the pool on MPI sleeps between polls. MPI has no wait that does not
// spin a core, so both rank 0 and the workers poll; on a machine whose cores all evaluate,
// every poll takes a core from an episode for a moment, so poll only as often as a peer
// can be kept waiting:
//   urgent  someone waits for what comes next (a worker thread with no job, a batch's last
//           results): every 200 µs;
//   busy    work is in hand and queued behind it (each worker thread has its next job): a
//           quarter of a recent episode, within [200 µs, 10 ms], since what comes next is
//           not needed before the queued job ends;
//   idle    no work out: every 200 µs for 50 ms after the last message (the next batch
//           follows at once between generations), then backing off to 10 ms.

#include <chrono>

namespace eros::evaluator::mpi {

enum class Need { urgent, busy, idle };

class PollPace {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::microseconds kFast{200};
  static constexpr std::chrono::microseconds kSlowest{10000};
  static constexpr std::chrono::milliseconds kIdleFast{50};

  /// An episode took `wall_ms`: the busy pace follows the recent ones.
  void episode_took(double wall_ms);
  /// A message came or went.
  void activity(Clock::time_point now) { last_activity_ = now; idle_interval_ = kFast; }
  /// The sleep before the next poll.
  std::chrono::microseconds next(Need need, Clock::time_point now);

 private:
  double episode_ms_ = 0;  ///< moving average; 0 before the first
  Clock::time_point last_activity_ = Clock::now();
  std::chrono::microseconds idle_interval_ = kFast;
};

}  // namespace eros::evaluator::mpi
