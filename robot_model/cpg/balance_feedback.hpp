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

#include "robot_model/cpg/balance_feedback_settings.hpp"
#include "robot_model/sensor_readings.hpp"

namespace eros::cpg {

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
