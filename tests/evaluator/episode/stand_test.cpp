#include "evaluator/episode/stand.hpp"

#include <thread>

#include <catch2/catch.hpp>

#include "tests/test_support.hpp"

using namespace eros;

namespace {
using eros::test::eros_model;
}  // namespace

TEST_CASE("the robot stands for 10 s on its soles, with every servo", "[slow]") {
  for (const auto mode : {robot_model::ServoSettings::Mode::servo, robot_model::ServoSettings::Mode::motor,
                          robot_model::ServoSettings::Mode::pd}) {
    INFO(robot_model::to_string(mode));
    evaluator::StandSettings settings;
    settings.seconds = 10;
    settings.servos.mode = mode;
    // The servo's PD law goes into the joint-space solver (the default); the other two
    // need Bullet's own solver, at its 1 ms step.
    if (mode != robot_model::ServoSettings::Mode::servo) settings.world = engine::WorldSettings{};
    const evaluator::StandResult r = evaluator::run_stand(eros_model(), settings);
    const double weight_n = eros_model().total_mass_kg() * settings.world.gravity_mps2;
    CHECK(r.valid);
    CHECK_FALSE(r.fell);
    CHECK(r.sim_seconds == Approx(10.0));
    CHECK(r.torso_height_min_m > r.torso_height_start_m - 0.02);
    CHECK(r.torso_height_max_m < r.torso_height_start_m + 0.02);
    CHECK(r.sole_force_sum_n == Approx(weight_n).epsilon(0.05));
    // Both soles loaded: each carries at least a third of the weight.
    CHECK(r.left_sole_force_n > weight_n / 3);
    CHECK(r.right_sole_force_n > weight_n / 3);
    CHECK(r.max_tilt_rad < 0.1);
    CHECK(r.max_joint_error_rad < 0.05);
    // At rest the accelerometer reads gravity's reaction, up in the torso frame.
    CHECK(r.accelerometer_mean_mps2.z() == Approx(settings.world.gravity_mps2).epsilon(0.02));
    CHECK(std::abs(r.accelerometer_mean_mps2.x()) < 0.2);
    CHECK(std::abs(r.accelerometer_mean_mps2.y()) < 0.2);
  }
}

TEST_CASE("standing is deterministic: bit-identical final torso positions, also on two threads at once") {
  evaluator::StandSettings settings;
  settings.seconds = 2;
  const Eigen::Vector3d first = evaluator::run_stand(eros_model(), settings).final_torso_position_m;
  const Eigen::Vector3d second = evaluator::run_stand(eros_model(), settings).final_torso_position_m;
  CHECK(first == second);
  Eigen::Vector3d on_thread[2];
  std::thread a([&] { on_thread[0] = evaluator::run_stand(eros_model(), settings).final_torso_position_m; });
  std::thread b([&] { on_thread[1] = evaluator::run_stand(eros_model(), settings).final_torso_position_m; });
  a.join();
  b.join();
  CHECK(on_thread[0] == first);
  CHECK(on_thread[1] == first);
  // Not a constant: the robot did settle and move a little.
  CHECK(first.z() != evaluator::run_stand(eros_model(), [&] { auto s = settings; s.seconds = 1; return s; }()).final_torso_position_m.z());
}

TEST_CASE("a robot pushed over is reported as fallen, with the time") {
  // Explicit PD torques at a 240 Hz step are unstable on the light ankle links: the stand
  // collapses, and the result says so rather than crashing.
  evaluator::StandSettings settings;
  settings.seconds = 3;
  settings.world.time_step_s = 1.0 / 240;
  settings.world.solver = engine::WorldSettings::Solver::sequential_impulse;
  settings.servos.mode = robot_model::ServoSettings::Mode::pd;
  const evaluator::StandResult r = evaluator::run_stand(eros_model(), settings);
  CHECK(r.fell);
  REQUIRE(r.fall_time_s.has_value());
  CHECK(*r.fall_time_s < 3.0);
  CHECK(r.sim_seconds == *r.fall_time_s);
}

TEST_CASE("stand settings are validated") {
  evaluator::StandSettings settings;
  settings.seconds = -1;
  CHECK_THROWS_WITH(evaluator::run_stand(eros_model(), settings), Catch::Contains("seconds"));
  settings.seconds = 1;
  settings.servos.servo_kp_nm_per_rad = 0;
  CHECK_THROWS_WITH(evaluator::run_stand(eros_model(), settings), Catch::Contains("servo_kp_nm_per_rad"));
  settings.servos = {};
  settings.servos.mode = robot_model::ServoSettings::Mode::motor;  // and not with the joint-space solver
  CHECK_THROWS_WITH(evaluator::run_stand(eros_model(), settings), Catch::Contains("sequential_impulse"));
}
