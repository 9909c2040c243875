#pragma once
// The batch evaluation server (docs/server.md): clients send genomes as JSON-lines
// requests, the shared evaluation pool runs them, each client gets its own ordered stream
// of responses. Transport-free: serve() talks to a pair of file descriptors (a pipe, a
// socket); transport.hpp opens them.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <set>

#include <nlohmann/json.hpp>

#include "evaluator/episode/episode.hpp"
#include "evaluator/pool/pool.hpp"
#include "evaluator/server/protocol.hpp"

namespace eros::evaluator {

struct ServerSettings {
  int threads = 0;                          ///< pool workers; 0: every hardware thread
  RequestLimits limits;                     ///< batch size, episode length
  std::size_t max_line_bytes = 1 << 20;     ///< a longer request line is refused
  std::size_t max_queued_batches = 64;      ///< per client, accepted and not yet started
  double write_stall_timeout_s = 60;        ///< a client that takes no output for this long is dropped
  double idle_timeout_s = 300;              ///< TCP: a client with no request and no batch this long is closed; 0: never
  EpisodeSettings episode;                  ///< what a request does not override; its genes make the problem
  bool cancel_on_terminate = false;         ///< a terminate request cancels in-flight batches (else finishes them)
};

std::string validate(const ServerSettings& settings);

class Server {
 public:
  /// Throws std::invalid_argument on bad settings. `terminate` (may be null) is polled: once
  /// it is true (set asynchronously, e.g. by a signal handler) the server shuts down.
  Server(const robot_model::RobotModel& model, const ServerSettings& settings,
         const std::atomic<bool>* terminate = nullptr);
  /// The same on a pool of the caller's (the pool on MPI, say; settings.threads is unused),
  /// which holds the model: `model` is the pool's.
  Server(const robot_model::RobotModel& model, const ServerSettings& settings, EvaluationPool& pool,
         const std::atomic<bool>* terminate = nullptr);
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  /// Serves one client until it ends its input (its accepted batches are still answered),
  /// it disconnects (its batches are cancelled), or the server shuts down. Thread-safe:
  /// one call per client, all sharing the pool. False when a write to `out_fd` failed (the
  /// client went away, or stdout is full): what came after it was not delivered.
  /// `idle_timeout_s` > 0: a client that sends no request for that long while none of its
  /// batches is queued or running gets an `idle_timeout` error and is closed.
  bool serve(int in_fd, int out_fd, double idle_timeout_s = 0);

  /// Stops taking requests; `cancel` skips the jobs of in-flight batches not yet started.
  void shut_down(bool cancel);
  bool shutting_down() const { return shutting_down_.load(); }
  /// Polls the terminate flag; true once the server is shutting down.
  bool check_terminate();
  /// Blocks until no batch is queued or running anywhere.
  void wait_idle();
  nlohmann::json status(const nlohmann::json& id) const;
  const ServerSettings& settings() const { return settings_; }

 private:
  struct Session;
  void run_batches(Session& session);
  void run_batch(Session& session, const nlohmann::json& id, const EvaluateRequest& request);
  EpisodeSettings episode_for(const EvaluateOverrides& overrides) const;
  bool write(Session& session, const nlohmann::json& message);
  void handle(Session& session, const std::string& line);  ///< one request line

  ServerSettings settings_;
  WalkingProblem problem_;
  const std::atomic<bool>* terminate_;
  std::unique_ptr<EvaluationPool> own_pool_;  ///< when the server made its pool itself
  EvaluationPool& pool_;
  const std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  std::atomic<bool> shutting_down_{false};
  std::atomic<bool> terminate_applied_{false};
  bool cancelling_ = false;  ///< a shutdown asked to cancel (guarded by mutex_)
  mutable std::mutex mutex_;
  std::condition_variable idle_;
  std::set<Session*> sessions_;
  long long batches_in_flight_ = 0;  ///< accepted and not yet answered, all sessions
};

}  // namespace eros::evaluator
