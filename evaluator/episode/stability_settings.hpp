#pragma once
// The SLS's settings (stability_learning.hpp), apart from the learner: what settings code
// needs without the robot.

#include <string>

namespace eros::evaluator {

struct StabilitySettings {
  bool enabled = false;
  // Normalisation: a channel's deviation divided by its scale, then clipped to ±input_clip.
  double tilt_scale_rad = 0.05;    ///< about 2–5× the RMS tilt of the default walk
  double rate_scale_rad_s = 0.5;   ///< about 2× its RMS angular velocity
  double sole_scale_n = 7.36;      ///< a quarter of the robot's weight
  double input_clip = 3;
  /// First-order low-pass on the gyro before it enters (s; 0: the raw gyro, as in the paper).
  double rate_filter_s = 0;
  // Eq. (11) gains: joint correction (rad) per unit normalised channel at q = 1. The sign
  // turns Table 1's α into this body's joint directions (chosen in the simulator); the
  // strength, half of what the earlier physics wanted, chosen on development seeds under the
  // converged physics (docs/sls.md).
  double pitch_tilt_gain_rad = -0.025;  ///< St_1
  double roll_tilt_gain_rad = 0.025;    ///< St_2
  double pitch_rate_gain_rad = -0.015;  ///< Sa_1
  double roll_rate_gain_rad = 0.015;    ///< Sa_2
  double sole_gain_rad = 0.01;          ///< Sp_1..Sp_8
  /// The waiting time: q acts for this long before the sensors are read to learn from them.
  double learning_period_s = 0.02;
  double eta_w = 0.01, eta_v = 0.02, eta_u = 0.02;  ///< the paper's rates (Eqs. 16–18)
  double initial_weight_range = 0.5;
  int seed = 1;  ///< of the network's initial weights
};

std::string validate(const StabilitySettings& settings);

}  // namespace eros::evaluator
