#include "evaluator/episode/stand.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "robot_model/posture.hpp"

namespace eros::evaluator {
namespace {

constexpr double kRunawaySpeed_mps = 50;  // far beyond anything a 0.6 m robot does

const StandSettings& checked(const StandSettings& settings) {
  if (const std::string why = validate(settings); !why.empty()) throw std::invalid_argument(why);
  return settings;
}

robot_model::Placement standing(const robot_model::RobotModel& model) {
  robot_model::Placement placement;
  placement.joint_angles_rad = robot_model::standing_posture(model);
  return placement;
}

}  // namespace

std::string validate(const StandSettings& s) {
  if (!(std::isfinite(s.seconds) && s.seconds > 0 && s.seconds <= 3600))
    return "seconds must be in (0, 3600], got " + nlohmann::json(s.seconds).dump();
  if (std::string why = engine::validate(s.world); !why.empty()) return why;
  if (s.seconds < s.world.time_step_s)
    return "seconds must be at least one physics step (" + nlohmann::json(s.world.time_step_s).dump() + " s), got " +
           nlohmann::json(s.seconds).dump();
  if (std::string why = robot_model::validate(s.servos); !why.empty()) return why;
  if (s.world.solver == engine::WorldSettings::Solver::joint_space && s.servos.mode != robot_model::ServoSettings::Mode::servo)
    return "the joint_space solver needs servos.mode \"servo\" (its servos are PD laws in the mass matrix); with "
           "another servo mode choose the sequential_impulse solver (--solver, or world.solver)";
  return validate(s.fall);
}

StandData::StandData(const robot_model::RobotModel& model, const StandSettings& s)
    : settings(checked(s)),
      world(settings.world),
      robot(world, model, settings.servos, standing(model)),
      sensors(robot.read_sensors()),
      steps(std::llround(settings.seconds / settings.world.time_step_s)),
      last_second_from(std::max(0LL, steps - std::llround(1.0 / settings.world.time_step_s))) {
  result.torso_height_start_m = result.torso_height_min_m = result.torso_height_max_m = sensors.torso_position_m.z();
}

void step_stand(StandData& d) {
  StandResult& result = d.result;
  const robot_model::SensorReadings& s = d.sensors;
  d.robot.step();
  d.robot.read_sensors(d.sensors);
  result.sim_seconds = d.world.time_s();
  const double height = s.torso_position_m.z();
  if (!s.torso_position_m.allFinite() || !(s.torso_velocity_mps.norm() < kRunawaySpeed_mps)) {
    result.valid = false;
    result.reason = "simulation diverged at t = " + std::to_string(result.sim_seconds) + " s";
    return;
  }
  result.torso_height_min_m = std::min(result.torso_height_min_m, height);
  result.torso_height_max_m = std::max(result.torso_height_max_m, height);
  result.max_tilt_rad = std::max({result.max_tilt_rad, std::abs(s.torso_pitch_rad), std::abs(s.torso_roll_rad)});
  if (d.step >= d.last_second_from) {
    double left = 0, right = 0;
    for (int i = 0; i < 4; ++i) left += s.sole_force_n[i];
    for (int i = 4; i < 8; ++i) right += s.sole_force_n[i];
    result.left_sole_force_n += left;
    result.right_sole_force_n += right;
    result.accelerometer_mean_mps2 += s.torso_acceleration_mps2;
    for (std::size_t j = 0; j < s.joint_angle_rad.size(); ++j)
      result.max_joint_error_rad =
          std::max(result.max_joint_error_rad, std::abs(d.robot.joint_targets()[j] - s.joint_angle_rad[j]));
    ++d.averaged;
  }
  ++d.step;
  if (has_fallen(d.settings.fall, height, result.torso_height_start_m, s.torso_pitch_rad, s.torso_roll_rad)) {
    result.fell = true;
    result.fall_time_s = result.sim_seconds;
  }
}

StandResult result_of(const StandData& d) {
  StandResult result = d.result;
  if (d.averaged > 0) {
    result.left_sole_force_n /= static_cast<double>(d.averaged);
    result.right_sole_force_n /= static_cast<double>(d.averaged);
    result.accelerometer_mean_mps2 /= static_cast<double>(d.averaged);
  }
  result.sole_force_sum_n = result.left_sole_force_n + result.right_sole_force_n;
  result.final_torso_position_m = d.sensors.torso_position_m;
  return result;
}

StandResult run_stand(const robot_model::RobotModel& model, const StandSettings& settings) {
  StandData data(model, settings);
  while (!data.done()) step_stand(data);
  return result_of(data);
}

}  // namespace eros::evaluator
