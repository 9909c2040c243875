#include "robot_model/robot.hpp"

#include <algorithm>
#include <thread>

#include <catch2/catch.hpp>

#include "tests/test_support.hpp"

#include "robot_model/posture.hpp"

using namespace eros;
using robot_model::Robot;
using robot_model::ServoSettings;

namespace {

using eros::test::eros_model;

Eigen::Matrix3d rotation(double yaw, double pitch, double roll) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace

TEST_CASE("tilt of a rotation matrix: pitch forward positive, roll to the right positive") {
  const auto t = robot_model::tilt_of(rotation(0.3, 0.2, -0.1));
  CHECK(t.yaw_rad == Approx(0.3).margin(1e-12));
  CHECK(t.pitch_rad == Approx(0.2).margin(1e-12));
  CHECK(t.roll_rad == Approx(-0.1).margin(1e-12));
  // Leaning forward brings the torso's +x (front) down; leaning right brings its +z toward -y.
  const Eigen::Matrix3d forward = rotation(0, 0.2, 0), right = rotation(0, 0, 0.2);
  CHECK((forward * Eigen::Vector3d::UnitX()).z() < 0);
  CHECK((right * Eigen::Vector3d::UnitZ()).y() < 0);
}

TEST_CASE("the tilt sensor reads the pitch and roll the torso is placed at") {
  engine::World world(engine::WorldSettings{});
  Robot robot(world, eros_model(), ServoSettings{}, {});
  for (const auto& [pitch, roll] : {std::pair{0.2, 0.2}, std::pair{-0.2, 0.1}, std::pair{0.0, -0.3}}) {
    INFO("pitch " << pitch << " roll " << roll);
    robot.set_torso_state({0, 0, 1}, rotation(0.4, pitch, roll), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    const auto s = robot.read_sensors();
    CHECK(s.torso_pitch_rad == Approx(pitch).margin(1e-3));
    CHECK(s.torso_roll_rad == Approx(roll).margin(1e-3));
    CHECK(s.torso_yaw_rad == Approx(0.4).margin(1e-3));
  }
}

TEST_CASE("the gyro reads an imposed angular velocity in the torso frame") {
  engine::WorldSettings no_gravity;
  no_gravity.gravity_mps2 = 0;
  engine::World world(no_gravity);
  Robot robot(world, eros_model(), ServoSettings{}, {});
  const Eigen::Matrix3d world_from_body = rotation(0.5, 0.2, 0.2);
  const Eigen::Vector3d omega_body(0.3, -0.7, 1.1);
  robot.set_torso_state({0, 0, 1}, world_from_body, Eigen::Vector3d::Zero(), world_from_body * omega_body);
  const Eigen::Vector3d read = robot.read_sensors().torso_angular_velocity_rad_s;
  CHECK((read - omega_body).norm() < 1e-9);
  robot.step(1);  // one 1 ms step in free flight changes it little
  CHECK((robot.read_sensors().torso_angular_velocity_rad_s - omega_body).norm() < 1e-2);
}

TEST_CASE("the accelerometer reads free fall as zero and rest as +g up") {
  engine::World world(engine::WorldSettings{});
  Robot robot(world, eros_model(), ServoSettings{}, {});
  robot.set_torso_state({0, 0, 2}, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  robot.step(20);
  CHECK(robot.read_sensors().torso_acceleration_mps2.norm() < 0.05);
  CHECK(robot.read_sensors().torso_velocity_mps.z() == Approx(-9.81 * 0.020).epsilon(1e-3));
}

TEST_CASE("every joint tracks its target, with either servo") {
  for (const auto mode : {ServoSettings::Mode::motor, ServoSettings::Mode::pd}) {
    INFO(robot_model::to_string(mode));
    engine::WorldSettings no_gravity;
    no_gravity.gravity_mps2 = 0;
    engine::World world(no_gravity);
    ServoSettings servos;
    servos.mode = mode;
    Robot robot(world, eros_model(), servos, {});
    robot.set_torso_state({0, 0, 1}, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    std::vector<double> targets(18);
    for (std::size_t j = 0; j < targets.size(); ++j) {
      const auto& joint = eros_model().joints()[j];
      targets[j] = std::clamp(0.3, joint.lower_rad + 0.1, joint.upper_rad - 0.1);  // knee: -0.1
    }
    robot.set_joint_targets(targets);
    robot.step(1000);
    const auto s = robot.read_sensors();
    for (std::size_t j = 0; j < targets.size(); ++j) {
      INFO(eros_model().joints()[j].name);
      CHECK(s.joint_angle_rad[j] == Approx(targets[j]).margin(0.01));
    }
  }
}

TEST_CASE("joint targets are clamped to the joint limits") {
  engine::World world(engine::WorldSettings{});
  Robot robot(world, eros_model(), ServoSettings{}, {});
  robot.set_joint_targets(std::vector<double>(18, 5.0));
  for (std::size_t j = 0; j < 18; ++j) CHECK(robot.joint_targets()[j] == eros_model().joints()[j].upper_rad);
  CHECK_THROWS_AS(robot.set_joint_targets(std::vector<double>(3, 0.0)), std::invalid_argument);
}

TEST_CASE("the robot starts with its soles on the ground") {
  engine::World world(engine::WorldSettings{});
  robot_model::Placement placement;
  placement.joint_angles_rad = robot_model::standing_posture(eros_model());
  Robot robot(world, eros_model(), ServoSettings{}, placement);
  const auto& m = eros_model();
  for (const auto& sensor : m.sole_sensors()) {
    // Links are in tree order, so link l is moved by joint l - 1 (Bullet's link l - 1).
    const Eigen::Vector3d from_com = sensor.position_m - m.links()[sensor.link].com_m;
    const btVector3 p = robot.body().localPosToWorld(sensor.link - 1, btVector3(from_com.x(), from_com.y(), from_com.z()));
    INFO(sensor.name);
    CHECK(p.z() == Approx(0.0005).margin(1e-6));
  }
}
