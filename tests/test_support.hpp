#pragma once
// Shared by the tests: the EROS model, loaded once; a temporary directory that cleans up
// after itself; waiting for a condition with a deadline instead of sleeping.

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>
#include <thread>

#include <catch2/catch.hpp>

#include "robot_model/robot_model.hpp"

namespace eros::test {

/// The model of the source tree (the binary's own lookup is tested in cli_test).
inline std::string urdf_path() { return EROS_SOURCE_DIR "/robot_model/eros.urdf"; }

inline const robot_model::RobotModel& eros_model() {
  static const robot_model::RobotModel model = robot_model::load_robot_model(urdf_path());
  return model;
}

/// A new, empty directory under the system's temp directory, removed with everything in it
/// when the object goes out of scope, also when a REQUIRE fails and unwinds the test.
/// Its name carries the process id and a counter, so tests running in parallel processes
/// (ctest -j) or several in one process never share a directory.
class TempDir {
 public:
  explicit TempDir(const std::string& stem = "eros_test") {
    static std::atomic<unsigned> counter{0};
    const std::filesystem::path base = std::filesystem::temp_directory_path();
    for (int attempt = 0;; ++attempt) {
      path_ = base / (stem + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
      // false: left behind by an earlier process that had the same pid; take the next name.
      if (std::filesystem::create_directory(path_)) break;
      if (attempt == 1000) FAIL("cannot make a fresh temp directory like " << path_);
    }
  }
  ~TempDir() {
    std::error_code error;
    std::filesystem::remove_all(path_, error);
    if (error) std::cerr << "warning: could not remove " << path_ << ": " << error.message() << '\n';
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string str() const { return path_.string(); }
  /// The path of `name` inside the directory (nothing is created).
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

/// How often the waits below look again.
inline constexpr std::chrono::milliseconds kPollInterval{5};

/// Polls `condition` every few ms until it holds; fails the test, saying what it waited for,
/// when `timeout` passes first.
template <class Condition>
void wait_until(Condition&& condition, std::chrono::milliseconds timeout, const std::string& what) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!condition()) {
    if (std::chrono::steady_clock::now() > deadline)
      FAIL("timed out after " << timeout.count() / 1000.0 << " s waiting for " << what);
    std::this_thread::sleep_for(kPollInterval);
  }
}

}  // namespace eros::test
