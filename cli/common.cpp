#include "cli/common.hpp"

#include <cmath>
#include <iostream>

namespace eros::cli {

bool parse_or_help(cxxopts::Options& options, int argc, char** argv, cxxopts::ParseResult& out) {
  options.add_options()("h,help", "Print this help");
  try {
    out = options.parse(argc, argv);
  } catch (const cxxopts::exceptions::exception& e) {
    throw UsageError(e.what());
  }
  if (out.count("help")) {
    std::cout << options.help() << std::flush;
    return false;
  }
  if (!out.unmatched().empty()) throw UsageError("unexpected argument '" + out.unmatched().front() + "'");
  return true;
}

void add_model_options(cxxopts::Options& options) {
  options.add_options("Model")("urdf", "Robot description (URDF)",
                               cxxopts::value<std::string>()->default_value(robot_model::default_urdf_path()));
}

void add_physics_options(cxxopts::Options& options) {
  const engine::WorldSettings world;
  options.add_options("Physics")
      ("physics-step", "Physics time step (s)", cxxopts::value<double>()->default_value(std::to_string(world.time_step_s)))
      ("solver-iterations", "Constraint solver iterations per step",
       cxxopts::value<int>()->default_value(std::to_string(world.solver_iterations)))
      ("friction", "Ground friction coefficient (contact friction = this x 1.0 of the soles)",
       cxxopts::value<double>()->default_value(std::to_string(world.ground_friction)))
      ("servo", "Joint servos: motor (Bullet joint motors) or pd (explicit PD torques)",
       cxxopts::value<std::string>()->default_value("motor"));
}

namespace {
template <typename T>
T get(const cxxopts::ParseResult& args, const std::string& name) {
  try {
    return args[name].as<T>();
  } catch (const cxxopts::exceptions::exception& e) {
    throw UsageError("--" + name + ": " + e.what());
  }
}
}  // namespace

robot_model::RobotModel load_model(const cxxopts::ParseResult& args) {
  return robot_model::load_robot_model(get<std::string>(args, "urdf"));
}

engine::WorldSettings world_settings(const cxxopts::ParseResult& args) {
  engine::WorldSettings world;
  world.time_step_s = get<double>(args, "physics-step");
  world.solver_iterations = get<int>(args, "solver-iterations");
  world.ground_friction = get<double>(args, "friction");
  if (const std::string why = engine::validate(world); !why.empty()) throw UsageError(why);
  return world;
}

robot_model::ServoSettings servo_settings(const cxxopts::ParseResult& args) {
  robot_model::ServoSettings servos;
  const std::string mode = get<std::string>(args, "servo");
  if (mode == "motor")
    servos.mode = robot_model::ServoSettings::Mode::motor;
  else if (mode == "pd")
    servos.mode = robot_model::ServoSettings::Mode::pd;
  else
    throw UsageError("--servo must be 'motor' or 'pd', got '" + mode + "'");
  return servos;
}

void print_json_line(const nlohmann::json& value) { std::cout << value.dump() << '\n' << std::flush; }

}  // namespace eros::cli
