#pragma once
// One EROS robot built from a RobotModel into an engine::World: joint servos and sensors.
// The Robot is a view on Bullet objects the World owns; it must not outlive its World.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "engine/world.hpp"
#include "robot_model/robot_model.hpp"


namespace eros::robot_model {

class JointServo;

/// How joint targets become joint torques.
struct ServoSettings {
  enum class Mode { motor, pd, servo };
  /// motor: a velocity servo row per joint, as stiff as the solver's iterations make it;
  /// pd: explicit torques kp·error − kd·velocity (no constraint rows, needs a small step);
  /// servo: an implicit PD row per joint (joint_servo.hpp): the compliance of a real
  ///   position servo, stable at any step and the same whatever the solver iterations.
  /// All three hold each joint's torque limit and no-load speed (the URDF's effort, velocity).
  Mode mode = Mode::servo;
  double motor_gain_per_s = 30;        ///< motor: commanded joint speed = gain × position error (1/s)
  double pd_kp_nm_per_rad = 20;        ///< pd: stiffness (N·m/rad)
  double pd_kd_nms_per_rad = 0.05;     ///< pd: damping (N·m·s/rad)
  // servo gains: tuned with the walk under converged physics (docs/physics.md, round 2).
  double servo_kp_nm_per_rad = 53.1953;     ///< servo: stiffness (N·m/rad), every joint but the ankles
  double servo_kd_nms_per_rad = 2.699;      ///< servo: damping (N·m·s/rad), every joint but the ankles
  double servo_ankle_kp_nm_per_rad = 18.9161;  ///< servo: stiffness of the ankle pitch and roll joints
  double servo_ankle_kd_nms_per_rad = 1.1543;  ///< servo: their damping
};

std::string to_string(ServoSettings::Mode mode);
/// "motor", "pd" or "servo"; nothing for any other name.
std::optional<ServoSettings::Mode> servo_mode_from(const std::string& name);
/// Returns an empty string when usable, else what is wrong.
std::string validate(const ServoSettings& settings);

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

/// Where and how the robot starts.
struct Placement {
  std::vector<double> joint_angles_rad;  ///< empty = all zero
  double x_m = 0, y_m = 0;               ///< torso position on the ground plane
  double ground_clearance_m = 0.0005;    ///< lowest point of the robot above the ground
};

/// Pitch, roll and yaw of a world-from-body rotation, as R = Rz(yaw)·Ry(pitch)·Rx(roll).
struct Tilt {
  double pitch_rad, roll_rad, yaw_rad;
};
Tilt tilt_of(const Eigen::Matrix3d& world_from_body);

class Robot {
 public:
  /// Builds the multibody into `world`. Throws std::invalid_argument on bad settings.
  Robot(engine::World& world, const RobotModel& model, const ServoSettings& servos, const Placement& placement);

  const RobotModel& model() const { return model_; }
  btMultiBody& body() { return *body_; }
  const btMultiBody& body() const { return *body_; }

  /// Sets joint position targets (RobotModel::joints() order), clamped to the joint limits.
  void set_joint_targets(const std::vector<double>& targets_rad);
  const std::vector<double>& joint_targets() const { return targets_; }
  /// Servo mode: a factor per joint on its kp and kd (balance compliance); empty: all 1.
  void set_stiffness_factors(const std::vector<double>& factors);
  /// A force (world frame, N) on the torso's centre of mass, applied at every physics step
  /// until changed (pushes in robustness experiments).
  void set_torso_external_force(const Eigen::Vector3d& force_n) { external_force_n_ = force_n; }

  /// Advances the world by `physics_steps` fixed steps, driving the servos before each
  /// (Bullet clears applied torques after a step) and updating the accelerometer after.
  void step(int physics_steps = 1);

  SensorReadings read_sensors() const;
  void read_sensors(SensorReadings& out) const;  ///< reuses out's storage
  Eigen::Matrix3d torso_world_from_body() const;

  /// Pose of a link's frame (RobotModel::links() index) in the world.
  Eigen::Isometry3d link_pose_world(int link) const;

  /// Places the base at a pose and velocity directly (tests, perturbations).
  void set_torso_state(const Eigen::Vector3d& com_position_m, const Eigen::Matrix3d& world_from_body,
                       const Eigen::Vector3d& linear_velocity_mps, const Eigen::Vector3d& angular_velocity_rad_s);

 private:
  void apply_servos();
  void after_step();
  engine::World& world_;
  const RobotModel& model_;
  ServoSettings servos_;
  btMultiBody* body_ = nullptr;
  std::vector<JointServo*> motors_;  ///< motor and servo modes: one servo row per joint
  struct PdGains {
    double kp_nm_per_rad, kd_nms_per_rad;
  };
  std::vector<PdGains> pd_gains_;    ///< servo mode: each joint's gains (the ankles have their own)
  std::vector<btMultiBodyLinkCollider*> colliders_;       ///< per model link
  std::vector<btMultiBodyLinkCollider*> foot_colliders_;  ///< per sole sensor
  std::vector<double> targets_;
  std::vector<double> stiffness_factors_;  ///< empty: every factor 1
  Eigen::Vector3d external_force_n_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d previous_torso_velocity_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d torso_acceleration_world_ = Eigen::Vector3d::Zero();
  mutable std::vector<engine::GroundContact> contacts_scratch_;
};

}  // namespace eros::robot_model
