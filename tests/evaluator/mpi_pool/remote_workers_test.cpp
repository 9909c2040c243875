// The pool on MPI without MPI: worker ranks as threads on an in-process transport, driven
// by RemoteWorkers behind an ordinary EvaluationPool. Outcomes must be the thread pool's.

#include <thread>

#include <catch2/catch.hpp>

#include "evaluator/episode/result_json.hpp"
#include "evaluator/mpi_pool/remote_workers.hpp"
#include "evaluator/mpi_pool/wire.hpp"
#include "evaluator/mpi_pool/worker.hpp"
#include "tests/evaluator/mpi_pool/local_transport.hpp"
#include "tests/test_support.hpp"

using namespace eros::evaluator;

TEST_CASE("pool on MPI: each outcome is the one the thread pool gives, whatever rank ran it") {
  EpisodeSettings settings;
  settings.seconds = 0.5;
  std::vector<EvaluationJob> jobs;
  for (int i = 0; i < 12; ++i) jobs.push_back({{1.2 + 0.05 * i, 1.23, 1.901, 1.676, 2.158, 1.39, 1.12}, &settings});
  jobs.push_back({{1.5, 1.5, 1.5}, &settings});  // the episode throws: an invalid result, as on threads
  EvaluationPool threads(eros::test::eros_model(), 2);
  const auto expected = threads.evaluate(jobs);

  eros::test::LocalNetwork network(3);
  std::vector<eros::test::LocalTransport> ends;
  for (int r = 0; r < 3; ++r) ends.emplace_back(network, r);
  std::vector<int> exits(3, -1);
  std::thread worker1([&] { exits[1] = mpi::run_worker(eros::test::eros_model(), ends[1], 1); });
  std::thread worker2([&] { exits[2] = mpi::run_worker(eros::test::eros_model(), ends[2], 2); });
  {
    mpi::RemoteWorkers workers(ends[0]);
    CHECK(workers.worker_threads() == 3);  // one thread on rank 1, two on rank 2
    CHECK(workers.slots() == 3 * mpi::kJobsPerThread);
    EvaluationPool pool(eros::test::eros_model(), workers.slots(), workers.executor());
    std::vector<std::size_t> order;
    const auto got = pool.evaluate(jobs, [&](std::size_t i, const EvaluationOutcome&) { order.push_back(i); });
    REQUIRE(got.size() == expected.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
      INFO("job " << i);
      CHECK(result_fields(got[i].result) == result_fields(expected[i].result));
      CHECK(got[i].result.fitness.total == expected[i].result.fitness.total);
    }
    CHECK_FALSE(got.back().result.valid);
    CHECK_THAT(got.back().result.reason, Catch::StartsWith("evaluation failed"));
    CHECK(order.size() == jobs.size());
    CHECK(pool.evaluations_done() == jobs.size());
  }  // stops the workers
  worker1.join();
  worker2.join();
  CHECK(exits[1] == 0);
  CHECK(exits[2] == 0);
}

TEST_CASE("pool on MPI: a worker rank that never reports ends the job, naming how many did") {
  eros::test::LocalNetwork network(3);
  eros::test::LocalTransport driver(network, 0), worker(network, 1);
  worker.send(0, mpi::Tag::hello, mpi::encode_count(1));  // rank 2 stays silent
  mpi::LivenessSettings quick;
  quick.silence_s = 0.3;
  CHECK_THROWS_WITH(mpi::RemoteWorkers(driver, quick), Catch::Contains("only 1 of 2 worker ranks reported"));
}

TEST_CASE("pool on MPI: a worker whose rank 0 goes silent stops by itself") {
  eros::test::LocalNetwork network(2);
  eros::test::LocalTransport worker(network, 1);
  mpi::LivenessSettings quick;
  quick.silence_s = 0.3;
  quick.heartbeat_s = 0.1;
  const auto start = std::chrono::steady_clock::now();
  CHECK(mpi::run_worker(eros::test::eros_model(), worker, 1, quick) == 1);
  CHECK(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() < 5);
}
