#include "evaluator/mpi_pool/worker.hpp"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <iostream>
#include <list>
#include <memory>
#include <mutex>
#include <thread>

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
        }
        EvaluationOutcome outcome = EvaluationPool::evaluate_one(model, work.job);  // as the thread pool does
        std::lock_guard<std::mutex> lock(mutex);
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
  // Polls rank 0 (MPI has no wait that does not spin a core; each probe runs MPI's progress
  // engine): every 200 µs for 5 ms after a result went out (the job that replaces it is on
  // its way), else backing off to 10 ms; a finished job wakes it at once.
  constexpr auto kFirst = std::chrono::microseconds(200);
  auto interval = kFirst;
  auto last_sent = Clock::now();
  for (;;) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      while (!outbox.empty()) {
        transport.send(0, Tag::result, encode_outcome(outbox.front().first, outbox.front().second));
        outbox.pop_front();
        interval = kFirst;
        last_sent = Clock::now();
      }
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
      result_ready.wait_for(lock, interval, [&] { return !outbox.empty(); });
      if (Clock::now() - last_sent > std::chrono::milliseconds(5))
        interval = std::min<std::chrono::microseconds>(interval * 2, std::chrono::milliseconds(10));
      continue;
    }
    interval = kFirst;
    last_heard = Clock::now();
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
