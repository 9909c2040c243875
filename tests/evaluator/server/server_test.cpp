// The server over real sockets, with the real pool and Bullet episodes: results as
// `eros eval` computes them, clients isolated from each other, bad input answered,
// disconnects and shutdowns handled.

#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <map>
#include <thread>

#include <catch2/catch.hpp>

#include "evaluator/episode/result_json.hpp"
#include "evaluator/server/line_reader.hpp"
#include "evaluator/server/server.hpp"
#include "tests/test_support.hpp"

using eros::evaluator::LineReader;
using nlohmann::json;

namespace {

const std::string kGenomeA = "[1.546,1.23,1.901,1.676,2.158,1.39,1.12]";
const std::string kGenomeB = "[1.5,1.5,1.5,1.5,1.5,1.5,1.5]";

eros::evaluator::ServerSettings small_settings() {
  eros::evaluator::ServerSettings s;
  s.threads = 2;
  s.episode.seconds = 0.5;
  return s;
}

// A client on one end of a socket pair; the server serves the other end on its own thread.
class Client {
 public:
  explicit Client(eros::evaluator::Server& server) {
    int fds[2];
    REQUIRE(::socketpair(AF_UNIX, SOCK_STREAM, 0, fds) == 0);
    fd_ = fds[0];
    server_fd_ = fds[1];
    reader_ = std::make_unique<LineReader>(fd_, 1 << 24);
    thread_ = std::thread([&server, this] { server.serve(server_fd_, server_fd_); });
  }
  ~Client() {
    close_socket();
    join();
    ::close(server_fd_);
  }
  void send(const std::string& line) {
    const std::string data = line + "\n";
    REQUIRE(::send(fd_, data.data(), data.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(data.size()));
  }
  json receive() {
    std::string line;
    const auto status = reader_->next(line, 60000);
    REQUIRE(status == LineReader::Status::line);
    return json::parse(line);
  }
  /// Lines up to and including the first of `type` for `id`.
  std::vector<json> receive_until(const std::string& type, const json& id) {
    std::vector<json> lines;
    do lines.push_back(receive());
    while (!(lines.back()["type"] == type && lines.back()["id"] == id));
    return lines;
  }
  void close_socket() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  void join() {
    if (thread_.joinable()) thread_.join();
  }

 private:
  int fd_ = -1, server_fd_ = -1;
  std::unique_ptr<LineReader> reader_;
  std::thread thread_;
};

std::string evaluate(const json& id, const std::vector<std::string>& genomes, const std::string& settings = "") {
  std::string list;
  for (const auto& g : genomes) list += (list.empty() ? "" : ",") + g;
  return R"({"type":"evaluate","id":)" + id.dump() + R"(,"genomes":[)" + list + "]" +
         (settings.empty() ? "" : R"(,"settings":)" + settings) + "}";
}

}  // namespace

TEST_CASE("server: results are the episode's own, one per genome, then batch_done", "[e2e]") {
  eros::evaluator::Server server(eros::test::eros_model(), small_settings());
  Client client(server);
  client.send(evaluate("first", {kGenomeA, kGenomeB, kGenomeA}, R"({"seconds":0.4,"v_target":0.3})"));
  const auto lines = client.receive_until("batch_done", "first");
  REQUIRE(lines.size() == 4);
  std::map<int, json> by_index;
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(lines[i]["type"] == "result");
    CHECK(lines[i]["schema"] == 1);
    by_index[lines[i]["index"].get<int>()] = lines[i];
  }
  REQUIRE(by_index.size() == 3);
  CHECK(lines[3]["count"] == 3);
  CHECK(lines[3]["completed"] == 3);
  CHECK(lines[3]["cancelled"] == 0);
  // The same episode run directly gives the same numbers, bit for bit.
  eros::evaluator::EpisodeSettings direct;
  direct.seconds = 0.4;
  direct.fitness.target_velocity_mps = 0.3;
  const auto expected = eros::evaluator::result_fields(
      eros::evaluator::run_episode(eros::test::eros_model(), eros::evaluator::WalkingProblem::default_genome(), direct));
  for (int index : {0, 2})
    for (const auto& [key, value] : expected.items()) CHECK(by_index[index][key] == value);
  CHECK(by_index[1]["genome"][0] == 1.5);
  // The CPG check ran with each episode (on the pool's worker), as `eros eval` reports it.
  const eros::evaluator::EpisodeModel model(eros::test::eros_model(), direct);
  const json cpg = eros::evaluator::cpg_fields(
      eros::evaluator::check_cpg(model, eros::evaluator::WalkingProblem::default_genome()));
  CHECK(cpg["oscillates"] == true);
  CHECK(by_index[0]["cpg"] == cpg);
  CHECK(by_index[2]["cpg"] == cpg);
  CHECK(by_index[1]["cpg"]["frequency_hz"].get<double>() > 0);
}

TEST_CASE("server: bad lines get errors and the good request on the same connection still runs", "[e2e]") {
  auto settings = small_settings();
  settings.max_line_bytes = 1024;
  eros::evaluator::Server server(eros::test::eros_model(), settings);
  Client client(server);
  client.send("this is not json");
  client.send(std::string(5000, 'x'));
  client.send(R"({"type":"evaluate","id":"short","genomes":[[1,1,1]]})");
  client.send(evaluate(7, {kGenomeB}, R"({"seconds":0.2})"));
  client.send("");
  client.send(R"({"type":"status","id":"s"})");
  const json e1 = client.receive();
  CHECK(e1["code"] == "invalid_json");
  CHECK(e1["id"].is_null());
  const json e2 = client.receive();
  CHECK(e2["code"] == "line_too_long");
  CHECK_THAT(e2["message"].get<std::string>(), Catch::Contains("1024 bytes"));
  const json e3 = client.receive();
  CHECK(e3["code"] == "bad_genome");
  CHECK(e3["id"] == "short");
  const auto rest = client.receive_until("batch_done", 7);
  bool saw_status = false;
  int results = 0;
  for (const json& line : rest) {
    if (line["type"] == "status") {
      saw_status = true;
      for (const char* key : {"threads", "queue_depth", "batches_in_flight", "evaluations_done", "clients", "uptime_s"})
        CHECK(line.contains(key));
      CHECK(line["threads"] == 2);
    }
    if (line["type"] == "result") ++results;
  }
  CHECK(results == 1);
  if (!saw_status) CHECK(client.receive()["type"] == "status");
}

TEST_CASE("server: two clients at once each get only their own responses", "[e2e]") {
  eros::evaluator::Server server(eros::test::eros_model(), small_settings());
  Client a(server), b(server);
  a.send(evaluate("a", {kGenomeA, kGenomeB, kGenomeA}));
  b.send(evaluate("b", {kGenomeB, kGenomeA}));
  const auto from_a = a.receive_until("batch_done", "a");
  const auto from_b = b.receive_until("batch_done", "b");
  CHECK(from_a.size() == 4);
  CHECK(from_b.size() == 3);
  for (const json& line : from_a) CHECK(line["id"] == "a");
  for (const json& line : from_b) CHECK(line["id"] == "b");
}

TEST_CASE("server: a client that disconnects mid-batch is cancelled and hurts nobody", "[e2e]") {
  eros::evaluator::Server server(eros::test::eros_model(), small_settings());
  std::vector<std::string> many(20, kGenomeA);
  {
    Client leaving(server);
    leaving.send(evaluate("gone", many, R"({"seconds":1})"));
    leaving.receive();  // the first result: the batch is running
    leaving.close_socket();
    Client staying(server);
    staying.send(evaluate("here", {kGenomeB, kGenomeB}));
    const auto lines = staying.receive_until("batch_done", "here");
    CHECK(lines.back()["completed"] == 2);
  }  // both sessions have ended here
  const auto status = server.status(0);
  CHECK(status["batches_in_flight"] == 0);
  CHECK(status["evaluations_done"].get<int>() < 2 + 10);  // most of the 20 were skipped
}

TEST_CASE("server: shutdown finishes in-flight batches, answers them, refuses new work", "[e2e]") {
  eros::evaluator::Server server(eros::test::eros_model(), small_settings());
  Client client(server);
  client.send(evaluate(1, {kGenomeA, kGenomeB, kGenomeA, kGenomeB}));
  client.send(R"({"type":"shutdown","id":"bye"})");
  client.send(evaluate(2, {kGenomeA}));
  const auto lines = client.receive_until("shutdown", "bye");
  int results = 0;
  bool refused = false;
  for (const json& line : lines) {
    if (line["type"] == "result") ++results;
    if (line["type"] == "error") {
      CHECK(line["id"] == 2);
      CHECK(line["code"] == "shutting_down");
      refused = true;
    }
    if (line["type"] == "batch_done") CHECK(line["completed"] == 4);
  }
  CHECK(results == 4);
  CHECK(refused);
  client.join();  // the session ends by itself
  CHECK(server.shutting_down());
}

TEST_CASE("server: shutdown with in_flight cancel skips what has not started", "[e2e]") {
  eros::evaluator::Server server(eros::test::eros_model(), small_settings());
  Client client(server);
  client.send(evaluate(1, std::vector<std::string>(20, kGenomeA), R"({"seconds":1})"));
  client.receive();  // running
  client.send(R"({"type":"shutdown","id":"now","in_flight":"cancel"})");
  const auto lines = client.receive_until("shutdown", "now");
  const json& done = lines[lines.size() - 2];
  REQUIRE(done["type"] == "batch_done");
  const int completed = done["completed"], cancelled = done["cancelled"];
  CHECK(completed + cancelled == 20);
  CHECK(cancelled > 0);
  CHECK(static_cast<int>(lines.size()) == (completed - 1) + 2);  // the results after the first, batch_done, shutdown
}

TEST_CASE("server: the terminate flag (SIGTERM) shuts down after finishing in-flight work", "[e2e]") {
  std::atomic<bool> terminate{false};
  auto settings = small_settings();
  eros::evaluator::Server server(eros::test::eros_model(), settings, &terminate);
  Client client(server);
  client.send(evaluate("t", {kGenomeA, kGenomeB, kGenomeA}));
  client.receive();
  terminate = true;
  const auto lines = client.receive_until("batch_done", "t");
  CHECK(lines.back()["completed"] == 3);
  client.join();
  CHECK(server.shutting_down());
}

TEST_CASE("server: a client may queue only so many batches, and the rest get queue_full", "[e2e]") {
  auto settings = small_settings();
  settings.max_queued_batches = 2;
  eros::evaluator::Server server(eros::test::eros_model(), settings);
  Client client(server);
  for (int i = 0; i < 6; ++i) client.send(evaluate(i, {kGenomeA}, R"({"seconds":0.3})"));
  int full = 0, done = 0;
  while (done + full < 6) {
    const json line = client.receive();
    if (line["type"] == "error") {
      CHECK(line["code"] == "queue_full");
      ++full;
    }
    if (line["type"] == "batch_done") ++done;
  }
  CHECK(full >= 3);  // one running, two waiting: at least three refused
  CHECK(done == 6 - full);
}

TEST_CASE("server: a client that stops reading is dropped after the write timeout, and others go on",
          "[e2e][slow]") {
  auto settings = small_settings();
  settings.write_stall_timeout_s = 0.5;
  eros::evaluator::Server server(eros::test::eros_model(), settings);
  std::vector<std::string> many(400, kGenomeA);
  int fds[2];
  REQUIRE(::socketpair(AF_UNIX, SOCK_STREAM, 0, fds) == 0);
  const int small = 4096;
  ::setsockopt(fds[0], SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
  ::setsockopt(fds[1], SOL_SOCKET, SO_SNDBUF, &small, sizeof small);
  std::thread stalled([&] { server.serve(fds[1], fds[1]); });
  const std::string request = evaluate("flood", many, R"({"seconds":0.004})") + "\n";
  REQUIRE(::send(fds[0], request.data(), request.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(request.size()));
  ::shutdown(fds[0], SHUT_WR);  // no more requests, and it never reads
  {
    Client other(server);
    other.send(evaluate("other", {kGenomeB}, R"({"seconds":0.2})"));
    CHECK(other.receive_until("batch_done", "other").back()["completed"] == 1);
  }
  stalled.join();  // the session gave up on its client instead of blocking for good
  CHECK(server.status(0)["batches_in_flight"] == 0);
  ::close(fds[0]);
  ::close(fds[1]);
}
