#pragma once
// The pool's transport inside one process, for tests without mpirun: ranks are threads,
// each with a mailbox. Abort throws (there is no job to end).

#include <chrono>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "evaluator/mpi_pool/transport.hpp"

namespace eros::test {

class LocalNetwork {
 public:
  explicit LocalNetwork(int ranks) : boxes_(static_cast<std::size_t>(ranks)) {}
  int size() const { return static_cast<int>(boxes_.size()); }
  void post(int to, evaluator::mpi::Message m) {
    std::lock_guard<std::mutex> lock(mutex_);
    boxes_.at(static_cast<std::size_t>(to)).push_back(std::move(m));
    arrived_.notify_all();
  }
  std::optional<evaluator::mpi::Message> take(int rank, int timeout_ms) {
    std::unique_lock<std::mutex> lock(mutex_);
    auto& box = boxes_.at(static_cast<std::size_t>(rank));
    if (!arrived_.wait_for(lock, std::chrono::milliseconds(timeout_ms), [&] { return !box.empty(); }))
      return std::nullopt;
    evaluator::mpi::Message m = std::move(box.front());
    box.pop_front();
    return m;
  }

 private:
  std::mutex mutex_;
  std::condition_variable arrived_;
  std::vector<std::deque<evaluator::mpi::Message>> boxes_;
};

struct Aborted : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class LocalTransport final : public evaluator::mpi::Transport {
 public:
  LocalTransport(LocalNetwork& network, int rank) : network_(network), rank_(rank) {}
  int rank() const override { return rank_; }
  int size() const override { return network_.size(); }
  void send(int destination, evaluator::mpi::Tag tag, const std::string& bytes) override {
    network_.post(destination, {rank_, tag, bytes});
  }
  std::optional<evaluator::mpi::Message> receive(int timeout_ms) override { return network_.take(rank_, timeout_ms); }
  [[noreturn]] void abort(const std::string& why) override { throw Aborted(why); }

 private:
  LocalNetwork& network_;
  int rank_;
};

}  // namespace eros::test
