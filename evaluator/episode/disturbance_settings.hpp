#pragma once
// How an episode is disturbed (disturbance.hpp), apart from the code that does it: what
// settings code needs without the robot.

#include <string>

namespace eros::evaluator {

struct DisturbanceSettings {
  int seed = 0;                    ///< of the push schedule and the noise stream
  int push_count = 0;              ///< pushes per episode (0: none)
  double push_force_n = 0;         ///< horizontal force on the torso's centre of mass
  double push_duration_s = 0.1;
  double push_start_s = 3.0;       ///< pushes start after this (the CPG ramp ends at 3 s)
  double tilt_noise_rad = 0;       ///< standard deviation of Gaussian noise on pitch and roll
  double rate_noise_rad_s = 0;     ///< on the gyro
  double sole_noise_n = 0;         ///< on each sole force sensor
};

std::string validate(const DisturbanceSettings& settings);

}  // namespace eros::evaluator
