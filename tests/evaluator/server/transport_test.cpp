// The TCP transport with real sockets on 127.0.0.1: every refused client is told why before
// its connection closes (no reset), and idle clients give their slot back.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <future>
#include <thread>

#include <catch2/catch.hpp>

#include "evaluator/server/transport.hpp"
#include "tests/test_support.hpp"

using nlohmann::json;

namespace {

// The server on its own thread, listening on a free port, until the object goes away.
class TcpServer {
 public:
  TcpServer(const eros::evaluator::ServerSettings& settings, int max_clients)
      : server_(eros::test::eros_model(), settings, &terminate_) {
    std::promise<int> bound;
    auto port = bound.get_future();
    thread_ = std::thread([&, max_clients] {
      eros::evaluator::serve_tcp(server_, 0, max_clients, [&](int p) { bound.set_value(p); });
    });
    port_ = port.get();
  }
  ~TcpServer() {
    terminate_ = true;
    thread_.join();
  }
  int port() const { return port_; }

 private:
  std::atomic<bool> terminate_{false};
  eros::evaluator::Server server_;
  std::thread thread_;
  int port_ = 0;
};

int connect_to(int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  REQUIRE(fd >= 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  REQUIRE(::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0);
  return fd;
}

// What one client saw: every line until the server closed, and how the stream ended.
struct Seen {
  std::vector<json> lines;
  bool clean_end = false;  ///< end of stream, not a reset or a timeout
};

// Reads with plain recv (LineReader takes a reset for an end): a reset is not a clean end.
// With `until_done`, stops after the first batch_done (a served client then hangs up itself).
Seen read_all(int fd, bool until_done = false, int timeout_ms = 60000) {
  Seen seen;
  std::string buffer;
  for (;;) {
    pollfd p{fd, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return seen;  // a timeout
    char chunk[4096];
    const ssize_t n = ::recv(fd, chunk, sizeof chunk, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      seen.clean_end = n == 0 && buffer.empty();
      return seen;
    }
    buffer.append(chunk, static_cast<std::size_t>(n));
    for (std::size_t end; (end = buffer.find('\n')) != std::string::npos; buffer.erase(0, end + 1)) {
      seen.lines.push_back(json::parse(buffer.substr(0, end)));
      if (until_done && seen.lines.back()["type"] == "batch_done") {
        seen.clean_end = true;
        return seen;
      }
    }
  }
}

void send_line(int fd, const std::string& line) {
  const std::string data = line + "\n";
  REQUIRE(::send(fd, data.data(), data.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(data.size()));
}

const std::string kRequest =
    R"({"type":"evaluate","id":1,"genomes":[[1.546,1.23,1.901,1.676,2.158,1.39,1.12]],"settings":{"seconds":0.05}})";

}  // namespace

TEST_CASE("transport: 200 clients at once against 16 slots: each is served or told too_many_clients", "[e2e]") {
  eros::evaluator::ServerSettings settings;
  settings.threads = 2;
  TcpServer server(settings, 16);
  constexpr int kClients = 200;
  std::vector<Seen> seen(kClients);
  std::vector<std::thread> clients;
  for (int c = 0; c < kClients; ++c)
    clients.emplace_back([&, c] {
      // As a real client does: the request goes at once, before the server has accepted
      // the connection, and the client reads until its batch is done or it is refused.
      const int fd = connect_to(server.port());
      send_line(fd, kRequest);
      seen[c] = read_all(fd, true);
      ::close(fd);
    });
  for (auto& t : clients) t.join();
  int served = 0, refused = 0;
  for (int c = 0; c < kClients; ++c) {
    INFO("client " << c << ": " << json(seen[c].lines).dump());
    REQUIRE(seen[c].clean_end);  // never a reset
    REQUIRE(!seen[c].lines.empty());
    const json& last = seen[c].lines.back();
    if (last["type"] == "batch_done") {
      CHECK(last["completed"] == 1);
      CHECK(seen[c].lines.size() == 2);
      ++served;
    } else {
      REQUIRE(seen[c].lines.size() == 1);
      CHECK(last["type"] == "error");
      CHECK(last["code"] == "too_many_clients");
      CHECK_THAT(last["message"].get<std::string>(), Catch::Contains("16 clients"));
      ++refused;
    }
  }
  CHECK(served + refused == kClients);
  CHECK(served >= 16);  // the slots were used
  CHECK(refused > 0);   // and more clients came than they hold
}

TEST_CASE("transport: an idle client is closed after the idle timeout and its slot goes to the next", "[e2e]") {
  eros::evaluator::ServerSettings settings;
  settings.threads = 1;
  settings.idle_timeout_s = 0.5;
  TcpServer server(settings, 1);
  const auto start = std::chrono::steady_clock::now();
  const int idle = connect_to(server.port());
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the idle client holds the only slot
  const int refused = connect_to(server.port());
  const Seen told = read_all(refused);
  CHECK(told.clean_end);
  REQUIRE(told.lines.size() == 1);
  CHECK(told.lines[0]["code"] == "too_many_clients");
  ::close(refused);

  const Seen closed = read_all(idle);  // says nothing: the server closes it after 0.5 s
  const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  CHECK(closed.clean_end);
  REQUIRE(closed.lines.size() == 1);
  CHECK(closed.lines[0]["code"] == "idle_timeout");
  CHECK_THAT(closed.lines[0]["message"].get<std::string>(), Catch::Contains("0.5 s"));
  CHECK(waited >= 0.5);
  CHECK(waited < 5);
  ::close(idle);

  // The slot comes free once the server has closed that connection; then the next client
  // is served, and a batch that outlasts the idle timeout is not idleness: all its results
  // arrive, and only after them, with the client still silent, the idle_timeout.
  int next = -1;
  eros::test::wait_until(
      [&] {
        next = connect_to(server.port());
        pollfd p{next, POLLIN, 0};
        if (::poll(&p, 1, 200) == 0) return true;  // no refusal line: it has the slot
        ::close(next);
        return false;
      },
      std::chrono::seconds(10), "the idle client's slot to come free");
  std::string genomes;
  for (int g = 0; g < 12; ++g) genomes += std::string(g ? "," : "") + "[1.546,1.23,1.901,1.676,2.158,1.39,1.12]";
  send_line(next, R"({"type":"evaluate","id":2,"genomes":[)" + genomes + "]}");  // 12 walks of 9 s: over 0.5 s
  const Seen answered = read_all(next);
  CHECK(answered.clean_end);
  REQUIRE(answered.lines.size() == 14);
  CHECK(answered.lines[12]["type"] == "batch_done");
  CHECK(answered.lines[12]["completed"] == 12);
  CHECK(answered.lines[12]["wall_ms"].get<double>() > 500);
  CHECK(answered.lines[13]["code"] == "idle_timeout");
  ::close(next);
}
