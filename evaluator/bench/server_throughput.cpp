#include "evaluator/bench/server_throughput.hpp"

#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <stdexcept>
#include <thread>

#include "evaluator/server/line_reader.hpp"
#include "evaluator/server/server.hpp"

namespace eros::evaluator {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Varied genomes inside the default gene range, the same for both ways.
std::vector<std::vector<double>> genomes(int n) {
  std::vector<std::vector<double>> out;
  for (int i = 0; i < n; ++i) {
    std::vector<double> g(7);
    for (int k = 0; k < 7; ++k) g[k] = 1.0 + 1.5 * static_cast<double>((i * 7 + k * 3) % 16) / 15.0;
    out.push_back(g);
  }
  return out;
}

double in_process(EvaluationPool& pool, const std::vector<std::vector<double>>& batch,
                  const EpisodeSettings& episode) {
  // The same work as the server's: every result it sends carries the CPG check, which it
  // runs on the worker beside the episode (server.cpp); without it here the ratio would
  // count that check as the server's overhead.
  std::vector<EvaluationJob> jobs;
  for (const auto& g : batch) jobs.push_back({g, &episode, /*check_cpg=*/true});
  const auto start = std::chrono::steady_clock::now();
  pool.evaluate(jobs);
  return static_cast<double>(batch.size()) / seconds_since(start);
}

// Ends the session and frees the socket pair however the measurement ends.
struct SocketSession {
  int fds[2] = {-1, -1};
  std::thread serving;
  ~SocketSession() {
    if (fds[0] >= 0) ::shutdown(fds[0], SHUT_RDWR);  // end of input: the session ends
    if (serving.joinable()) serving.join();
    for (const int fd : fds)
      if (fd >= 0) ::close(fd);
  }
};

double through_server(Server& server, const std::vector<std::vector<double>>& batch, double episode_seconds) {
  SocketSession session;
  if (::socketpair(AF_UNIX, SOCK_STREAM, 0, session.fds) != 0) throw std::runtime_error("socketpair failed");
  session.serving = std::thread([&] { server.serve(session.fds[1], session.fds[1]); });
  const std::string request = nlohmann::json({{"type", "evaluate"},
                                              {"id", "bench"},
                                              {"genomes", batch},
                                              {"settings", {{"seconds", episode_seconds}}}})
                                  .dump() +
                              "\n";
  const auto start = std::chrono::steady_clock::now();
  if (::send(session.fds[0], request.data(), request.size(), MSG_NOSIGNAL) != static_cast<ssize_t>(request.size()))
    throw std::runtime_error("send failed");
  LineReader reader(session.fds[0], 1 << 24);
  std::string line;
  std::size_t results = 0;
  for (;;) {
    if (reader.next(line, 600000) != LineReader::Status::line) throw std::runtime_error("the server stopped answering");
    const auto response = nlohmann::json::parse(line);
    if (response["type"] == "result") ++results;
    if (response["type"] == "batch_done") break;
    if (response["type"] == "error") throw std::runtime_error("the server refused the batch: " + line);
  }
  const double rate = static_cast<double>(results) / seconds_since(start);
  if (results != batch.size()) throw std::runtime_error("the server answered fewer results than genomes");
  return rate;
}

}  // namespace

ServerThroughput measure_server_throughput(const robot_model::RobotModel& model, const ServerThroughputSettings& s,
                                           const std::function<void(int repeat, int repeats)>& before_repeat) {
  if (s.evaluations < 1 || s.repeats < 1 || !(s.episode_seconds > 0) || s.threads < 0)
    throw std::invalid_argument("throughput: evaluations, repeats and episode_seconds must be positive");
  ServerSettings server_settings;
  server_settings.threads = s.threads;
  server_settings.episode.seconds = s.episode_seconds;
  Server server(model, server_settings);
  EvaluationPool pool(model, s.threads);
  const auto batch = genomes(s.evaluations);
  std::vector<double> direct, served, ratio;
  for (int r = 0; r < s.repeats; ++r) {
    if (before_repeat) before_repeat(r + 1, s.repeats);
    // Alternate which goes first, so drift in machine load does not favour one.
    double a, b;
    if (r % 2 == 0) {
      a = in_process(pool, batch, server_settings.episode);
      b = through_server(server, batch, s.episode_seconds);
    } else {
      b = through_server(server, batch, s.episode_seconds);
      a = in_process(pool, batch, server_settings.episode);
    }
    direct.push_back(a);
    served.push_back(b);
    ratio.push_back(b / a);
  }
  ServerThroughput out;
  out.threads = pool.threads();
  out.evaluations = s.evaluations;
  out.in_process_eval_per_s = stat_of(direct);
  out.server_eval_per_s = stat_of(served);
  out.ratio = stat_of(ratio);
  return out;
}

}  // namespace eros::evaluator
