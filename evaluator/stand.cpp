#include "evaluator/stand.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "robot_model/posture.hpp"

namespace eros::evaluator {

std::string validate(const StandSettings& s) {
  if (!(std::isfinite(s.seconds) && s.seconds > 0 && s.seconds <= 3600))
    return "seconds must be in (0, 3600], got " + std::to_string(s.seconds);
  if (std::string why = engine::validate(s.world); !why.empty()) return why;
  if (std::string why = robot_model::validate(s.servos); !why.empty()) return why;
  return validate(s.fall);
}

StandResult run_stand(const robot_model::RobotModel& model, const StandSettings& settings) {
  if (const std::string why = validate(settings); !why.empty()) throw std::invalid_argument(why);
  engine::World world(settings.world);
  robot_model::Placement placement;
  placement.joint_angles_rad = robot_model::standing_posture(model);
  robot_model::Robot robot(world, model, settings.servos, placement);

  const double dt = settings.world.time_step_s;
  const long long steps = std::llround(settings.seconds / dt);
  const long long last_second_from = std::max(0LL, steps - std::llround(1.0 / dt));
  constexpr double kRunawaySpeed_mps = 50;  // far beyond anything a 0.6 m robot does

  StandResult result;
  robot_model::SensorReadings sensors = robot.read_sensors();
  result.torso_height_start_m = result.torso_height_min_m = result.torso_height_max_m = sensors.torso_position_m.z();
  long long averaged = 0;
  for (long long step = 0; step < steps; ++step) {
    robot.step();
    robot.read_sensors(sensors);
    result.sim_seconds = world.time_s();
    const double height = sensors.torso_position_m.z();
    if (!sensors.torso_position_m.allFinite() || !(sensors.torso_velocity_mps.norm() < kRunawaySpeed_mps)) {
      result.valid = false;
      result.reason = "simulation diverged at t = " + std::to_string(result.sim_seconds) + " s";
      break;
    }
    result.torso_height_min_m = std::min(result.torso_height_min_m, height);
    result.torso_height_max_m = std::max(result.torso_height_max_m, height);
    result.max_tilt_rad =
        std::max({result.max_tilt_rad, std::abs(sensors.torso_pitch_rad), std::abs(sensors.torso_roll_rad)});
    if (step >= last_second_from) {
      double left = 0, right = 0;
      for (int i = 0; i < 4; ++i) left += sensors.sole_force_n[i];
      for (int i = 4; i < 8; ++i) right += sensors.sole_force_n[i];
      result.left_sole_force_n += left;
      result.right_sole_force_n += right;
      result.accelerometer_mean_mps2 += sensors.torso_acceleration_mps2;
      for (std::size_t j = 0; j < sensors.joint_angle_rad.size(); ++j)
        result.max_joint_error_rad =
            std::max(result.max_joint_error_rad, std::abs(robot.joint_targets()[j] - sensors.joint_angle_rad[j]));
      ++averaged;
    }
    if (has_fallen(settings.fall, height, result.torso_height_start_m, sensors.torso_pitch_rad,
                   sensors.torso_roll_rad)) {
      result.fell = true;
      result.fall_time_s = result.sim_seconds;
      break;
    }
  }
  if (averaged > 0) {
    result.left_sole_force_n /= static_cast<double>(averaged);
    result.right_sole_force_n /= static_cast<double>(averaged);
    result.accelerometer_mean_mps2 /= static_cast<double>(averaged);
  }
  result.sole_force_sum_n = result.left_sole_force_n + result.right_sole_force_n;
  result.final_torso_position_m = sensors.torso_position_m;
  return result;
}

}  // namespace eros::evaluator
