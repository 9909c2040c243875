// Episodes on uneven ground: the fall test measures height above the ground, the soles
// carry the robot as on the plane, and the ground is the same wherever the episode runs.

#include <cmath>
#include <numeric>

#include <catch2/catch.hpp>

#include "evaluator/episode/episode.hpp"
#include "evaluator/pool/pool.hpp"
#include "tests/test_support.hpp"

using namespace eros;
using eros::test::eros_model;

namespace {
evaluator::EpisodeSettings on(const engine::TerrainSettings& terrain, double seconds = 9.0) {
  evaluator::EpisodeSettings s;
  s.seconds = seconds;
  s.terrain = terrain;
  return s;
}

engine::TerrainSettings bumps(double roughness_m, int seed = 1) {
  engine::TerrainSettings t;
  t.roughness_m = roughness_m;
  t.seed = seed;
  return t;
}

// The mean over an episode's ticks of the eight sole sensors' sum (N), and the torso's last z.
struct Walk {
  evaluator::EpisodeResult result;
  double mean_sole_sum_n = 0;
  double start_z_m = 0, end_z_m = 0;
};

Walk walk(const evaluator::EpisodeSettings& settings) {
  const evaluator::EpisodeModel model(eros_model(), settings);
  evaluator::EpisodeData data(model, evaluator::WalkingProblem::default_genome());
  Walk w;
  w.start_z_m = data.sensors.torso_position_m.z();
  double sum = 0;
  long long ticks = 0;
  while (!data.done()) {
    evaluator::step_control(model, data);
    evaluator::step_physics(model, data);
    sum += std::accumulate(data.sensors.sole_force_n.begin(), data.sensors.sole_force_n.end(), 0.0);
    ++ticks;
  }
  w.result = evaluator::result_of(model, data);
  w.mean_sole_sum_n = sum / static_cast<double>(ticks);
  w.end_z_m = data.sensors.torso_position_m.z();
  return w;
}
}  // namespace

TEST_CASE("terrain: flat by default; the episode's ground is built once per model") {
  CHECK(evaluator::EpisodeModel(eros_model(), {}).terrain() == nullptr);
  const evaluator::EpisodeModel rough(eros_model(), on(bumps(0.002)));
  REQUIRE(rough.terrain());
  CHECK(rough.terrain()->max_height_m <= 0.002);
  evaluator::EpisodeSettings bad = on(bumps(0.5));
  CHECK_THROWS_WITH(evaluator::EpisodeModel(eros_model(), bad), Catch::Contains("terrain.roughness_m"));
}

TEST_CASE("terrain: 30 s down a 3° slope is no fall, though the torso ends far below its start", "[slow]") {
  engine::TerrainSettings downhill;
  downhill.slope_deg = -3;
  const Walk w = walk(on(downhill, 30.0));
  CHECK(w.result.valid);
  CHECK_FALSE(w.result.fell);
  CHECK(w.result.distance_m > 6.0);
  // Measured from z = 0 the torso would have "fallen": it is lower than 0.7 of its start height.
  CHECK(w.end_z_m < 0.7 * w.start_z_m);
}

TEST_CASE("terrain: on 2 mm bumps the default genome still walks, and its soles carry its weight as on the plane") {
  const double weight_n = eros_model().total_mass_kg() * evaluator::EpisodeSettings{}.world.gravity_mps2;
  const Walk flat = walk(on({}));
  const Walk rough = walk(on(bumps(0.002)));
  CHECK_FALSE(rough.result.fell);
  CHECK(rough.result.distance_m > 1.0);
  CHECK(rough.result.distance_m != flat.result.distance_m);  // the bumps are felt
  // Over a whole walk the ground carries the weight on average (the body does not rise or sink).
  CHECK(flat.mean_sole_sum_n == Approx(weight_n).epsilon(0.03));
  CHECK(rough.mean_sole_sum_n == Approx(weight_n).epsilon(0.03));
}

TEST_CASE("terrain: the same ground on every thread, another seed another walk") {
  const evaluator::EpisodeSettings a = on(bumps(0.003, 4), 4.0), b = on(bumps(0.003, 5), 4.0);
  const evaluator::Genome genome = evaluator::WalkingProblem::default_genome();
  evaluator::EvaluationPool pool(eros_model(), 2);
  const auto out = pool.evaluate({{genome, &a}, {genome, &b}, {genome, &a}, {genome, &b}});
  const auto alone = evaluator::EvaluationPool::evaluate_one(eros_model(), {genome, &a});
  CHECK(out[0].result.distance_m == alone.result.distance_m);
  CHECK(out[2].result.distance_m == alone.result.distance_m);
  CHECK(out[0].result.fitness.total == out[2].result.fitness.total);
  CHECK(out[1].result.distance_m == out[3].result.distance_m);
  CHECK(out[0].result.distance_m != out[1].result.distance_m);
}
