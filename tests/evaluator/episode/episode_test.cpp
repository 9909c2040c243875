#include "evaluator/episode/episode.hpp"

#include <cmath>
#include <numbers>
#include <thread>

#include <catch2/catch.hpp>

#include "tests/test_support.hpp"

#include "robot_model/cpg/cpg_analysis.hpp"

using namespace eros;

namespace {

using eros::test::eros_model;

}  // namespace

TEST_CASE("the default genome walks at least 1 m in 9 s without falling, drifting under 0.25 m") {
  const evaluator::EpisodeResult r = evaluator::run_episode(eros_model(), evaluator::WalkingProblem::default_genome(), {});
  CHECK(r.valid);
  CHECK_FALSE(r.fell);
  CHECK(r.sim_seconds == Approx(9.0));
  CHECK(r.distance_m >= 1.0);
  CHECK(std::abs(r.lateral_drift_m) < 0.25);
  CHECK(r.mean_velocity_mps == Approx(r.distance_m / 9.0));
  CHECK(r.fitness.tilt_pitch < 0.05);
  CHECK(r.fitness.tilt_roll < 0.05);
  CHECK(r.fitness.velocity_shortfall == Approx(0.5 - r.mean_velocity_mps));
}

TEST_CASE("the default walk has the phases of Fig. 12") {
  const auto& model = eros_model();
  evaluator::EpisodeSettings settings;
  std::vector<std::vector<double>> angle(model.joints().size());
  const evaluator::EpisodeResult r = evaluator::run_episode(evaluator::EpisodeModel(model, settings), evaluator::WalkingProblem::default_genome(),
                                                            [&](const evaluator::EpisodeData& t) {
                                                              if (t.time_s < 4.0) return;  // past the start-up ramp
                                                              for (std::size_t j = 0; j < angle.size(); ++j)
                                                                angle[j].push_back(t.sensors.joint_angle_rad[j]);
                                                            });
  REQUIRE_FALSE(r.fell);
  const double dt = settings.world.time_step_s;
  const auto& left_hip = angle[model.joint_index("left_hip_pitch")];
  const double stride_hz = cpg::crossing_frequency(left_hip, dt);
  INFO("stride frequency " << stride_hz << " Hz, step frequency " << 2 * stride_hz << " Hz");
  CHECK(stride_hz == Approx(1.9).epsilon(0.1));  // two steps per CPG cycle: about 3.8 steps/s
  for (const char* joint : {"hip_pitch", "knee", "ankle_pitch"}) {
    INFO(joint);
    const double lag = cpg::phase_lag_deg(angle[model.joint_index(std::string("left_") + joint)],
                               angle[model.joint_index(std::string("right_") + joint)], stride_hz, dt);
    CHECK(cpg::phase_distance_deg(lag, 180) <= 30);
  }
  for (const char* joint : {"hip_roll", "ankle_roll"}) {
    INFO(joint);
    const double lag = cpg::phase_lag_deg(angle[model.joint_index(std::string("left_") + joint)],
                               angle[model.joint_index(std::string("right_") + joint)], stride_hz, dt);
    CHECK(cpg::phase_distance_deg(lag, 0) <= 30);
  }
}

TEST_CASE("an episode is a pure function of its inputs, whichever thread runs it") {
  evaluator::EpisodeSettings settings;
  settings.seconds = 2;
  const evaluator::Genome g = {1.3, 1.6, 1.9, 1.4, 2.0, 1.5, 1.2};
  const auto first = evaluator::run_episode(eros_model(), g, settings);
  evaluator::EpisodeResult on_thread[2];
  std::thread a([&] { on_thread[0] = evaluator::run_episode(eros_model(), g, settings); });
  std::thread b([&] { on_thread[1] = evaluator::run_episode(eros_model(), g, settings); });
  a.join();
  b.join();
  for (const auto& other : on_thread) {
    CHECK(other.distance_m == first.distance_m);
    CHECK(other.lateral_drift_m == first.lateral_drift_m);
    CHECK(other.fitness.total == first.fitness.total);
  }
}

TEST_CASE("genomes of the wrong length, NaN or out of range are rejected with the gene named") {
  const evaluator::WalkingProblem problem;
  CHECK(problem.check({1, 1, 1, 1, 1, 1, 1}).empty());
  CHECK_THAT(problem.check({1, 1, 1}), Catch::Contains("7 genes"));
  CHECK_THAT(problem.check({1, 1, std::nan(""), 1, 1, 1, 1}), Catch::Contains("gene S3"));
  CHECK_THAT(problem.check({1, 1, 1, 1, 1, 1, 2.6}), Catch::Contains("S7") && Catch::Contains("outside"));
  CHECK_THROWS_AS(evaluator::run_episode(eros_model(), {0.5, 1, 1, 1, 1, 1, 1}, {}), std::invalid_argument);
}

TEST_CASE("a diverged simulation is an invalid result with the worst fitness, not a crash") {
  evaluator::EpisodeSettings settings;
  settings.seconds = 2;
  // Servo torques are bounded, so the body cannot really blow up; a runaway threshold set
  // below a walking speed makes the divergence check fire on an ordinary episode.
  settings.runaway_speed_mps = 0.05;
  const auto r = evaluator::run_episode(eros_model(), evaluator::WalkingProblem::default_genome(), settings);
  INFO(r.reason);
  CHECK_FALSE(r.valid);
  CHECK_THAT(r.reason, Catch::Contains("diverged"));
  CHECK(r.fitness.total == evaluator::kInvalidFitness);
}
