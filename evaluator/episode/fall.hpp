#pragma once
// When a robot counts as fallen (the paper has none; docs/paper.md §4).

#include <cmath>
#include <string>

namespace eros::evaluator {

struct FallCriteria {
  /// Fallen when the torso's centre of mass sinks below this fraction of its starting height,
  /// both measured above the ground under the torso: the standing crouch keeps it near 0.95,
  /// a knee on the ground puts it near 0.5.
  double min_torso_height_fraction = 0.7;
  /// Fallen when |pitch| or |roll| of the torso exceeds this (rad, about 40°).
  double max_tilt_rad = 0.7;
};

inline std::string validate(const FallCriteria& c) {
  if (!(std::isfinite(c.min_torso_height_fraction) && c.min_torso_height_fraction > 0 && c.min_torso_height_fraction < 1))
    return "min_torso_height_fraction must be in (0, 1), got " + std::to_string(c.min_torso_height_fraction);
  if (!(std::isfinite(c.max_tilt_rad) && c.max_tilt_rad > 0 && c.max_tilt_rad < 1.6))
    return "max_tilt_rad must be in (0, 1.6), got " + std::to_string(c.max_tilt_rad);
  return {};
}

inline bool has_fallen(const FallCriteria& c, double torso_height_m, double start_height_m, double pitch_rad,
                       double roll_rad) {
  return torso_height_m < c.min_torso_height_fraction * start_height_m || std::abs(pitch_rad) > c.max_tilt_rad ||
         std::abs(roll_rad) > c.max_tilt_rad;
}

}  // namespace eros::evaluator
