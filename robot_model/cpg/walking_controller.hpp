#pragma once
// The walking controller: CPG joint signals Θ_n, the posture and the fixed feedback
// design turned into joint targets for all 18 joints (docs/controller.md says why each
// piece is there and what it was measured to be worth).

#include <string>
#include <vector>

#include "robot_model/cpg/balance_feedback.hpp"
#include "robot_model/cpg/matsuoka_network.hpp"
#include "robot_model/robot.hpp"
#include "robot_model/robot_model.hpp"

namespace eros::cpg {

/// The knee signal at which the swing lift is full. Every genome measured so far swings its
/// knee Θ to about ±0.45; from −0.3 on the lift holds, a plateau across mid-swing.
constexpr double kSwingFullTheta = 0.3;

/// How far into its swing a leg is, 0..1, from its own knee signal Θ (ramped): the knee
/// signal is negative while the foot is off the ground in 64–100 % of the swing ticks of the
/// four walkers measured (docs/controller.md); a sole-load indicator was tried and fell.
double swing_share(double knee_theta);

/// Fixed design: everything about the walk that the genome (S1–S7) does not set.
struct WalkingDesign {
  MatsuokaParameters oscillator;
  // Output mapping, joint = posture + sign·gain·Θ (docs/paper.md §N5, rescaled as in §N13;
  // the values retuned with the servo under converged physics, docs/physics.md round 2).
  double hip_pitch_posture_rad = 0.5373, hip_pitch_gain = -0.3556;   ///< sign −1 walks forward
  double knee_posture_rad = -1.0097, knee_gain = 0.1644;
  double hip_roll_gain = 0.1124;                                 ///< lateral sway
  /// Legs spread (a wider stance): left hip roll +, right −, the ankle rolls taking it back so
  /// the soles stay level. 0: the paper's posture, feet under the hips.
  double hip_roll_posture_rad = 0;
  double ankle_roll_gain = -0.1179;                              ///< Θ of the hip roll, opposite sign: sole stays level
  double ankle_pitch_cpg_gain = -0.0638, ankle_pitch_cpg_offset = 0.097;  ///< small CPG part on top of foot-flat
  double shoulder_pitch_gain = 0.1464;
  double shoulder_roll_posture_rad = 0.20, shoulder_roll_gain = 0.022;  ///< posture: arms out (mirrored)
  double elbow_rad = 0.5;
  // Feedback with fixed gains (in the spirit of Eq. 11: tilt and angular velocity into the hips).
  double hip_pitch_per_torso_pitch = -1.5;          ///< rad per rad, both hips
  double hip_pitch_per_torso_pitch_rate = -0.0367;  ///< rad per rad/s
  double pitch_rate_filter_s = 0.02;                ///< first-order low-pass on the gyro (0: none)
  double hip_roll_per_torso_roll = -0.2707;         ///< rad per rad, both hips
  double hip_yaw_per_torso_yaw = -0.0813;           ///< rad per rad, both hips: holds the heading
  // Swing-phase foot lift (docs/controller.md, "Swing lift"): extra knee flexion while the
  // leg's own knee signal is negative, which is its swing; the hip and the ankle take half
  // each so the sole rises level under the hip. 0: off, the walk of the paper's design.
  double swing_lift_rad = 0;  ///< rad: extra knee flexion at full swing (knee Θ ≤ −kSwingFullTheta)
  // Start-up: the oscillating part is blended in with a cosine ramp.
  double ramp_start_s = 0.5, ramp_end_s = 2.8103;
};

std::string validate(const WalkingDesign& design);

/// Joint indices of the model for each Table 1 joint, found once.
class WalkingController {
 public:
  /// What the controller remembers between ticks; owned by the episode.
  struct State {
    double pitch_rate_rad_s = 0;  ///< low-passed gyro pitch rate
    BalanceState balance;         ///< the balance pathways' filters
    std::vector<double> stiffness;  ///< per joint, a factor on the servo's gains; empty: all 1
  };

  /// `feedback`: the balance pathways around the walk (all off by default).
  WalkingController(const robot_model::RobotModel& model, const WalkingDesign& design, const BalanceFeedback& feedback = {});

  /// Joint targets (rad, model joint order) at time t from the CPG and the sensors;
  /// `tick_s` is the time since the last call.
  void targets(double time_s, double tick_s, const MatsuokaState& cpg, const robot_model::SensorReadings& sensors, State& state,
               std::vector<double>& out) const;
  /// Entrainment (BalanceFeedback): fills `inputs` with the oscillators' external inputs s_i
  /// and returns true, or returns false when the pathway is off (no inputs at all).
  bool cpg_inputs(double time_s, const robot_model::SensorReadings& sensors, int neurons, Eigen::VectorXd& inputs) const;
  /// The CPG's time rate for this tick (contact timing, BalanceFeedback): 1 when off.
  double cpg_time_rate(double time_s, const MatsuokaState& cpg, const robot_model::SensorReadings& sensors) const;
  /// The posture the walk starts from (t = 0, no oscillation, no feedback).
  std::vector<double> initial_posture() const;
  /// 0 before the ramp, 1 after, a cosine in between.
  double ramp(double time_s) const;
  const WalkingDesign& design() const { return design_; }
  const BalanceFeedback& feedback() const { return feedback_; }
  /// Model joint index of Table 1 joint n (1..14).
  int joint_of(int table1_index) const { return joint_of_table1_[table1_index]; }

 private:
  const robot_model::RobotModel& model_;
  WalkingDesign design_;
  BalanceFeedback feedback_;
  std::vector<int> joint_of_table1_;  ///< index 1..14
  int left_hip_yaw_, right_hip_yaw_, left_elbow_, right_elbow_;
  BalanceJoints balance_joints_;
};

}  // namespace eros::cpg
