// How often each side of the pool on MPI polls: fast only while someone waits.

#include <catch2/catch.hpp>

#include "evaluator/mpi_pool/poll_pace.hpp"

using eros::evaluator::mpi::Need;
using eros::evaluator::mpi::PollPace;
using namespace std::chrono_literals;

TEST_CASE("poll pace: urgent polls every 200 us, busy a quarter of a recent episode within [200 us, 10 ms]") {
  PollPace pace;
  const auto now = PollPace::Clock::now();
  CHECK(pace.next(Need::urgent, now) == 200us);
  CHECK(pace.next(Need::busy, now) == 200us);  // no episode seen yet: as if it were short
  pace.episode_took(20.0);
  CHECK(pace.next(Need::busy, now) == 5000us);
  pace.episode_took(10.0);  // a moving average: 0.8 x 20 + 0.2 x 10 = 18 ms
  CHECK(pace.next(Need::busy, now) == 4500us);
  for (int i = 0; i < 100; ++i) pace.episode_took(400.0);
  CHECK(pace.next(Need::busy, now) == 10000us);
  for (int i = 0; i < 100; ++i) pace.episode_took(0.1);
  CHECK(pace.next(Need::busy, now) == 200us);
  pace.episode_took(-1.0);  // not a time: ignored
  CHECK(pace.next(Need::busy, now) == 200us);
  CHECK(pace.next(Need::urgent, now) == 200us);
}

TEST_CASE("poll pace: idle polls fast for 50 ms after the last message, then backs off to 10 ms") {
  PollPace pace;
  const auto start = PollPace::Clock::now();
  pace.activity(start);
  CHECK(pace.next(Need::idle, start + 10ms) == 200us);
  CHECK(pace.next(Need::idle, start + 49ms) == 200us);
  CHECK(pace.next(Need::idle, start + 51ms) == 400us);
  CHECK(pace.next(Need::idle, start + 52ms) == 800us);
  std::chrono::microseconds last{};
  for (int i = 0; i < 20; ++i) last = pace.next(Need::idle, start + 60ms);
  CHECK(last == 10000us);
  pace.activity(start + 100ms);  // a message: fast again
  CHECK(pace.next(Need::idle, start + 101ms) == 200us);
  CHECK(pace.next(Need::idle, start + 151ms) == 400us);
}
