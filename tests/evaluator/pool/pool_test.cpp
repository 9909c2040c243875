// The evaluation pool's cancellation and its behaviour when the caller's callback throws.

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include <catch2/catch.hpp>

#include "evaluator/pool/pool.hpp"
#include "tests/test_support.hpp"

namespace evaluator = eros::evaluator;

namespace {
std::vector<evaluator::EvaluationJob> jobs_of(int n, const evaluator::EpisodeSettings& settings) {
  return std::vector<evaluator::EvaluationJob>(n, {{1.5, 1.5, 1.5, 1.5, 1.5, 1.5, 1.5}, &settings});
}
}  // namespace

TEST_CASE("pool: a cancelled batch skips the jobs not yet started and counts only real evaluations") {
  evaluator::EpisodeSettings settings;
  settings.seconds = 0.3;
  const auto jobs = jobs_of(12, settings);
  std::atomic<bool> cancel{false}, first{true};
  // Every job after the first waits until the caller has cancelled: however slowly the caller
  // runs, each of the 2 threads starts at most one job after the first one ends.
  evaluator::EvaluationPool pool(eros::test::eros_model(), 2, [&](int, const evaluator::EvaluationJob& job) {
    if (!first.exchange(false))
      while (!cancel) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return evaluator::EvaluationPool::evaluate_one(eros::test::eros_model(), job);
  });
  int seen = 0;
  const auto out = pool.evaluate(
      jobs, [&](std::size_t, const evaluator::EvaluationOutcome&) { cancel = ++seen >= 1; }, &cancel);
  int cancelled = 0;
  for (const auto& o : out) {
    if (o.cancelled) {
      ++cancelled;
      CHECK_FALSE(o.result.valid);
      CHECK(o.result.reason == "cancelled");
    }
  }
  CHECK(cancelled >= 12 - 3);  // the first, and one more each thread had started
  CHECK(pool.evaluations_done() == static_cast<std::uint64_t>(12 - cancelled));
  CHECK(pool.queue_depth() == 0);
}

TEST_CASE("pool: a throwing callback stops the batch safely, and the pool goes on") {
  evaluator::EvaluationPool pool(eros::test::eros_model(), 2);
  evaluator::EpisodeSettings settings;
  settings.seconds = 0.3;
  {
    const auto jobs = jobs_of(10, settings);
    CHECK_THROWS_WITH(pool.evaluate(jobs, [](std::size_t, const evaluator::EvaluationOutcome&) {
      throw std::runtime_error("callback failed");
    }),
                      "callback failed");
  }  // the jobs are gone: no worker may still touch them (ASan checks this in CI)
  const auto again = jobs_of(3, settings);
  const auto out = pool.evaluate(again);
  for (const auto& o : out) CHECK(o.result.valid);
}

TEST_CASE("the pool turns a failing evaluation into an invalid result and keeps going") {
  evaluator::EvaluationPool pool(eros::test::eros_model(), 2);
  evaluator::EpisodeSettings settings;
  settings.seconds = 0.2;
  std::vector<evaluator::EvaluationJob> jobs = {{{1.5, 1.5, 1.5, 1.5, 1.5, 1.5, 1.5}, &settings},
                                                {{1.5, 1.5}, &settings},  // wrong length
                                                {{1.5, 1.5, 1.5, 1.5, 1.5, 1.5, 9.0}, &settings}};
  std::vector<std::size_t> order;
  const auto out = pool.evaluate(jobs, [&](std::size_t i, const evaluator::EvaluationOutcome&) { order.push_back(i); });
  REQUIRE(out.size() == 3);
  CHECK(out[0].result.valid);
  CHECK_FALSE(out[1].result.valid);
  CHECK_THAT(out[1].result.reason, Catch::Contains("7 genes"));
  CHECK(out[1].result.fitness.total == evaluator::kInvalidFitness);
  CHECK_FALSE(out[2].result.valid);
  CHECK(order.size() == 3);
  CHECK_THAT(out[2].result.reason, Catch::Contains("S7"));
  // Results are those of a single-threaded evaluation.
  CHECK(out[0].result.distance_m == evaluator::EvaluationPool::evaluate_one(eros::test::eros_model(), jobs[0]).result.distance_m);
}

TEST_CASE("pool: the CPG check runs with the episode only when the job asks, and a bad genome has none") {
  evaluator::EvaluationPool pool(eros::test::eros_model(), 2);
  evaluator::EpisodeSettings settings;
  settings.seconds = 0.2;
  const evaluator::Genome genome{1.5, 1.5, 1.5, 1.5, 1.5, 1.5, 1.5};
  const auto out = pool.evaluate({{genome, &settings, true}, {genome, &settings}, {{1.5, 1.5}, &settings, true}});
  REQUIRE(out[0].cpg);
  const auto direct = evaluator::check_cpg(evaluator::EpisodeModel(eros::test::eros_model(), settings), genome);
  CHECK(out[0].cpg->frequency_hz == direct.frequency_hz);
  CHECK(out[0].cpg->min_amplitude == direct.min_amplitude);
  CHECK(out[0].cpg->oscillates == direct.oscillates);
  CHECK(out[0].result.distance_m == out[1].result.distance_m);  // the check leaves the episode alone
  CHECK_FALSE(out[1].cpg);
  CHECK_FALSE(out[2].result.valid);
  CHECK_FALSE(out[2].cpg);
}
