#pragma once
// How clients reach the server: standard input/output (one client), or TCP on 127.0.0.1
// (several clients at once, each with its own connection and response stream).

#include <functional>
#include <string>

#include "evaluator/server/server.hpp"

namespace eros::evaluator {

/// One client on stdin/stdout, until it ends its input or the server shuts down.
/// False when writing to stdout failed.
bool serve_stdio(Server& server);

/// Listens on 127.0.0.1:`port` (0: any free port) and serves every connection on its own
/// thread, at most `max_clients` at once (more get a `too_many_clients` line, delivered
/// before the connection closes), closing clients idle for the server's idle_timeout_s, until
/// the server shuts down; then waits for every connection to finish. `on_listening` gets
/// the port actually bound. Throws std::runtime_error when it cannot listen.
void serve_tcp(Server& server, int port, int max_clients, const std::function<void(int port)>& on_listening);

}  // namespace eros::evaluator
