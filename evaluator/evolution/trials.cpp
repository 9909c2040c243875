#include "evaluator/evolution/trials.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "ga/random.hpp"

namespace eros::evaluator {
namespace {

constexpr int kMaxTrials = 1000;

std::string range_problem(const char* name, const std::optional<DrawRange>& r, double lo, double hi) {
  if (!r) return {};
  if (!(std::isfinite(r->min) && std::isfinite(r->max) && r->min <= r->max && r->min >= lo && r->max <= hi))
    return std::string("trials.") + name + " must be [min, max] with " + nlohmann::json(lo).dump() + " <= min <= max <= " +
           nlohmann::json(hi).dump() + ", got [" + nlohmann::json(r->min).dump() + ", " + nlohmann::json(r->max).dump() + "]";
  return {};
}

nlohmann::json range_json(const std::optional<DrawRange>& r) {
  return r ? nlohmann::json::array({r->min, r->max}) : nlohmann::json(nullptr);
}

std::optional<DrawRange> range_from(const std::string& name, const nlohmann::json& v) {
  if (v.is_null()) return std::nullopt;
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    throw std::invalid_argument("trials." + name + " must be [min, max] (numbers) or null, got " + v.dump());
  return DrawRange{v[0].get<double>(), v[1].get<double>()};
}

bool flag_from(const std::string& name, const nlohmann::json& v) {
  if (!v.is_boolean()) throw std::invalid_argument("trials." + name + " must be true or false, got " + v.dump());
  return v.get<bool>();
}

// A seed setting (an int) from a trial's stream: non-negative, below 2^31.
int draw_seed(ga::Random& rng) { return static_cast<int>(rng.next() >> 33); }

}  // namespace

std::string to_string(TrialSettings::Aggregate a) {
  switch (a) {
    case TrialSettings::Aggregate::mean: return "mean";
    case TrialSettings::Aggregate::worst: return "worst";
    case TrialSettings::Aggregate::worst_quarter: return "worst_quarter";
  }
  return "mean";
}

std::string validate(const TrialSettings& s) {
  if (s.count < 1 || s.count > kMaxTrials)
    return "trials.count must be in [1, " + std::to_string(kMaxTrials) + "], got " + std::to_string(s.count);
  if (std::string why = range_problem("roughness_m", s.roughness_m, 0, 0.2); !why.empty()) return why;
  if (std::string why = range_problem("ground_friction", s.ground_friction, 0, 10); !why.empty()) return why;
  if (std::string why = range_problem("push_force_n", s.push_force_n, 0, 1000); !why.empty()) return why;
  if (s.reevaluate_survivors && !s.per_generation)
    return "trials.reevaluate_survivors needs trials.per_generation (the survivors meet the generation's trials)";
  if (s.curriculum_generations < 0 || s.curriculum_generations > 1000000)
    return "trials.curriculum_generations must be in [0, 1000000], got " + std::to_string(s.curriculum_generations);
  return {};
}

std::vector<std::string> drawn_settings(const TrialSettings& s) {
  std::vector<std::string> paths;
  if (s.roughness_m) paths.push_back("terrain.roughness_m");
  if (s.ground_friction) paths.push_back("world.ground_friction");
  if (s.push_force_n) paths.push_back("disturbance.push_force_n");
  return paths;
}

bool is_single(const TrialSettings& s) {
  return s.count == 1 && !s.terrain_seed && !s.roughness_m && !s.ground_friction && !s.push_force_n &&
         !s.disturbance_seed && !s.sls_seed;
}

nlohmann::json to_json(const TrialSettings& s) {
  return {{"count", s.count},
          {"aggregate", to_string(s.aggregate)},
          {"terrain_seed", s.terrain_seed},
          {"roughness_m", range_json(s.roughness_m)},
          {"ground_friction", range_json(s.ground_friction)},
          {"push_force_n", range_json(s.push_force_n)},
          {"disturbance_seed", s.disturbance_seed},
          {"sls_seed", s.sls_seed},
          {"per_generation", s.per_generation},
          {"curriculum_generations", s.curriculum_generations},
          {"reevaluate_survivors", s.reevaluate_survivors}};
}

TrialSettings apply_trials(TrialSettings s, const nlohmann::json& json) {
  if (!json.is_object()) throw std::invalid_argument("trials must be a JSON object, got " + json.dump());
  for (const auto& [key, v] : json.items()) {
    if (key == "count") {
      if (!v.is_number_integer() || v.get<long long>() < 1 || v.get<long long>() > kMaxTrials)
        throw std::invalid_argument("trials.count must be an integer in [1, " + std::to_string(kMaxTrials) + "], got " +
                                    v.dump());
      s.count = static_cast<int>(v.get<long long>());
    } else if (key == "aggregate") {
      const std::string name = v.is_string() ? v.get<std::string>() : std::string();
      if (name == "mean") s.aggregate = TrialSettings::Aggregate::mean;
      else if (name == "worst") s.aggregate = TrialSettings::Aggregate::worst;
      else if (name == "worst_quarter") s.aggregate = TrialSettings::Aggregate::worst_quarter;
      else throw std::invalid_argument("trials.aggregate must be \"mean\", \"worst\" or \"worst_quarter\", got " + v.dump());
    } else if (key == "terrain_seed") {
      s.terrain_seed = flag_from(key, v);
    } else if (key == "roughness_m") {
      s.roughness_m = range_from(key, v);
    } else if (key == "ground_friction") {
      s.ground_friction = range_from(key, v);
    } else if (key == "push_force_n") {
      s.push_force_n = range_from(key, v);
    } else if (key == "disturbance_seed") {
      s.disturbance_seed = flag_from(key, v);
    } else if (key == "sls_seed") {
      s.sls_seed = flag_from(key, v);
    } else if (key == "per_generation") {
      s.per_generation = flag_from(key, v);
    } else if (key == "reevaluate_survivors") {
      s.reevaluate_survivors = flag_from(key, v);
    } else if (key == "curriculum_generations") {
      if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > 1000000)
        throw std::invalid_argument("trials.curriculum_generations must be an integer in [0, 1000000], got " + v.dump());
      s.curriculum_generations = static_cast<int>(v.get<long long>());
    } else {
      throw std::invalid_argument("unknown field 'trials." + key + "'");
    }
  }
  if (const std::string why = validate(s); !why.empty()) throw std::invalid_argument(why);
  return s;
}

std::uint64_t trial_base_seed(const TrialSettings& s, std::uint64_t run_seed, std::uint64_t individual_seed,
                              int generation) {
  if (!s.per_generation) return individual_seed;
  // A stream apart from the individuals' (run seed, index) ones.
  const std::uint64_t generations_stream = ga::derive_seed(run_seed, ~std::uint64_t{0});
  return ga::derive_seed(generations_stream, static_cast<std::uint64_t>(generation));
}

std::vector<Trial> make_trials(const EpisodeSettings& base, const TrialSettings& s, std::uint64_t trial_base_seed,
                               int generation) {
  // The curriculum's share of each range's width open in this generation.
  const double opened = s.curriculum_generations > 0
                            ? std::min(1.0, static_cast<double>(generation + 1) / s.curriculum_generations)
                            : 1.0;
  std::vector<Trial> trials;
  for (int t = 0; t < s.count; ++t) {
    Trial trial;
    trial.seed = ga::derive_seed(trial_base_seed, static_cast<std::uint64_t>(t));
    trial.episode = base;
    ga::Random rng(trial.seed);
    // Every draw is made, in this order, whether or not it is used.
    const int terrain_seed = draw_seed(rng);
    const double roughness = rng.uniform();
    const double friction = rng.uniform();
    const double push = rng.uniform();
    const int disturbance_seed = draw_seed(rng);
    const int sls_seed = draw_seed(rng);
    auto within = [](const DrawRange& r, double u) { return r.min + (r.max - r.min) * u; };
    auto within_curriculum = [&](const DrawRange& r, double u) { return r.min + (r.max - r.min) * opened * u; };
    if (s.terrain_seed) trial.conditions["terrain.seed"] = trial.episode.terrain.seed = terrain_seed;
    if (s.roughness_m)
      trial.conditions["terrain.roughness_m"] = trial.episode.terrain.roughness_m =
          within_curriculum(*s.roughness_m, roughness);
    if (s.ground_friction)
      trial.conditions["world.ground_friction"] = trial.episode.world.ground_friction =
          within(*s.ground_friction, friction);
    if (s.push_force_n)
      trial.conditions["disturbance.push_force_n"] = trial.episode.disturbance.push_force_n =
          within_curriculum(*s.push_force_n, push);
    if (s.disturbance_seed) trial.conditions["disturbance.seed"] = trial.episode.disturbance.seed = disturbance_seed;
    if (s.sls_seed) trial.conditions["sls.seed"] = trial.episode.sls.seed = sls_seed;
    trials.push_back(std::move(trial));
  }
  return trials;
}

EpisodeResult aggregate(const std::vector<EpisodeResult>& trials, TrialSettings::Aggregate how) {
  if (trials.empty()) throw std::invalid_argument("aggregate: no trials");
  std::vector<std::size_t> order(trials.size());
  std::iota(order.begin(), order.end(), 0);
  // Worst first (fitness is minimised: the largest total); ties keep trial order.
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return trials[a].fitness.total > trials[b].fitness.total; });
  std::size_t selected = trials.size();
  if (how == TrialSettings::Aggregate::worst) selected = 1;
  if (how == TrialSettings::Aggregate::worst_quarter) selected = (trials.size() + 3) / 4;
  std::vector<std::size_t> chosen(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(selected));
  if (how == TrialSettings::Aggregate::mean) std::iota(chosen.begin(), chosen.end(), 0);  // sum in trial order

  EpisodeResult out;
  out.genome = trials.front().genome;
  const double n = static_cast<double>(chosen.size());
  for (std::size_t i : chosen) {
    const EpisodeResult& r = trials[i];
    out.fitness.total += r.fitness.total / n;
    out.fitness.tilt_pitch += r.fitness.tilt_pitch / n;
    out.fitness.tilt_roll += r.fitness.tilt_roll / n;
    out.fitness.velocity_shortfall += r.fitness.velocity_shortfall / n;
    out.fitness.heading_change += r.fitness.heading_change / n;
    out.fitness.fall_penalty += r.fitness.fall_penalty / n;
    if (r.fitness.task) out.fitness.task = out.fitness.task.value_or(0) + *r.fitness.task / n;
    out.mean_velocity_mps += r.mean_velocity_mps / n;
    out.distance_m += r.distance_m / n;
    out.lateral_drift_m += r.lateral_drift_m / n;
    out.sim_seconds += r.sim_seconds / n;
    out.oscillation.rms_pitch_rad += r.oscillation.rms_pitch_rad / n;
    out.oscillation.rms_roll_rad += r.oscillation.rms_roll_rad / n;
    out.oscillation.rms_pitch_rate_rad_s += r.oscillation.rms_pitch_rate_rad_s / n;
    out.oscillation.rms_roll_rate_rad_s += r.oscillation.rms_roll_rate_rad_s / n;
    if (r.fell) {
      out.fell = true;
      if (r.fall_time_s && (!out.fall_time_s || *r.fall_time_s < *out.fall_time_s)) {
        out.fall_time_s = r.fall_time_s;
        out.fall = r.fall;  // the earliest fall's analysis
      }
    }
  }
  out.sls = trials[chosen.front()].sls;
  for (const EpisodeResult& r : trials) {
    if (!r.valid) {
      out.valid = false;
      out.reason = r.reason;
      break;
    }
  }
  return out;
}

}  // namespace eros::evaluator
