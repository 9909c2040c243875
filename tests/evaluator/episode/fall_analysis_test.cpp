// How a fall happened (FallRecorder): on made-up histories, then on a real fall on bumps.

#include "evaluator/episode/fall_analysis.hpp"

#include <catch2/catch.hpp>

#include "evaluator/episode/episode.hpp"
#include "tests/test_support.hpp"

using namespace eros;
using evaluator::FallAnalysis;
using evaluator::FallRecorder;

namespace {

robot_model::SensorReadings reading(double roll, double pitch, double left_n, double right_n, double roll_rate = 0) {
  robot_model::SensorReadings s;
  s.torso_roll_rad = roll;
  s.torso_pitch_rad = pitch;
  s.torso_angular_velocity_rad_s = {roll_rate, 0, 0};
  for (int c = 0; c < 4; ++c) {
    s.sole_force_n[static_cast<std::size_t>(c)] = left_n / 4;
    s.sole_force_n[static_cast<std::size_t>(4 + c)] = right_n / 4;
  }
  return s;
}

}  // namespace

TEST_CASE("a roll to the right over the loaded right foot is an outward fall, with its onset and single support") {
  FallRecorder recorder(0.01, 2.0);
  double t = 0;
  for (int i = 0; i < 50; ++i, t += 0.01) recorder.record(t, reading(0.0, 0.0, 15, 15));   // double support to 0.49 s
  for (int i = 0; i < 20; ++i, t += 0.01) recorder.record(t, reading(0.05, 0.0, 0, 30));   // right stance from 0.50 s
  for (int i = 0; i < 60; ++i, t += 0.01) recorder.record(t, reading(0.11 + 0.01 * i, 0.0, 0, 30, 1.5));  // tipping
  const FallAnalysis f = recorder.analyse();
  CHECK(f.direction == "outward");
  CHECK(f.side == "right");
  CHECK(f.stance == "right");
  CHECK(f.onset_s == Approx(0.69));          // the last tick within 0.1 rad
  CHECK(f.single_support_s == Approx(0.69 - 0.49));  // double support until 0.49 s
  CHECK(f.first_sign == "roll_rate");  // at 0.70 s roll and roll rate show together; the rate is listed first
  CHECK(f.first_sign_s == Approx(0.70));
}

TEST_CASE("a roll toward the lifted foot is inward; a pitch fall is forward or backward") {
  FallRecorder inward(0.01, 1.0);
  for (int i = 0; i < 80; ++i) inward.record(0.01 * i, reading(-0.01 * i, 0.0, 0, 30));
  const FallAnalysis a = inward.analyse();
  CHECK(a.direction == "inward");
  CHECK(a.side == "left");
  CHECK(a.stance == "right");
  FallRecorder backward(0.01, 1.0);
  for (int i = 0; i < 80; ++i) backward.record(0.01 * i, reading(0.0, -0.01 * i, 15, 15));
  const FallAnalysis b = backward.analyse();
  CHECK(b.direction == "backward");
  CHECK(b.side.empty());
  CHECK(b.stance == "both");
  CHECK(b.single_support_s == -1);
}

TEST_CASE("the paper's walk on 1 cm bumps falls outward over its stance foot, and the result says so", "[slow]") {
  evaluator::EpisodeSettings settings;
  settings.terrain.roughness_m = 0.01;
  settings.terrain.seed = 90001;
  const evaluator::EpisodeResult r =
      evaluator::run_episode(evaluator::EpisodeModel(test::eros_model(), settings), evaluator::WalkingProblem::default_genome());
  REQUIRE(r.fell);
  REQUIRE(r.fall);
  INFO("fell at " << *r.fall_time_s << " s: " << r.fall->direction << " " << r.fall->side << ", stance " << r.fall->stance
                  << ", onset " << r.fall->onset_s << " s, first sign " << r.fall->first_sign);
  CHECK(r.fall->direction == "outward");
  CHECK(r.fall->stance == r.fall->side);
  CHECK(r.fall->onset_s < *r.fall_time_s);
  CHECK(r.fall->onset_s > *r.fall_time_s - 1.0);
  CHECK(r.fall->first_sign_s <= r.fall->onset_s + 0.1);
  // An upright walk has no fall analysis.
  const evaluator::EpisodeResult upright =
      evaluator::run_episode(evaluator::EpisodeModel(test::eros_model(), {}), evaluator::WalkingProblem::default_genome());
  CHECK_FALSE(upright.fall);
}
