#include "cli/common.hpp"

namespace eros::cli {

int model_command(int argc, char** argv) {
  cxxopts::Options options("eros model", "Print the robot model as one JSON object");
  add_model_options(options);
  cxxopts::ParseResult args;
  if (!parse_or_help(options, argc, argv, args)) return 0;
  const robot_model::RobotModel model = load_model(args);

  nlohmann::json joints = nlohmann::json::array();
  for (const robot_model::Joint& j : model.joints()) {
    joints.push_back({{"name", j.name},
                      {"paper_name", j.paper_name},
                      {"table1_index", j.table1_index ? nlohmann::json(*j.table1_index) : nlohmann::json(nullptr)},
                      {"lower_rad", j.lower_rad},
                      {"upper_rad", j.upper_rad},
                      {"max_torque_nm", j.max_torque_nm},
                      {"max_speed_rad_s", j.max_speed_rad_s}});
  }
  nlohmann::json sensors = nlohmann::json::array();
  for (const robot_model::SoleSensor& s : model.sole_sensors()) {
    const Eigen::Vector3d& p = s.position_m;
    sensors.push_back({{"name", s.name},
                       {"paper_name", s.paper_name},
                       {"link", model.links()[s.link].name},
                       {"position_m", {p.x(), p.y(), p.z()}}});
  }
  print_json_line({{"name", model.name()},
                   {"urdf", model.source()},
                   {"mass_kg", model.total_mass_kg()},
                   {"height_m", model.standing_height_m()},
                   {"links", model.links().size()},
                   {"joints", joints},
                   {"sole_sensors", sensors}});
  return 0;
}

}  // namespace eros::cli
