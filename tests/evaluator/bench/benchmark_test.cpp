#include "evaluator/bench/benchmark.hpp"

#include <catch2/catch.hpp>
#include "tests/test_support.hpp"

using namespace eros;

TEST_CASE("stat_of gives median and range") {
  const auto s = evaluator::stat_of({5, 1, 3, 9});
  CHECK(s.median == 4);
  CHECK(s.min == 1);
  CHECK(s.max == 9);
  CHECK(evaluator::stat_of({2, 7, 1}).median == 2);
  CHECK_THROWS(evaluator::stat_of({}));
}

TEST_CASE("the benchmark measures every servo mode and step, and the robot stands through it") {
  // Structure and sanity only: speed is reported by `eros bench`, never asserted in a test.
  const auto model = robot_model::load_robot_model(eros::test::urdf_path());
  evaluator::BenchSettings settings;
  settings.repeats = 2;
  settings.timed_seconds = 0.1;
  settings.settle_seconds = 0.1;
  settings.builds_per_repeat = 3;
  settings.time_steps_s = {0.001};
  settings.episode_seconds = 0.2;
  settings.pool_evaluations = 2;
  const auto r = evaluator::run_benchmark(model, settings);
  REQUIRE(r.step_costs.size() == 2);
  for (const auto& c : r.step_costs) {
    CHECK(c.stood);
    CHECK(c.us_per_step.min > 0);
    CHECK(c.us_per_step.min <= c.us_per_step.median);
    CHECK(c.us_per_step.median <= c.us_per_step.max);
  }
  CHECK(r.bytes_per_world.median > 10'000);  // a world with 19 colliders and 18 motors is not free
  CHECK(r.build_teardown_us.median > 0);
  CHECK(r.episode.episode_ms.median > 0);
  CHECK(r.episode.replay_ms.median > 0);
  CHECK(r.pool.one_thread_eval_per_s.median > 0);
  CHECK(r.pool.ratio.median > 0);
  settings.repeats = 0;
  CHECK_THROWS_WITH(evaluator::run_benchmark(model, settings), Catch::Contains("repeats"));
}
