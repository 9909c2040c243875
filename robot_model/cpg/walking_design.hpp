#pragma once
// The walking controller's fixed design (walking_controller.hpp), apart from the controller:
// what settings code needs without the robot.

#include <string>

#include "robot_model/cpg/matsuoka_network.hpp"

namespace eros::cpg {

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
  // Walk command (docs/controller.md, "Walk command"): how a turn demand u (rad/s) becomes
  // joint targets. Unused while nothing is commanded: the straight walk stays bit for bit.
  double hip_yaw_per_turn_rate = -0.4;  ///< rad of hip yaw per unit Θ_hip per rad/s of u: each foot turns with its step
  double stride_per_turn_rate = 0.3;    ///< per rad/s of u: the outer leg's stride longer, the inner's shorter
  double max_hip_yaw_rad = 0.4;         ///< the commanded hip yaw is clipped to ±this
  // Start-up: the oscillating part is blended in with a cosine ramp.
  double ramp_start_s = 0.5, ramp_end_s = 2.8103;
};

std::string validate(const WalkingDesign& design);

}  // namespace eros::cpg
