#pragma once
// How a fall happened: its direction, which foot was down when it began, how long that foot
// had carried the body alone, and what the sensors showed first (docs/controller.md, "How walkers fall").
// The recorder keeps the last seconds of true readings at every tick; the analysis runs once,
// at the fall, and reads only that window, so an upright episode costs a few stores per tick.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "robot_model/robot.hpp"

namespace eros::evaluator {

struct FallAnalysis {
  /// "outward" (sideways over the stance foot's outer edge), "inward" (sideways toward the
  /// swing side), "forward" or "backward"; sideways when |roll| ≥ |pitch| at the fall.
  std::string direction;
  std::string side;          ///< "left" or "right": the way it fell sideways; "" for forward, backward
  std::string stance;        ///< the foot that carried the body from the onset to the fall: "left", "right", "both" or "none"
  double onset_s = 0;        ///< the fall begins: the last time the tilt toward the fall was within kOnsetTilt_rad
  double single_support_s = 0;  ///< how long the stance foot had carried the body alone at the onset (−1: no single stance foot, or all the window)
  std::string first_sign;    ///< the first of the warning signs in the window before the fall
  double first_sign_s = 0;   ///< when it showed
};

/// Tilt toward the fall within which the walk still counts as normal sway (rad).
constexpr double kOnsetTilt_rad = 0.1;

class FallRecorder {
 public:
  /// Keeps `window_s` of history at a tick of `tick_s`.
  FallRecorder(double tick_s, double window_s = 2.0);
  /// One tick's true readings (after its physics step).
  void record(double time_s, const robot_model::SensorReadings& sensors);
  /// The analysis of a fall at the last recorded tick.
  FallAnalysis analyse() const;

 private:
  struct Sample {
    double time_s, roll_rad, pitch_rad, roll_rate_rad_s, pitch_rate_rad_s, left_n, right_n;
  };
  const Sample& at(std::size_t back) const;  ///< back = 0: the newest
  std::vector<Sample> ring_;
  std::size_t next_ = 0, count_ = 0;
};

}  // namespace eros::evaluator
