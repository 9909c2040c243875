// The swing-phase foot lift (walking.swing_lift_rad): a real episode, the swing foot's
// clearance measured as scripts/gait_metrics.py measures it (the lower of toe and heel
// while the foot's sole load is at most 3 N, from t = 4 s).

#include <algorithm>
#include <vector>

#include <catch2/catch.hpp>

#include "evaluator/episode/episode.hpp"
#include "evaluator/episode/trace.hpp"
#include "tests/test_support.hpp"

using namespace eros;

namespace {

struct Gait {
  evaluator::EpisodeResult result;
  double median_clearance_m = 0;  ///< both feet's swing ticks together
};

Gait walk_with_lift(double lift_rad) {
  const auto& robot = test::eros_model();
  evaluator::EpisodeSettings settings;
  settings.walking.swing_lift_rad = lift_rad;
  const evaluator::EpisodeModel model(robot, settings);
  std::vector<evaluator::KeyPoint> soles;
  for (const evaluator::KeyPoint& p : evaluator::key_points(robot))
    if (p.name.ends_with("_toe") || p.name.ends_with("_heel")) soles.push_back(p);
  REQUIRE(soles.size() == 4);  // left toe, left heel, right toe, right heel
  std::vector<double> clearance_m;
  Gait gait;
  gait.result = evaluator::run_episode(model, evaluator::WalkingProblem::default_genome(), [&](const evaluator::EpisodeData& d) {
    if (d.time_s < 4.0) return;
    for (int foot = 0; foot < 2; ++foot) {  // sole sensors: left 0..3, right 4..7
      double load_n = 0;
      for (int c = 0; c < 4; ++c) load_n += d.sensors.sole_force_n[static_cast<std::size_t>(4 * foot + c)];
      if (load_n > 3) continue;
      const auto height = [&](const evaluator::KeyPoint& p) { return (d.robot.link_pose_world(p.link) * p.offset_m).z(); };
      clearance_m.push_back(std::min(height(soles[static_cast<std::size_t>(2 * foot)]), height(soles[static_cast<std::size_t>(2 * foot + 1)])));
    }
  });
  REQUIRE_FALSE(clearance_m.empty());
  std::nth_element(clearance_m.begin(), clearance_m.begin() + static_cast<long>(clearance_m.size() / 2), clearance_m.end());
  gait.median_clearance_m = clearance_m[clearance_m.size() / 2];
  return gait;
}

}  // namespace

TEST_CASE("the swing lift raises the swing foot of the default walk and it keeps walking") {
  const Gait plain = walk_with_lift(0.0), lifted = walk_with_lift(0.2);
  INFO("median swing clearance " << plain.median_clearance_m << " m without lift, " << lifted.median_clearance_m << " m with 0.2 rad");
  REQUIRE_FALSE(lifted.result.fell);
  CHECK(plain.median_clearance_m < 0.006);
  CHECK(lifted.median_clearance_m > plain.median_clearance_m + 0.004);
  CHECK(lifted.result.distance_m > 1.0);
}

TEST_CASE("a swing lift below 0 or above 0.5 rad is refused") {
  for (const double bad : {-0.1, 0.6}) {
    evaluator::EpisodeSettings settings;
    settings.walking.swing_lift_rad = bad;
    CHECK_THROWS_AS(evaluator::run_episode(test::eros_model(), evaluator::WalkingProblem::default_genome(), settings), std::invalid_argument);
  }
}
