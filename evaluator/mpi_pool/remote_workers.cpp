#include "evaluator/mpi_pool/remote_workers.hpp"

#include <algorithm>
#include <sstream>

#include "evaluator/mpi_pool/poll_pace.hpp"
#include "evaluator/mpi_pool/wire.hpp"

namespace eros::evaluator::mpi {
namespace {
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t, Clock::time_point now) {
  return std::chrono::duration<double>(now - t).count();
}
}  // namespace

RemoteWorkers::RemoteWorkers(Transport& transport, const LivenessSettings& liveness)
    : transport_(transport), liveness_(liveness), last_heard_(static_cast<std::size_t>(transport.size()), Clock::now()) {
  const int workers = transport_.size() - 1;
  if (workers < 1) transport_.abort("the pool on MPI needs at least 2 ranks (rank 0 drives, the others evaluate); "
                                    "start it with mpirun -n N, N >= 2");
  std::vector<int> threads(static_cast<std::size_t>(transport_.size()), 0);
  int heard = 0;
  const auto start = Clock::now();
  while (heard < workers) {
    if (seconds_since(start, Clock::now()) > liveness_.silence_s)
      transport_.abort("only " + std::to_string(heard) + " of " + std::to_string(workers) +
                       " worker ranks reported within " + std::to_string(liveness_.silence_s) + " s");
    const std::optional<Message> m = transport_.receive(100);
    if (!m || m->tag != Tag::hello) continue;
    const auto count = decode_count(m->bytes);
    if (count < 1 || count > 1024) transport_.abort("worker rank " + std::to_string(m->source) + " reported " +
                                                    std::to_string(count) + " threads");
    if (threads[static_cast<std::size_t>(m->source)] == 0) ++heard;
    threads[static_cast<std::size_t>(m->source)] = static_cast<int>(count);
    last_heard_[static_cast<std::size_t>(m->source)] = Clock::now();
  }
  for (int r = 1; r < transport_.size(); ++r)
    for (int t = 0; t < threads[static_cast<std::size_t>(r)] * kJobsPerThread; ++t) slot_rank_.push_back(r);
  workers_ = workers;
  answered_ = std::vector<std::condition_variable>(slot_rank_.size());
  receiver_ = std::thread([this] { receive_loop(); });
}

RemoteWorkers::~RemoteWorkers() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  receiver_.join();
  std::lock_guard<std::mutex> lock(transport_mutex_);
  for (int r = 1; r < transport_.size(); ++r) transport_.send(r, Tag::stop, {});
}

EvaluationOutcome RemoteWorkers::run(int slot, const EvaluationJob& job) {
  const int rank = rank_of(slot);
  std::uint64_t id;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    id = next_id_++;
    waiting_[id] = {rank, slot};
  }
  const std::string bytes = encode_job(id, job);
  {
    std::lock_guard<std::mutex> lock(transport_mutex_);
    transport_.send(rank, Tag::job, bytes);
  }
  std::unique_lock<std::mutex> lock(mutex_);
  answered_[static_cast<std::size_t>(slot)].wait(lock, [&] { return answers_.count(id) != 0; });
  EvaluationOutcome outcome = std::move(answers_.at(id));
  answers_.erase(id);
  return outcome;
}

void RemoteWorkers::check_silence(Clock::time_point now) {
  // Only ranks with work outstanding must answer; idle ones may be quiet between heartbeats too,
  // but a worker sends heartbeats whatever it does, so silence from any rank means it is lost.
  for (int r = 1; r < transport_.size(); ++r) {
    const double silent = seconds_since(last_heard_[static_cast<std::size_t>(r)], now);
    if (silent > liveness_.silence_s) {
      std::ostringstream why;
      why << "worker rank " << r << " has been silent for " << silent << " s (lost, or hung); the job ends. The "
          << "checkpoint is intact: start it again with --resume";
      transport_.abort(why.str());
    }
  }
}

void RemoteWorkers::receive_loop() {
  // Every slot full: each worker thread has its next job, so a result may wait a while
  // (busy). A free slot: the batch is ending and its last results are awaited (urgent; the
  // cores it leaves idle pay for the polls). Nothing out: idle. poll_pace.hpp.
  PollPace pace;
  auto last_beat = Clock::now();
  for (;;) {
    Need need;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (stopping_ && waiting_.empty()) return;
      need = waiting_.empty() ? Need::idle
                              : waiting_.size() < slot_rank_.size() ? Need::urgent : Need::busy;
    }
    std::optional<Message> m;
    {
      std::lock_guard<std::mutex> lock(transport_mutex_);
      m = transport_.receive(0);
      const auto now = Clock::now();
      if (seconds_since(last_beat, now) >= liveness_.heartbeat_s) {
        for (int r = 1; r < transport_.size(); ++r) transport_.send(r, Tag::heartbeat, {});
        last_beat = now;
      }
      if (!m) check_silence(now);
    }
    if (!m) {
      std::this_thread::sleep_for(pace.next(need, Clock::now()));
      continue;
    }
    pace.activity(Clock::now());
    if (m->source >= 1 && m->source < transport_.size())
      last_heard_[static_cast<std::size_t>(m->source)] = Clock::now();
    if (m->tag != Tag::result) continue;
    std::uint64_t id = 0;
    EvaluationOutcome outcome;
    try {
      outcome = decode_outcome(m->bytes, id);
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(transport_mutex_);
      transport_.abort("a result from worker rank " + std::to_string(m->source) + " is damaged: " + e.what());
    }
    pace.episode_took(outcome.wall_ms);
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = waiting_.find(id);
    if (it == waiting_.end() || it->second.rank != m->source) {
      std::lock_guard<std::mutex> transport_lock(transport_mutex_);
      transport_.abort("worker rank " + std::to_string(m->source) + " answered job " + std::to_string(id) +
                       ", which it was not given");
    }
    const int slot = it->second.slot;
    waiting_.erase(it);
    answers_[id] = std::move(outcome);
    answered_[static_cast<std::size_t>(slot)].notify_one();
  }
}

}  // namespace eros::evaluator::mpi
