#pragma once
// One episode: a genome (S1–S7) drives the EROS body through the CPG for a fixed time on
// flat ground; the result carries the paper's fitness and the walk's measurements.
// A pure function of (model, genome, settings): same inputs, bit-identical result.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/world.hpp"
#include "evaluator/disturbance.hpp"
#include "evaluator/fall.hpp"
#include "evaluator/fitness.hpp"
#include "evaluator/stability_learning.hpp"
#include "robot_model/robot.hpp"
#include "robot_model/walking_controller.hpp"

namespace eros::evaluator {

struct GeneRange {
  double min = 1.0, max = 2.5;  ///< [h_min, h_max] (READING.md §5)
};

struct EpisodeSettings {
  double seconds = 9.0;  ///< the paper's episode length (s)
  /// 2 ms: halving it changes the default walk's distance by 2.4 % (docs/controller.md).
  engine::WorldSettings world{.time_step_s = 0.002};
  robot_model::ServoSettings servos;
  robot_model::WalkingDesign walking;
  FitnessSettings fitness;
  FallCriteria fall;
  GeneRange genes;
  StabilitySettings sls;              ///< the stability learning system (off by default)
  DisturbanceSettings disturbance;    ///< pushes and sensor noise (none by default)
  int physics_steps_per_control_tick = 1;  ///< the CPG and controller run every this many physics steps
  double runaway_speed_mps = 50;  ///< a torso faster than this means the simulation diverged
};

std::string validate(const EpisodeSettings& settings);
/// Empty when the genome is usable under `genes`, else which gene is wrong and why.
std::string validate_genome(const std::vector<double>& genome, const GeneRange& genes);

/// The project's documented default walking genome (docs/controller.md).
robot_model::Genome default_genome();

/// How much the torso rocks: RMS over the episode's ticks (until a fall), true sensor values.
struct Oscillation {
  double rms_pitch_rad = 0, rms_roll_rad = 0;
  double rms_pitch_rate_rad_s = 0, rms_roll_rate_rad_s = 0;
};

/// What the SLS ended an episode with.
struct SlsOutcome {
  StabilityLearner::Channels final_gains{};  ///< q, Table 2 order
  double mean_error = 0;                     ///< mean ½ Σ (d − S)² over the learning steps
  long long learning_steps = 0;
};

struct EpisodeResult {
  robot_model::Genome genome{};
  Fitness fitness;
  double mean_velocity_mps = 0;  ///< forward distance / planned time
  double distance_m = 0;         ///< forward (+x) displacement of the torso's centre of mass
  double lateral_drift_m = 0;    ///< sideways (y) displacement
  bool fell = false;
  std::optional<double> fall_time_s;
  bool valid = true;
  std::string reason;            ///< why not valid
  double sim_seconds = 0;
  Oscillation oscillation;
  std::optional<SlsOutcome> sls;  ///< set when the SLS ran
};

/// What a trace line holds: one control tick.
struct TickTrace {
  double time_s;
  const robot_model::SensorReadings& sensors;
  const robot_model::MatsuokaState& cpg;
  const std::vector<double>& targets_rad;
  const robot_model::Robot& robot;
  const StabilityLearner* sls;      ///< null when the SLS is off
  const Eigen::Vector3d& push_force_n;
};
using TraceSink = std::function<void(const TickTrace&)>;

/// Runs one episode. Throws std::invalid_argument on bad settings or genome; a diverged
/// simulation is a result with valid = false.
EpisodeResult run_episode(const robot_model::RobotModel& model, const robot_model::Genome& genome,
                          const EpisodeSettings& settings, const TraceSink& trace = {});

}  // namespace eros::evaluator
