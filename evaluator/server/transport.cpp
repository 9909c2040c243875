#include "evaluator/server/transport.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <list>
#include <memory>
#include <stdexcept>
#include <chrono>
#include <system_error>
#include <thread>
#include <vector>

namespace eros::evaluator {

bool serve_stdio(Server& server) { return server.serve(STDIN_FILENO, STDOUT_FILENO); }

namespace {
struct Connection {
  std::thread thread;
  std::atomic<bool> finished{false};
};

using Clock = std::chrono::steady_clock;
constexpr auto kLinger = std::chrono::seconds(2);  ///< how long a closing connection's input is drained
constexpr std::size_t kMaxLingering = 1024;        ///< refused connections drained at once; more are closed

// Reads and drops what the client sent; true once it has closed its side (or failed).
bool drained(int fd) {
  char scratch[4096];
  for (;;) {
    const ssize_t n = ::recv(fd, scratch, sizeof scratch, MSG_DONTWAIT);
    if (n > 0) continue;
    return !(n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR));
  }
}

// Ends a connection so that what was sent arrives: closing a socket with unread input makes
// the kernel reset it, and a reset throws away the client's last lines still in flight. So
// the write side is shut first and the input drained until the client closes (or kLinger).
void close_gracefully(int fd) {
  ::shutdown(fd, SHUT_WR);
  const auto deadline = Clock::now() + kLinger;
  while (!drained(fd) && Clock::now() < deadline) {
    pollfd p{fd, POLLIN, 0};
    ::poll(&p, 1, 100);
  }
  ::close(fd);
}

// A refused connection: its error line sent, its write side shut, its input drained by the
// accept loop (never blocking it) until the client closes or the deadline passes.
struct Lingering {
  int fd;
  Clock::time_point deadline;
};

void refuse(int fd, const std::string& message, std::vector<Lingering>& lingering) {
  const std::string line = error_response({nullptr, "too_many_clients", message}).dump() + '\n';
  [[maybe_unused]] const ssize_t n = ::send(fd, line.data(), line.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
  ::shutdown(fd, SHUT_WR);
  if (lingering.size() >= kMaxLingering || drained(fd)) {
    ::close(fd);
    return;
  }
  lingering.push_back({fd, Clock::now() + kLinger});
}

// Closes the lingering connections whose clients have closed or whose time is up;
// `polled[i + 1]` is what poll said of `lingering[i]`.
void reap_lingering(std::vector<Lingering>& lingering, const std::vector<pollfd>& polled) {
  const auto now = Clock::now();
  std::vector<Lingering> kept;
  for (std::size_t i = 0; i < lingering.size(); ++i) {
    const bool readable = i + 1 < polled.size() && polled[i + 1].revents != 0;
    if ((readable && drained(lingering[i].fd)) || now >= lingering[i].deadline)
      ::close(lingering[i].fd);
    else
      kept.push_back(lingering[i]);
  }
  lingering.swap(kept);
}
}  // namespace

void serve_tcp(Server& server, int port, int max_clients, const std::function<void(int)>& on_listening) {
  const int listener = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (listener < 0) throw std::runtime_error(std::string("cannot create a socket: ") + std::strerror(errno));
  const int yes = 1;
  ::setsockopt(listener, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // 127.0.0.1 only: the server has no authentication
  if (::bind(listener, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 || ::listen(listener, SOMAXCONN) != 0) {
    const std::string why = std::strerror(errno);
    ::close(listener);
    throw std::runtime_error("cannot listen on 127.0.0.1:" + std::to_string(port) + ": " + why);
  }
  socklen_t length = sizeof address;
  ::getsockname(listener, reinterpret_cast<sockaddr*>(&address), &length);
  on_listening(ntohs(address.sin_port));

  std::list<std::unique_ptr<Connection>> connections;
  auto reap = [&] {
    for (auto it = connections.begin(); it != connections.end();)
      if ((*it)->finished) {
        (*it)->thread.join();
        it = connections.erase(it);
      } else {
        ++it;
      }
  };
  std::vector<Lingering> lingering;
  std::vector<pollfd> polled;
  while (!server.check_terminate()) {
    polled.assign(1, pollfd{listener, POLLIN, 0});
    for (const Lingering& l : lingering) polled.push_back({l.fd, POLLIN, 0});
    const int ready = ::poll(polled.data(), polled.size(), 100);
    reap_lingering(lingering, polled);
    if (ready <= 0 || !(polled[0].revents & POLLIN)) {
      reap();
      continue;
    }
    const int fd = ::accept4(listener, nullptr, nullptr, SOCK_CLOEXEC);
    if (fd < 0) {
      if (errno == EMFILE || errno == ENFILE || errno == ENOBUFS || errno == ENOMEM)
        std::this_thread::sleep_for(std::chrono::milliseconds(100));  // out of descriptors: do not spin
      continue;
    }
    reap();
    if (static_cast<int>(connections.size()) >= max_clients) {
      refuse(fd, "the server already has " + std::to_string(max_clients) + " clients (its max_clients); try again later",
             lingering);
      continue;
    }
    auto connection = std::make_unique<Connection>();
    Connection& c = *connection;
    try {
      c.thread = std::thread([&server, &c, fd] {
        server.serve(fd, fd, server.settings().idle_timeout_s);
        close_gracefully(fd);
        c.finished = true;
      });
    } catch (const std::system_error&) {  // no thread to be had: refuse this client, keep the others
      refuse(fd, "the server cannot start a thread for another client", lingering);
      continue;
    }
    connections.push_back(std::move(connection));
  }
  for (const Lingering& l : lingering) ::close(l.fd);
  ::close(listener);
  for (auto& c : connections) c->thread.join();
}

}  // namespace eros::evaluator
