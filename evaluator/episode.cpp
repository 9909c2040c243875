#include "evaluator/episode.hpp"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace eros::evaluator {

std::string validate(const EpisodeSettings& s) {
  if (!(std::isfinite(s.seconds) && s.seconds > 0 && s.seconds <= 3600))
    return "seconds must be in (0, 3600], got " + std::to_string(s.seconds);
  if (std::string why = engine::validate(s.world); !why.empty()) return why;
  if (std::string why = robot_model::validate(s.servos); !why.empty()) return why;
  if (std::string why = robot_model::validate(s.walking); !why.empty()) return why;
  if (std::string why = validate(s.fitness); !why.empty()) return why;
  if (std::string why = validate(s.fall); !why.empty()) return why;
  if (!(std::isfinite(s.genes.min) && std::isfinite(s.genes.max) && 0 <= s.genes.min && s.genes.min < s.genes.max))
    return "gene range must satisfy 0 <= h_min < h_max";
  if (s.physics_steps_per_control_tick < 1 || s.physics_steps_per_control_tick > 1000)
    return "physics_steps_per_control_tick must be in [1, 1000]";
  if (!(s.runaway_speed_mps > 0)) return "runaway_speed_mps must be positive";
  if (std::string why = validate(s.sls); !why.empty()) return why;
  if (std::string why = validate(s.disturbance); !why.empty()) return why;
  return {};
}

std::string validate_genome(const std::vector<double>& genome, const GeneRange& genes) {
  std::ostringstream why;
  if (genome.size() != robot_model::kWeightGroups) {
    why << "genome must have " << robot_model::kWeightGroups << " genes (S1..S7), got " << genome.size();
    return why.str();
  }
  for (std::size_t i = 0; i < genome.size(); ++i) {
    if (!std::isfinite(genome[i])) {
      why << "gene S" << i + 1 << " is not a finite number";
      return why.str();
    }
    if (genome[i] < genes.min || genome[i] > genes.max) {
      why << "gene S" << i + 1 << " = " << genome[i] << " is outside [h_min, h_max] = [" << genes.min << ", "
          << genes.max << "]";
      return why.str();
    }
  }
  return {};
}

robot_model::Genome default_genome() { return robot_model::kPaperBestGenome; }

EpisodeResult run_episode(const robot_model::RobotModel& model, const robot_model::Genome& genome,
                          const EpisodeSettings& settings, const TraceSink& trace) {
  if (const std::string why = validate(settings); !why.empty()) throw std::invalid_argument("episode settings: " + why);
  if (const std::string why = validate_genome({genome.begin(), genome.end()}, settings.genes); !why.empty())
    throw std::invalid_argument(why);

  const robot_model::MatsuokaNetwork network = robot_model::MatsuokaNetwork::eros(settings.walking.oscillator);
  const robot_model::WalkingController controller(model, settings.walking);
  robot_model::MatsuokaState cpg(network, genome);

  engine::World world(settings.world);
  robot_model::Placement placement;
  placement.joint_angles_rad = controller.initial_posture();
  robot_model::Robot robot(world, model, settings.servos, placement);

  const int substeps = settings.physics_steps_per_control_tick;
  const double tick_s = settings.world.time_step_s * substeps;
  const long long ticks = std::llround(settings.seconds / tick_s);

  EpisodeResult result;
  result.genome = genome;
  FitnessAccumulator fitness(settings.fitness, settings.seconds, settings.fall.max_tilt_rad);
  robot_model::SensorReadings sensors = robot.read_sensors();
  const Eigen::Vector3d start = sensors.torso_position_m;
  double previous_yaw = sensors.torso_yaw_rad;
  std::vector<double> targets;
  robot_model::WalkingController::State controller_state;
  // The controller and the SLS read `seen` (with noise, if any); the metrics use `sensors`.
  robot_model::SensorReadings seen = sensors;
  SensorNoise noise(settings.disturbance);
  const std::vector<Push> pushes = push_schedule(settings.disturbance, settings.seconds);
  std::optional<StabilityLearner> sls;
  if (settings.sls.enabled) sls.emplace(settings.sls, tick_s);
  Oscillation sums;
  long long measured_ticks = 0;

  for (long long tick = 0; tick < ticks; ++tick) {
    const double t = static_cast<double>(tick) * tick_s;
    cpg.step(tick_s);
    if (noise.active()) {
      seen = sensors;
      noise.apply(seen);
    }
    const robot_model::SensorReadings& read = noise.active() ? seen : sensors;
    controller.targets(t, tick_s, cpg, read, controller_state, targets);
    if (sls) {
      sls->observe(read);
      const double ramp = controller.ramp(t);  // feedback grows with the gait, as the fixed feedback does not need to
      for (int n = 1; n <= robot_model::kCpgJoints; ++n) targets[controller.joint_of(n)] += ramp * sls->correction(n);
    }
    robot.set_joint_targets(targets);
    const Eigen::Vector3d push = push_force_at(pushes, t);
    robot.set_torso_external_force(push);
    if (trace) trace({t, sensors, cpg, robot.joint_targets(), robot, sls ? &*sls : nullptr, push});
    robot.step(substeps);
    robot.read_sensors(sensors);
    result.sim_seconds = world.time_s();
    if (!sensors.torso_position_m.allFinite() || !(sensors.torso_velocity_mps.norm() < settings.runaway_speed_mps) ||
        !cpg.finite()) {
      result.valid = false;
      result.reason = "simulation diverged at t = " + std::to_string(result.sim_seconds) + " s";
      break;
    }
    double yaw_change = sensors.torso_yaw_rad - previous_yaw;
    yaw_change = std::remainder(yaw_change, 2 * std::numbers::pi);  // unwrap
    previous_yaw = sensors.torso_yaw_rad;
    fitness.add_tick(tick_s, sensors.torso_pitch_rad, sensors.torso_roll_rad, yaw_change);
    sums.rms_pitch_rad += sensors.torso_pitch_rad * sensors.torso_pitch_rad;
    sums.rms_roll_rad += sensors.torso_roll_rad * sensors.torso_roll_rad;
    sums.rms_pitch_rate_rad_s += std::pow(sensors.torso_angular_velocity_rad_s.y(), 2);
    sums.rms_roll_rate_rad_s += std::pow(sensors.torso_angular_velocity_rad_s.x(), 2);
    ++measured_ticks;
    if (has_fallen(settings.fall, sensors.torso_position_m.z(), start.z(), sensors.torso_pitch_rad,
                   sensors.torso_roll_rad)) {
      result.fell = true;
      result.fall_time_s = result.sim_seconds;
      break;
    }
  }
  result.distance_m = sensors.torso_position_m.x() - start.x();
  result.lateral_drift_m = sensors.torso_position_m.y() - start.y();
  result.mean_velocity_mps = result.distance_m / settings.seconds;
  if (measured_ticks > 0) {
    const double n = static_cast<double>(measured_ticks);
    result.oscillation = {std::sqrt(sums.rms_pitch_rad / n), std::sqrt(sums.rms_roll_rad / n),
                          std::sqrt(sums.rms_pitch_rate_rad_s / n), std::sqrt(sums.rms_roll_rate_rad_s / n)};
  }
  if (sls) result.sls = SlsOutcome{sls->gains(), sls->mean_error(), sls->learning_steps()};
  if (!result.valid) {
    result.fitness = FitnessAccumulator::worst(settings.fitness, settings.fall.max_tilt_rad);
    return result;
  }
  result.fitness = fitness.finish(result.distance_m, result.fell, result.sim_seconds);
  return result;
}

}  // namespace eros::evaluator
