#pragma once
// The paper's fitness (Sect. 3.2, Eqs. 5–10), minimised:
//   f = ε1·σ̄_pitch + ε2·σ̄_roll + ε3·v̄′  (+ ε4·heading change, weight 0 by default)
// with σ̄ the mean |tilt| (Eqs. 5, 7, 8), v̄ the mean forward speed (Eq. 9) and
// v̄′ = max(0, v_target − v̄) the speed not reached (docs/paper.md §4).

#include <optional>
#include <string>

namespace eros::evaluator {

/// The total of an invalid (diverged) episode: worse than any real episode can score.
constexpr double kInvalidFitness = 1e6;

struct FitnessWeights {
  double tilt_pitch = 0.3;      ///< ε1 (Table 4)
  double tilt_roll = 0.3;       ///< ε2
  double velocity = 0.7;        ///< ε3
  double heading_change = 0.0;  ///< the text's third objective, left out of Eq. 10: 0 keeps the paper's f
};

struct FitnessSettings {
  FitnessWeights weights;
  double target_velocity_mps = 0.5;  ///< v_target, above what the robot reaches so the term keeps rewarding speed
  /// Scale of the fall penalty (ε1 + ε2)·threshold: 1 ranks every fall behind every upright robot
  /// that covered the same distance; 0 charges a fall only the rest of the planned time at the
  /// threshold tilt, so a walker that falls late after walking far can beat one that stands still.
  double fall_penalty_scale = 1.0;
  /// Walking too slowly costs like falling: an upright walk slower than this pays the fall
  /// penalty in proportion to the speed it lacks, (1 − v̄/v_min); 0 (the paper's f): off.
  double min_velocity_mps = 0.0;
};

std::string validate(const FitnessSettings& settings);

/// The terms as logged; `total` is their weighted sum.
struct Fitness {
  double total = 0;
  double tilt_pitch = 0;          ///< σ̄_pitch (rad), Eq. 7
  double tilt_roll = 0;           ///< σ̄_roll (rad), Eq. 8
  double velocity_shortfall = 0;  ///< v̄′ (m/s)
  double heading_change = 0;      ///< mean |yaw rate| (rad/s)
  double fall_penalty = 0;        ///< (ε1 + ε2)·max tilt when fallen (or, scaled, too slow), else 0
  std::optional<double> task;     ///< a task's cost (task.hpp), in place of the speed and heading terms
};

/// Accumulates per-tick samples over an episode of planned length T.
class FitnessAccumulator {
 public:
  /// `fallen_tilt_rad`: the tilt charged for every tick after a fall (the fall threshold).
  FitnessAccumulator(const FitnessSettings& settings, double planned_seconds, double fallen_tilt_rad);
  void add_tick(double dt_s, double pitch_rad, double roll_rad, double yaw_change_rad);
  /// `forward_distance_m` over the episode; `fell` at `elapsed_s` (elapsed = planned if not).
  /// With a task's cost (task.hpp), the total takes it in place of the speed and heading
  /// terms (Eq. C7); without, Eq. 10.
  Fitness finish(double forward_distance_m, bool fell, double elapsed_s, std::optional<double> task_cost = {}) const;
  /// For invalid (diverged) results: total = kInvalidFitness.
  static Fitness worst(const FitnessSettings& settings, double fallen_tilt_rad);

 private:
  FitnessSettings settings_;
  double planned_s_, fallen_tilt_rad_;
  double pitch_integral_ = 0, roll_integral_ = 0, yaw_integral_ = 0;
};

}  // namespace eros::evaluator
