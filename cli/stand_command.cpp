#include <chrono>

#include "cli/common.hpp"
#include "evaluator/episode/stand.hpp"

namespace eros::cli {

int stand_command(int argc, char** argv) {
  cxxopts::Options options("eros stand", "Hold the standing posture and print one JSON object");
  options.add_options()("seconds", "Simulated time (s)", cxxopts::value<std::string>()->default_value("10"));
  add_model_options(options);
  add_physics_options(options, evaluator::StandSettings{}.world, evaluator::StandSettings{}.servos);
  cxxopts::ParseResult args;
  if (!parse_or_help(options, argc, argv, args)) return 0;

  evaluator::StandSettings settings;
  settings.seconds = number_option(args, "seconds");
  apply_physics_options(args, settings.world, settings.servos);
  if (const std::string why = evaluator::validate(settings); !why.empty()) throw UsageError(why);
  const robot_model::RobotModel model = load_model(args);

  const auto start = std::chrono::steady_clock::now();
  const evaluator::StandResult r = evaluator::run_stand(model, settings);
  const double wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  const Eigen::Vector3d& a = r.accelerometer_mean_mps2;
  const Eigen::Vector3d& p = r.final_torso_position_m;
  print_json_line({{"fell", r.fell},
                   {"fall_time_s", r.fall_time_s ? nlohmann::json(*r.fall_time_s) : nlohmann::json(nullptr)},
                   {"valid", r.valid},
                   {"reason", r.reason},
                   {"sim_seconds", r.sim_seconds},
                   {"torso_height_start_m", r.torso_height_start_m},
                   {"torso_height_min_m", r.torso_height_min_m},
                   {"torso_height_max_m", r.torso_height_max_m},
                   {"sole_force_sum_n", r.sole_force_sum_n},
                   {"left_sole_force_n", r.left_sole_force_n},
                   {"right_sole_force_n", r.right_sole_force_n},
                   {"weight_n", model.total_mass_kg() * settings.world.gravity_mps2},
                   {"max_tilt_rad", r.max_tilt_rad},
                   {"max_joint_error_rad", r.max_joint_error_rad},
                   {"accelerometer_mean_mps2", {a.x(), a.y(), a.z()}},
                   {"final_torso_position_m", {p.x(), p.y(), p.z()}},
                   {"physics_step_s", settings.world.time_step_s},
                   {"servo", robot_model::to_string(settings.servos.mode)},
                   {"wall_ms", wall_ms}});
  return r.valid ? 0 : 1;
}

}  // namespace eros::cli
