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

namespace eros::evaluator {

bool serve_stdio(Server& server) { return server.serve(STDIN_FILENO, STDOUT_FILENO); }

namespace {
struct Connection {
  std::thread thread;
  std::atomic<bool> finished{false};
};

void refuse(int fd, const std::string& message) {
  const std::string line = error_response({nullptr, "too_many_clients", message}).dump() + '\n';
  [[maybe_unused]] const ssize_t n = ::send(fd, line.data(), line.size(), MSG_NOSIGNAL);
  ::close(fd);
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
  if (::bind(listener, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0 || ::listen(listener, 64) != 0) {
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
  while (!server.check_terminate()) {
    pollfd p{listener, POLLIN, 0};
    if (::poll(&p, 1, 100) <= 0) {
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
      refuse(fd, "the server already has " + std::to_string(max_clients) + " clients (its max_clients)");
      continue;
    }
    auto connection = std::make_unique<Connection>();
    Connection& c = *connection;
    try {
      c.thread = std::thread([&server, &c, fd] {
        server.serve(fd, fd);
        ::shutdown(fd, SHUT_RDWR);
        ::close(fd);
        c.finished = true;
      });
    } catch (const std::system_error&) {  // no thread to be had: refuse this client, keep the others
      refuse(fd, "the server cannot start a thread for another client");
      continue;
    }
    connections.push_back(std::move(connection));
  }
  ::close(listener);
  for (auto& c : connections) c->thread.join();
}

}  // namespace eros::evaluator
