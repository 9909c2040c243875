#include "evaluator/episode/result_json.hpp"

namespace eros::evaluator {

nlohmann::json result_fields(const EpisodeResult& r) {
  const Fitness& f = r.fitness;
  return {{"genome", r.genome},
          {"fitness",
           {{"total", f.total},
            {"tilt_pitch", f.tilt_pitch},
            {"tilt_roll", f.tilt_roll},
            {"velocity_shortfall", f.velocity_shortfall},
            {"heading_change", f.heading_change},
            {"fall_penalty", f.fall_penalty}}},
          {"mean_velocity_mps", r.mean_velocity_mps},
          {"distance_m", r.distance_m},
          {"lateral_drift_m", r.lateral_drift_m},
          {"fell", r.fell},
          {"fall_time_s", r.fall_time_s ? nlohmann::json(*r.fall_time_s) : nlohmann::json(nullptr)},
          {"fall", r.fall ? nlohmann::json{{"direction", r.fall->direction},
                                            {"side", r.fall->side},
                                            {"stance", r.fall->stance},
                                            {"onset_s", r.fall->onset_s},
                                            {"single_support_s", r.fall->single_support_s},
                                            {"first_sign", r.fall->first_sign},
                                            {"first_sign_s", r.fall->first_sign_s}}
                          : nlohmann::json(nullptr)},
          {"valid", r.valid},
          {"reason", r.reason},
          {"sim_seconds", r.sim_seconds},
          {"oscillation",
           {{"rms_pitch_rad", r.oscillation.rms_pitch_rad},
            {"rms_roll_rad", r.oscillation.rms_roll_rad},
            {"rms_pitch_rate_rad_s", r.oscillation.rms_pitch_rate_rad_s},
            {"rms_roll_rate_rad_s", r.oscillation.rms_roll_rate_rad_s}}},
          {"sls", r.sls ? nlohmann::json{{"final_q", r.sls->final_gains},
                                         {"mean_error", r.sls->mean_error},
                                         {"learning_steps", r.sls->learning_steps}}
                        : nlohmann::json(nullptr)}};
}

nlohmann::json cpg_fields(const cpg::CpgOscillation& cpg) {
  return {{"oscillates", cpg.oscillates}, {"frequency_hz", cpg.frequency_hz}, {"min_amplitude", cpg.min_amplitude}};
}

}  // namespace eros::evaluator
