// The MPI module (liberos_mpi.so): the Transport on MPI_COMM_WORLD. Built only when CMake
// finds MPI, and loaded only for `--backend mpi` (mpi_module.hpp).

#include <mpi.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <list>
#include <thread>

#include "evaluator/mpi_pool/transport.hpp"

namespace eros::evaluator::mpi {
namespace {

class MpiTransport final : public Transport {
 public:
  MpiTransport() {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  ~MpiTransport() override {
    // Let the last sends (the stop messages) go out, for a bounded time, then finish.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (!pending_.empty() && std::chrono::steady_clock::now() < deadline) {
      progress();
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    MPI_Finalize();
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }

  void send(int destination, Tag tag, const std::string& bytes) override {
    progress();
    pending_.emplace_back(bytes, MPI_REQUEST_NULL);
    auto& [buffer, request] = pending_.back();
    MPI_Isend(buffer.data(), static_cast<int>(buffer.size()), MPI_BYTE, destination, static_cast<int>(tag),
              MPI_COMM_WORLD, &request);
  }

  std::optional<Message> receive(int timeout_ms) override {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    for (;;) {
      progress();
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
      if (flag) {
        int count = 0;
        MPI_Get_count(&status, MPI_BYTE, &count);
        Message m;
        m.source = status.MPI_SOURCE;
        m.tag = static_cast<Tag>(status.MPI_TAG);
        m.bytes.resize(static_cast<std::size_t>(count));
        MPI_Recv(m.bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        return m;
      }
      if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::microseconds(500));  // poll, never spin a core
    }
  }

  [[noreturn]] void abort(const std::string& why) override {
    std::cerr << "eros: rank " << rank_ << ": " << why << std::endl;
    MPI_Abort(MPI_COMM_WORLD, 1);
    std::_Exit(1);
  }

 private:
  // Frees the buffers of the sends that have completed.
  void progress() {
    for (auto it = pending_.begin(); it != pending_.end();) {
      int done = 0;
      MPI_Test(&it->second, &done, MPI_STATUS_IGNORE);
      it = done ? pending_.erase(it) : std::next(it);
    }
  }
  int rank_ = 0, size_ = 0;
  std::list<std::pair<std::string, MPI_Request>> pending_;  // list: buffers stay where MPI was told
};

}  // namespace
}  // namespace eros::evaluator::mpi

extern "C" eros::evaluator::mpi::Transport* eros_mpi_start(char* error, unsigned long error_size) {
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided) != MPI_SUCCESS) {
    std::snprintf(error, error_size, "MPI_Init_thread failed");
    return nullptr;
  }
  if (provided < MPI_THREAD_SERIALIZED) {
    std::snprintf(error, error_size, "this MPI gives thread level %d, eros needs MPI_THREAD_SERIALIZED", provided);
    MPI_Finalize();
    return nullptr;
  }
  return new eros::evaluator::mpi::MpiTransport();
}
