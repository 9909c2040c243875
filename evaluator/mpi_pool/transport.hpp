#pragma once
// Messages between the ranks of an MPI job, as the evaluation pool on MPI needs them: byte
// strings with a tag, to one rank or from any. The MPI implementation lives in a module
// loaded only for `--backend mpi` (mpi_module.hpp), so that nothing else links or starts
// MPI; tests use an in-process implementation.

#include <optional>
#include <string>

namespace eros::evaluator::mpi {

/// What a message is (the MPI tag).
enum class Tag : int {
  hello = 1,      ///< worker -> driver: ready, with its number of evaluation threads
  job = 2,        ///< driver -> worker: one evaluation (job id, genome, settings)
  result = 3,     ///< worker -> driver: one outcome, keyed by its job id
  heartbeat = 4,  ///< either way: still here
  stop = 5,       ///< driver -> worker: no more jobs, exit
};

struct Message {
  int source = -1;
  Tag tag = Tag::heartbeat;
  std::string bytes;
};

/// One rank's end. Not thread-safe: one thread at a time (the callers lock).
class Transport {
 public:
  virtual ~Transport() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  /// Queues `bytes` for `destination` and returns at once (the send completes in the
  /// background; the bytes are copied).
  virtual void send(int destination, Tag tag, const std::string& bytes) = 0;
  /// The next message from any rank, waiting at most `timeout_ms`; none on timeout.
  virtual std::optional<Message> receive(int timeout_ms) = 0;
  /// Ends the whole job after printing `why` on stderr (a lost peer cannot be recovered
  /// from under Open MPI 4.1). Does not return.
  [[noreturn]] virtual void abort(const std::string& why) = 0;
};

}  // namespace eros::evaluator::mpi
