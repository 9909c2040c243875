#pragma once
// What the robot senses, as plain numbers: read by the controllers, the SLS and the
// disturbances without the robot's Bullet objects.

#include <array>
#include <vector>

#include <Eigen/Core>

namespace eros::robot_model {

/// Everything the robot senses, in SI units (docs/paper.md §1).
struct SensorReadings {
  std::array<double, 8> sole_force_n{};  ///< normal force per sole corner, Sp_1..Sp_8 order
  double torso_pitch_rad = 0;   ///< rotation about the lateral axis; > 0 leaning forward
  double torso_roll_rad = 0;    ///< rotation about the forward axis; > 0 leaning to the robot's right
  double torso_yaw_rad = 0;     ///< heading about the vertical
  Eigen::Vector3d torso_angular_velocity_rad_s = Eigen::Vector3d::Zero();  ///< gyro, torso frame
  Eigen::Vector3d torso_acceleration_mps2 = Eigen::Vector3d::Zero();  ///< accelerometer (specific force), torso frame
  Eigen::Vector3d torso_position_m = Eigen::Vector3d::Zero();  ///< torso centre of mass, world frame
  Eigen::Vector3d torso_velocity_mps = Eigen::Vector3d::Zero();  ///< torso centre of mass, world frame
  std::vector<double> joint_angle_rad;     ///< per joint, RobotModel::joints() order
  std::vector<double> joint_velocity_rad_s;
};

}  // namespace eros::robot_model
