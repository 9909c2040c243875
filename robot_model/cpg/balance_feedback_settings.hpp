#pragma once
// The gains of the balance feedback pathways (balance_feedback.hpp), apart from their code:
// what settings code needs without the robot.

#include <string>

namespace eros::cpg {

struct BalanceFeedback {
  // Rate (gyro) damping: low-passed torso rates, added to the joints' targets.
  double rate_filter_s = 0.02;                  ///< s: first-order low-pass on the gyro (0: none)
  double hip_roll_per_roll_rate = 0;            ///< rad per rad/s, both hip rolls
  double ankle_roll_per_roll_rate = 0;          ///< rad per rad/s, both ankle rolls
  double knee_per_pitch_rate = 0;               ///< rad per rad/s, both knees
  double ankle_pitch_per_pitch_rate = 0;        ///< rad per rad/s, both ankle pitches
  // Ankle strategy and compliance.
  double ankle_roll_per_torso_roll = 0;         ///< rad/rad, both ankle rolls
  double ankle_roll_stiffness_stance = 1;       ///< factor on the ankle servo's kp and kd, roll, loaded foot
  double ankle_roll_stiffness_swing = 1;        ///< the same, unloaded foot
  double ankle_pitch_stiffness = 1;             ///< factor on the ankle pitch servo's kp and kd
  double load_filter_s = 0.02;                  ///< s: low-pass on each foot's share of the sole load
  // Entrainment: torso roll and the sole load's lateral balance into the hip-roll oscillators.
  double cpg_input_per_torso_roll = 0;          ///< input s_i per rad (Eq. 1), ± into each hip-roll pair
  double cpg_input_per_load_balance = 0;        ///< per unit of (right − left) / (right + left) sole load
  // Step timing from contact (Bit-Bots' walk): the CPG's time runs slower while a leg whose
  // knee signal says stance has not touched down, faster while a swinging leg already has.
  double cpg_hold_without_contact = 0;          ///< 0..0.9: the slowing (rate 1 − this)
  double cpg_advance_on_contact = 0;            ///< 0..2: the speeding up (rate 1 + this)
  // Step width from the extrapolated centre of mass (capture point): the swing hip roll.
  double hip_roll_per_capture_m = 0;            ///< rad per m of lateral ξ deviation, swing leg only
  double capture_height_m = 0.3;                ///< m: pendulum height, ω₀ = √(g/h)
  double capture_line_filter_s = 1.0;           ///< s: low-pass of the torso's lateral position (the walking line)

  /// Any pathway on: a gain nonzero or a stiffness factor not 1.
  bool active() const;
  bool entrains() const { return cpg_input_per_torso_roll != 0 || cpg_input_per_load_balance != 0; }
  bool times_steps() const { return cpg_hold_without_contact != 0 || cpg_advance_on_contact != 0; }
  bool shapes_stiffness() const {
    return ankle_roll_stiffness_stance != 1 || ankle_roll_stiffness_swing != 1 || ankle_pitch_stiffness != 1;
  }
};

std::string validate(const BalanceFeedback& feedback);

}  // namespace eros::cpg
