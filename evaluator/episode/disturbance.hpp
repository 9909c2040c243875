#pragma once
// Disturbances for robustness experiments: horizontal pushes on the torso and noise on
// the sensors the controller reads. Both come from one seed and are drawn the same way
// whatever the controller does, so two arms of an experiment (say without and with the
// SLS) meet exactly the same pushes and the same noise sequence.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ga/random.hpp"
#include "robot_model/robot.hpp"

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

struct Push {
  double start_s, end_s;
  Eigen::Vector3d force_n;  ///< world frame, horizontal
};

/// The pushes of an episode of `seconds`, sorted by start: times uniform in
/// [push_start_s, seconds − push_duration_s], directions uniform on the horizontal circle.
std::vector<Push> push_schedule(const DisturbanceSettings& settings, double seconds);

/// Force on the torso at time t (zero between pushes).
Eigen::Vector3d push_force_at(const std::vector<Push>& pushes, double time_s);

/// Noise on what the controller senses; the true readings stay untouched for the metrics.
class SensorNoise {
 public:
  explicit SensorNoise(const DisturbanceSettings& settings);
  bool active() const { return active_; }
  /// Adds one draw to pitch, roll, gyro x/y/z and each sole force (forces stay >= 0).
  void apply(robot_model::SensorReadings& readings);

 private:
  DisturbanceSettings settings_;
  ga::Random random_;
  bool active_;
};

}  // namespace eros::evaluator
