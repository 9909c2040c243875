#include "evaluator/episode/settings_json.hpp"

#include <functional>
#include <map>
#include <stdexcept>

namespace eros::evaluator {
namespace {

// Every overridable number, by its JSON path ("section.field"), bound to its place.
std::map<std::string, double*> numeric_fields(EpisodeSettings& s) {
  cpg::WalkingDesign& w = s.walking;
  return {
      {"seconds", &s.seconds},
      {"world.time_step_s", &s.world.time_step_s},
      {"world.gravity_mps2", &s.world.gravity_mps2},
      {"world.ground_friction", &s.world.ground_friction},
      {"servos.motor_gain_per_s", &s.servos.motor_gain_per_s},
      {"servos.pd_kp_nm_per_rad", &s.servos.pd_kp_nm_per_rad},
      {"servos.pd_kd_nms_per_rad", &s.servos.pd_kd_nms_per_rad},
      {"walking.tau_s", &w.oscillator.tau_s},
      {"walking.tau_adapt_s", &w.oscillator.tau_adapt_s},
      {"walking.adaptation_gain", &w.oscillator.adaptation_gain},
      {"walking.tonic_input", &w.oscillator.tonic_input},
      {"walking.hip_pitch_posture_rad", &w.hip_pitch_posture_rad},
      {"walking.hip_pitch_gain", &w.hip_pitch_gain},
      {"walking.knee_posture_rad", &w.knee_posture_rad},
      {"walking.knee_gain", &w.knee_gain},
      {"walking.hip_roll_gain", &w.hip_roll_gain},
      {"walking.ankle_roll_gain", &w.ankle_roll_gain},
      {"walking.ankle_pitch_cpg_gain", &w.ankle_pitch_cpg_gain},
      {"walking.ankle_pitch_cpg_offset", &w.ankle_pitch_cpg_offset},
      {"walking.shoulder_pitch_gain", &w.shoulder_pitch_gain},
      {"walking.shoulder_roll_posture_rad", &w.shoulder_roll_posture_rad},
      {"walking.shoulder_roll_gain", &w.shoulder_roll_gain},
      {"walking.elbow_rad", &w.elbow_rad},
      {"walking.hip_pitch_per_torso_pitch", &w.hip_pitch_per_torso_pitch},
      {"walking.hip_pitch_per_torso_pitch_rate", &w.hip_pitch_per_torso_pitch_rate},
      {"walking.pitch_rate_filter_s", &w.pitch_rate_filter_s},
      {"walking.hip_roll_per_torso_roll", &w.hip_roll_per_torso_roll},
      {"walking.hip_yaw_per_torso_yaw", &w.hip_yaw_per_torso_yaw},
      {"walking.ramp_start_s", &w.ramp_start_s},
      {"walking.ramp_end_s", &w.ramp_end_s},
      {"fitness.target_velocity_mps", &s.fitness.target_velocity_mps},
      {"fitness.epsilon_pitch", &s.fitness.weights.tilt_pitch},
      {"fitness.epsilon_roll", &s.fitness.weights.tilt_roll},
      {"fitness.epsilon_velocity", &s.fitness.weights.velocity},
      {"fitness.epsilon_heading", &s.fitness.weights.heading_change},
      {"fall.min_torso_height_fraction", &s.fall.min_torso_height_fraction},
      {"fall.max_tilt_rad", &s.fall.max_tilt_rad},
      {"genes.min", &s.genes.min},
      {"genes.max", &s.genes.max},
      {"sls.tilt_scale_rad", &s.sls.tilt_scale_rad},
      {"sls.rate_scale_rad_s", &s.sls.rate_scale_rad_s},
      {"sls.sole_scale_n", &s.sls.sole_scale_n},
      {"sls.input_clip", &s.sls.input_clip},
      {"sls.rate_filter_s", &s.sls.rate_filter_s},
      {"sls.pitch_tilt_gain_rad", &s.sls.pitch_tilt_gain_rad},
      {"sls.roll_tilt_gain_rad", &s.sls.roll_tilt_gain_rad},
      {"sls.pitch_rate_gain_rad", &s.sls.pitch_rate_gain_rad},
      {"sls.roll_rate_gain_rad", &s.sls.roll_rate_gain_rad},
      {"sls.sole_gain_rad", &s.sls.sole_gain_rad},
      {"sls.learning_period_s", &s.sls.learning_period_s},
      {"sls.eta_w", &s.sls.eta_w},
      {"sls.eta_v", &s.sls.eta_v},
      {"sls.eta_u", &s.sls.eta_u},
      {"sls.initial_weight_range", &s.sls.initial_weight_range},
      {"disturbance.push_force_n", &s.disturbance.push_force_n},
      {"disturbance.push_duration_s", &s.disturbance.push_duration_s},
      {"disturbance.push_start_s", &s.disturbance.push_start_s},
      {"disturbance.tilt_noise_rad", &s.disturbance.tilt_noise_rad},
      {"disturbance.rate_noise_rad_s", &s.disturbance.rate_noise_rad_s},
      {"disturbance.sole_noise_n", &s.disturbance.sole_noise_n},
  };
}

std::map<std::string, int*> integer_fields(EpisodeSettings& s) {
  return {{"world.solver_iterations", &s.world.solver_iterations},
          {"physics_steps_per_control_tick", &s.physics_steps_per_control_tick},
          {"sls.seed", &s.sls.seed},
          {"disturbance.seed", &s.disturbance.seed},
          {"disturbance.push_count", &s.disturbance.push_count}};
}

std::map<std::string, bool*> boolean_fields(EpisodeSettings& s) { return {{"sls.enabled", &s.sls.enabled}}; }

}  // namespace

nlohmann::json to_json(const EpisodeSettings& settings) {
  EpisodeSettings copy = settings;
  nlohmann::json out = nlohmann::json::object();
  auto put = [&](const std::string& path, nlohmann::json value) {
    const auto dot = path.find('.');
    if (dot == std::string::npos)
      out[path] = value;
    else
      out[path.substr(0, dot)][path.substr(dot + 1)] = value;
  };
  for (const auto& [path, field] : numeric_fields(copy)) put(path, *field);
  for (const auto& [path, field] : integer_fields(copy)) put(path, *field);
  for (const auto& [path, field] : boolean_fields(copy)) put(path, *field);
  put("servos.mode", robot_model::to_string(settings.servos.mode));
  return out;
}

void apply_overrides(EpisodeSettings& settings, const nlohmann::json& overrides) {
  if (!overrides.is_object()) throw std::invalid_argument("settings must be a JSON object");
  const auto numbers = numeric_fields(settings);
  const auto integers = integer_fields(settings);
  const auto booleans = boolean_fields(settings);
  std::function<void(const nlohmann::json&, const std::string&)> visit = [&](const nlohmann::json& node,
                                                                             const std::string& prefix) {
    for (const auto& [key, value] : node.items()) {
      const std::string path = prefix.empty() ? key : prefix + "." + key;
      if (value.is_object() && prefix.empty()) {
        visit(value, path);
      } else if (path == "servos.mode") {
        if (value == "motor")
          settings.servos.mode = robot_model::ServoSettings::Mode::motor;
        else if (value == "pd")
          settings.servos.mode = robot_model::ServoSettings::Mode::pd;
        else
          throw std::invalid_argument("settings field 'servos.mode' must be \"motor\" or \"pd\"");
      } else if (const auto n = numbers.find(path); n != numbers.end()) {
        if (!value.is_number()) throw std::invalid_argument("settings field '" + path + "' must be a number");
        *n->second = value.get<double>();
      } else if (const auto i = integers.find(path); i != integers.end()) {
        if (!value.is_number_integer()) throw std::invalid_argument("settings field '" + path + "' must be an integer");
        if (value.get<long long>() < -1000000000LL || value.get<long long>() > 1000000000LL)
          throw std::invalid_argument("settings field '" + path + "' is out of range");
        *i->second = value.get<int>();
      } else if (const auto b = booleans.find(path); b != booleans.end()) {
        if (!value.is_boolean()) throw std::invalid_argument("settings field '" + path + "' must be true or false");
        *b->second = value.get<bool>();
      } else {
        throw std::invalid_argument("unknown settings field '" + path + "'");
      }
    }
  };
  visit(overrides, "");
}

}  // namespace eros::evaluator
