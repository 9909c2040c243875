#include "evaluator/mpi_pool/worker.hpp"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <iostream>
#include <list>
#include <memory>
#include <mutex>
#include <thread>

#include "evaluator/mpi_pool/poll_pace.hpp"
#include "evaluator/mpi_pool/wire.hpp"

namespace eros::evaluator::mpi {
namespace {
using Clock = std::chrono::steady_clock;

// Settings parsed once per distinct text: a batch sends the same settings with every job.
// Shared: a job keeps its settings alive after the cache has let them go.
class SettingsCache {
 public:
  std::shared_ptr<const EpisodeSettings> get(const std::string& text) {
    for (const auto& [key, value] : entries_)
      if (key == text) return value;
    entries_.emplace_front(text, std::make_shared<const EpisodeSettings>(settings_from_json(text)));
    if (entries_.size() > 16) entries_.pop_back();
    return entries_.front().second;
  }

 private:
  std::list<std::pair<std::string, std::shared_ptr<const EpisodeSettings>>> entries_;
};

struct Work {
  std::uint64_t id = 0;
  std::shared_ptr<const EpisodeSettings> settings;
  EvaluationJob job;
};
}  // namespace

int run_worker(const robot_model::RobotModel& model, Transport& transport, int threads,
               const LivenessSettings& liveness) {
  if (threads < 1) threads = 1;
  SettingsCache cache;  // touched by the main thread only
  std::mutex mutex;
  std::condition_variable wake, result_ready;
  std::deque<Work> inbox;
  std::deque<std::pair<std::uint64_t, EvaluationOutcome>> outbox;
  bool stopping = false;
  int running = 0;  // evaluation threads with a job
  std::vector<std::thread> evaluators;
  for (int t = 0; t < threads; ++t)
    evaluators.emplace_back([&] {
      for (;;) {
        Work work;
        {
          std::unique_lock<std::mutex> lock(mutex);
          wake.wait(lock, [&] { return stopping || !inbox.empty(); });
          if (inbox.empty()) return;
          work = std::move(inbox.front());
          inbox.pop_front();
          ++running;
        }
        EvaluationOutcome outcome = EvaluationPool::evaluate_one(model, work.job);  // as the thread pool does
        std::lock_guard<std::mutex> lock(mutex);
        --running;
        outbox.emplace_back(work.id, std::move(outcome));
        result_ready.notify_one();
      }
    });
  auto finish = [&](int code) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      stopping = true;
    }
    wake.notify_all();
    for (auto& t : evaluators) t.join();
    return code;
  };

  transport.send(0, Tag::hello, encode_count(threads));
  auto last_heard = Clock::now(), last_beat = Clock::now();
  // Polls rank 0 (poll_pace.hpp): urgent while a thread has no job and others run (its next
  // job is on its way), busy while every thread has one (a new job is not needed before one
  // ends, and an ending job wakes this loop at once), idle when none has.
  PollPace pace;
  for (;;) {
    Need need;
    {
      std::lock_guard<std::mutex> lock(mutex);
      while (!outbox.empty()) {
        transport.send(0, Tag::result, encode_outcome(outbox.front().first, outbox.front().second));
        pace.episode_took(outbox.front().second.wall_ms);
        pace.activity(Clock::now());
        outbox.pop_front();
      }
      const bool thread_free = inbox.empty() && running < threads;
      need = !thread_free ? Need::busy : running == 0 ? Need::idle : Need::urgent;
    }
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - last_beat).count() >= liveness.heartbeat_s) {
      transport.send(0, Tag::heartbeat, {});
      last_beat = now;
    }
    const std::optional<Message> m = transport.receive(0);
    if (!m) {
      if (std::chrono::duration<double>(Clock::now() - last_heard).count() > liveness.silence_s) {
        std::cerr << "eros: worker rank " << transport.rank() << ": rank 0 has been silent for " << liveness.silence_s
                  << " s; this worker stops\n";
        return finish(1);
      }
      std::unique_lock<std::mutex> lock(mutex);
      result_ready.wait_for(lock, pace.next(need, Clock::now()), [&] { return !outbox.empty(); });
      continue;
    }
    last_heard = Clock::now();
    pace.activity(last_heard);
    if (m->tag == Tag::stop) return finish(0);
    if (m->tag != Tag::job) continue;
    Work work;
    try {
      WireJob wire = decode_job(m->bytes);
      work.id = wire.id;
      work.job.genome = std::move(wire.genome);
      work.settings = cache.get(wire.settings_json);
      work.job.settings = work.settings.get();
      work.job.check_cpg = wire.check_cpg;
    } catch (const std::exception& e) {
      transport.abort("worker rank " + std::to_string(transport.rank()) + ": a job from rank 0 is damaged: " + e.what());
    }
    {
      std::lock_guard<std::mutex> lock(mutex);
      inbox.push_back(std::move(work));
    }
    wake.notify_one();
  }
}

}  // namespace eros::evaluator::mpi
