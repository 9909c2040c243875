#include <unistd.h>

#include <atomic>
#include <csignal>
#include <iostream>

#include "cli/backend.hpp"
#include "cli/common.hpp"
#include "evaluator/server/transport.hpp"

namespace eros::cli {
namespace {
std::atomic<bool> terminate_requested{false};
// The first signal asks for a clean shutdown; a second one, while that is under way, exits at once.
extern "C" void request_terminate(int) {
  if (terminate_requested.exchange(true)) _exit(130);
}
}  // namespace

int serve_command(int argc, char** argv) {
  cxxopts::Options options("eros serve",
                           "Evaluate genomes sent as JSON-lines requests on stdin (or TCP with --listen); one JSON "
                           "response per line (docs/server.md)");
  options.add_options()
      ("listen", "Listen on 127.0.0.1:PORT instead of stdin/stdout (0: any free port; the first stdout line names it)",
       cxxopts::value<std::string>())
      ("max-batch", "Most genomes in one evaluate request", cxxopts::value<std::string>()->default_value("1024"))
      ("max-line-bytes", "Longest request line", cxxopts::value<std::string>()->default_value("1048576"))
      ("max-clients", "Most TCP clients at once", cxxopts::value<std::string>()->default_value("16"))
      ("max-queued-batches", "Most batches one client may have waiting", cxxopts::value<std::string>()->default_value("64"))
      ("write-timeout", "Seconds a client may take no output before it is dropped",
       cxxopts::value<std::string>()->default_value("60"))
      ("idle-timeout", "TCP: seconds a client may send no request, with no batch of its own running, before it is "
                       "closed (0: never)",
       cxxopts::value<std::string>()->default_value("300"))
      ("on-term", "On SIGTERM/SIGINT: finish or cancel the in-flight batches (a second signal exits at once)",
       cxxopts::value<std::string>()->default_value("finish"))
      ("sls", "Default of the stability learning system for requests: on or off (default off)",
       cxxopts::value<std::string>())
      ("settings", "Episode settings for every request (JSON object, inline or @FILE; see docs/controller.md)",
       cxxopts::value<std::string>());
  add_backend_options(options);
  add_model_options(options);
  cxxopts::ParseResult args;
  if (!parse_or_help(options, argc, argv, args)) return 0;
  Backend backend(args);  // with --backend mpi, a worker rank evaluates until rank 0 is done
  if (backend.worker_exit()) return *backend.worker_exit();

  evaluator::ServerSettings settings;
  const int max_batch = integer_option(args, "max-batch");
  const int max_line = integer_option(args, "max-line-bytes");
  const int max_clients = integer_option(args, "max-clients");
  if (max_batch < 1) throw UsageError("--max-batch must be at least 1");
  if (max_line < 64) throw UsageError("--max-line-bytes must be at least 64");
  if (max_clients < 1 || max_clients > 1024) throw UsageError("--max-clients must be in [1, 1024]");
  const int max_queued = integer_option(args, "max-queued-batches");
  if (max_queued < 1 || max_queued > 100000) throw UsageError("--max-queued-batches must be in [1, 100000]");
  settings.max_queued_batches = static_cast<std::size_t>(max_queued);
  settings.write_stall_timeout_s = number_option(args, "write-timeout");
  if (!(settings.write_stall_timeout_s > 0 && settings.write_stall_timeout_s <= 1e7))
    throw UsageError("--write-timeout must be in (0, 1e7] seconds");
  settings.idle_timeout_s = number_option(args, "idle-timeout");
  if (!(settings.idle_timeout_s >= 0 && settings.idle_timeout_s <= 1e7))
    throw UsageError("--idle-timeout must be in [0, 1e7] seconds");
  settings.limits.max_batch = static_cast<std::size_t>(max_batch);
  settings.max_line_bytes = static_cast<std::size_t>(max_line);
  const std::string on_term = string_option(args, "on-term");
  if (on_term != "finish" && on_term != "cancel") throw UsageError("--on-term: expected 'finish' or 'cancel', got '" + on_term + "'");
  settings.cancel_on_terminate = on_term == "cancel";
  apply_settings_option(args, settings.episode);
  if (args.count("sls")) settings.episode.sls.enabled = on_off_option(args, "sls");
  if (const std::string why = evaluator::validate(settings); !why.empty()) throw UsageError(why);
  int port = -1;
  if (args.count("listen")) {
    port = integer_option(args, "listen");
    if (port < 0 || port > 65535) throw UsageError("--listen: the port must be in [0, 65535]");
  }
  const robot_model::RobotModel model = load_model(args);

  // SIGUSR1 too: mpirun forwards it to every rank, where SIGTERM would end the job.
  for (int s : {SIGINT, SIGTERM, SIGUSR1}) std::signal(s, request_terminate);
  std::signal(SIGPIPE, SIG_IGN);  // a client that went away is a failed write, not a dead server
  evaluator::Server server(model, settings, backend.pool(model), &terminate_requested);
  if (port < 0) {
    if (!evaluator::serve_stdio(server))
      throw std::runtime_error("writing standard output failed: the answers after that were lost");
  } else {
    evaluator::serve_tcp(server, port, max_clients, [](int bound) {
      nlohmann::json line = evaluator::server_response("listening", nullptr);
      line["host"] = "127.0.0.1";
      line["port"] = bound;
      print_json_line(line);
      std::cerr << "eros serve: listening on 127.0.0.1:" << bound << '\n';
    });
  }
  return 0;
}

}  // namespace eros::cli
