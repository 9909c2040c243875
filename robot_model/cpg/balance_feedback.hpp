#pragma once
// Balance feedback pathways around the CPG walk (docs/controller.md, "Balance feedback"):
// gyro damping into hips, knees and ankles; ankle stiffness apart in roll and pitch and by
// stance and swing; torso roll into the ankle rolls; sensory input into the hip-roll
// oscillators (entrainment); step width from the extrapolated centre of mass. Every gain
// at its default (0, or 1 for the stiffness factors) switches its pathway off, and with
// all of them off the walking controller skips this code: today's walks stay bit for bit.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "robot_model/robot.hpp"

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

/// What the pathways remember between ticks; owned by the episode (through the controller's state).
struct BalanceState {
  double roll_rate_rad_s = 0, pitch_rate_rad_s = 0;  ///< low-passed gyro
  std::array<double, 2> stance_weight{1, 1};          ///< per foot (left, right): low-passed load share
  double line_y_m = 0;                                 ///< low-passed lateral torso position
  bool started = false;
};

/// The joints the pathways drive (model joint indices).
struct BalanceJoints {
  std::array<int, 2> hip_roll, knee, ankle_pitch, ankle_roll;  ///< left, right
  std::array<int, 2> hip_roll_table1;                          ///< Table 1 index of each hip roll
};

/// Updates `state` from the sensors and adds the pathways to `targets` (scaled by the gait's
/// ramp `ramp`); `swing_share` is each leg's swing share (left, right), 0..1. When the
/// stiffness is shaped, `stiffness` (one factor per joint) is filled, else left empty.
void add_balance_feedback(const BalanceFeedback& feedback, const BalanceJoints& joints, double ramp, double tick_s,
                          const robot_model::SensorReadings& sensors, const std::array<double, 2>& swing_share,
                          BalanceState& state, std::vector<double>& targets, std::vector<double>& stiffness);

/// The CPG's time rate this tick (1: its own time; the contact timing pathway), from each
/// leg's swing share (its knee signal) and its sole load, scaled in with the gait's ramp.
double cpg_time_rate(const BalanceFeedback& feedback, double ramp, const std::array<double, 2>& swing_share,
                     const robot_model::SensorReadings& sensors);

/// The external inputs s_i (Eq. 1) of the entrainment pathway, one per neuron of `neurons`.
void entrainment_inputs(const BalanceFeedback& feedback, const BalanceJoints& joints, double ramp,
                        const robot_model::SensorReadings& sensors, int neurons, Eigen::VectorXd& inputs);

}  // namespace eros::cpg
