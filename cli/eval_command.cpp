#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>

#include "cli/common.hpp"
#include "evaluator/episode.hpp"
#include "evaluator/events.hpp"
#include "evaluator/settings_json.hpp"
#include "robot_model/cpg_analysis.hpp"

namespace eros::cli {
namespace {

std::vector<double> parse_genome(const std::string& text) {
  std::vector<double> genes;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    char* end = nullptr;
    const double value = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size())
      throw UsageError("--genome: gene S" + std::to_string(genes.size() + 1) + " ('" + item + "') is not a number");
    genes.push_back(value);
  }
  return genes;
}

nlohmann::json vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json matrix_json(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(row);
  }
  return rows;
}

// The SLS network's weights (rnn/elman.hpp: V hidden × inputs, U hidden × hidden, W outputs × hidden).
nlohmann::json network_json(const rnn::ElmanNetwork& n) {
  return {{"seed", n.settings().seed},       {"V", matrix_json(n.V())},
          {"U", matrix_json(n.U())},         {"W", matrix_json(n.W())},
          {"hidden_bias", matrix_json(n.hidden_bias())}, {"output_bias", matrix_json(n.output_bias())}};
}

// Key points of the body for stick figures: a point given in a link's frame.
struct KeyPoint {
  std::string name;
  int link;
  Eigen::Vector3d offset_m;
};

std::vector<KeyPoint> key_points(const robot_model::RobotModel& model) {
  const int torso = model.link_index("torso");
  const double head_top_m = model.links()[torso].shapes.back().centre_m.z() +
                            model.links()[torso].shapes.back().box_size_m.z() / 2;
  std::vector<KeyPoint> points = {{"pelvis", torso, {0, 0, 0}}, {"head_top", torso, {0, 0, head_top_m}}};
  for (const std::string side : {"left", "right"}) {
    const auto& front = model.sole_sensors()[side == "left" ? 0 : 4].position_m;  // front-left corner
    const auto& rear = model.sole_sensors()[side == "left" ? 3 : 7].position_m;   // rear-left corner
    const int foot = model.link_index(side + "_foot"), forearm = model.link_index(side + "_forearm");
    points.push_back({side + "_hip", model.link_index(side + "_thigh"), {0, 0, 0}});
    points.push_back({side + "_knee", model.link_index(side + "_shin"), {0, 0, 0}});
    points.push_back({side + "_ankle", foot, {0, 0, 0}});
    points.push_back({side + "_toe", foot, {front.x(), 0, front.z()}});
    points.push_back({side + "_heel", foot, {rear.x(), 0, rear.z()}});
    points.push_back({side + "_shoulder", model.link_index(side + "_upper_arm"), {0, 0, 0}});
    points.push_back({side + "_elbow", forearm, {0, 0, 0}});
    points.push_back({side + "_hand", forearm, 2 * model.links()[forearm].com_m});
  }
  return points;
}

}  // namespace

int eval_command(int argc, char** argv) {
  cxxopts::Options options("eros eval", "Run one walking episode and print one JSON line");
  options.add_options()
      ("genome", "S1..S7, comma-separated (default: the project's default walking genome)", cxxopts::value<std::string>())
      ("seconds", "Episode length (s)", cxxopts::value<std::string>()->default_value("9"))
      ("sls", "Stability learning system: on or off (default off; docs/sls.md)", cxxopts::value<std::string>())
      ("trace", "Write one JSON line per control tick to FILE", cxxopts::value<std::string>())
      ("settings", "Episode settings to override: a JSON object, inline or @FILE (see docs/controller.md)",
       cxxopts::value<std::string>());
  add_model_options(options);
  add_physics_options(options, evaluator::EpisodeSettings{}.world);
  cxxopts::ParseResult args;
  if (!parse_or_help(options, argc, argv, args)) return 0;

  evaluator::EpisodeSettings settings;
  settings.seconds = number_option(args, "seconds");
  settings.world = world_settings(args);
  settings.servos = servo_settings(args);
  apply_settings_option(args, settings);
  // --sls is applied after --settings: the flag says what runs.
  if (args.count("sls")) settings.sls.enabled = on_off_option(args, "sls");
  if (const std::string why = evaluator::validate(settings); !why.empty()) throw UsageError(why);
  robot_model::Genome genome = evaluator::default_genome();
  if (args.count("genome")) {
    const std::vector<double> genes = parse_genome(string_option(args, "genome"));
    if (const std::string why = evaluator::validate_genome(genes, settings.genes); !why.empty())
      throw UsageError("--genome: " + why);
    std::copy(genes.begin(), genes.end(), genome.begin());
  }
  const robot_model::RobotModel model = load_model(args);

  std::ofstream trace_file;
  evaluator::TraceSink trace;
  const std::vector<KeyPoint> points = key_points(model);
  if (args.count("trace")) {
    const std::string path = string_option(args, "trace");
    trace_file.open(path);
    if (!trace_file) throw UsageError("--trace: cannot write '" + path + "'");
    nlohmann::json joints = nlohmann::json::array(), links = nlohmann::json::array();
    for (const auto& j : model.joints())
      joints.push_back({{"name", j.name}, {"table1_index", j.table1_index ? nlohmann::json(*j.table1_index) : nlohmann::json(nullptr)}});
    for (const auto& l : model.links()) links.push_back(l.name);
    nlohmann::json point_names = nlohmann::json::array();
    for (const KeyPoint& p : points) point_names.push_back(p.name);
    nlohmann::json header = {{"event", "trace_header"}, {"schema", 1}, {"joints", joints}, {"links", links},
                             {"key_points", point_names}, {"physics_step_s", settings.world.time_step_s},
                             {"sls_initial_weights", nullptr}};
    if (settings.sls.enabled) {  // the network the episode starts from: same settings, same seed
      const evaluator::StabilityLearner sls(settings.sls, settings.world.time_step_s);
      header["sls_initial_weights"] = network_json(sls.network());
    }
    trace_file << header.dump() << '\n';
    trace = [&](const evaluator::TickTrace& t) {
      nlohmann::json where = nlohmann::json::array();
      for (const KeyPoint& p : points) where.push_back(vec(t.robot.link_pose_world(p.link) * p.offset_m));
      nlohmann::json theta = nlohmann::json::array();
      for (int n = 1; n <= robot_model::kCpgJoints; ++n) theta.push_back(t.cpg.joint_signal(n));
      const auto& s = t.sensors;
      nlohmann::json sls = nullptr;
      if (t.sls) sls = {{"q", t.sls->gains()}, {"input", t.sls->normalised()}, {"error", t.sls->error()}};
      trace_file << nlohmann::json({{"t", t.time_s},
                                    {"torso_position_m", vec(s.torso_position_m)},
                                    {"torso_pitch_rad", s.torso_pitch_rad},
                                    {"torso_roll_rad", s.torso_roll_rad},
                                    {"torso_yaw_rad", s.torso_yaw_rad},
                                    {"angular_velocity_rad_s", vec(s.torso_angular_velocity_rad_s)},
                                    {"sole_force_n", s.sole_force_n},
                                    {"theta", theta},
                                    {"target_rad", t.targets_rad},
                                    {"angle_rad", s.joint_angle_rad},
                                    {"key_points_m", where},
                                    {"push_force_n", vec(t.push_force_n)},
                                    {"sls", sls}})
                        .dump()
                 << '\n';
    };
  }

  const auto start = std::chrono::steady_clock::now();
  const evaluator::EpisodeResult r = evaluator::run_episode(model, genome, settings, trace);
  const double wall_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  nlohmann::json out = evaluator::result_fields(r);
  // The CPG alone, without the body: does this genome make it oscillate?
  const robot_model::CpgOscillation cpg = robot_model::analyse_cpg(
      robot_model::MatsuokaNetwork::eros(settings.walking.oscillator), genome, 12.0, settings.world.time_step_s);
  out["cpg"] = {{"oscillates", cpg.oscillates},
                {"frequency_hz", cpg.frequency_hz},
                {"min_amplitude", cpg.min_amplitude}};
  out["wall_ms"] = wall_ms;
  print_json_line(out);
  return 0;
}

}  // namespace eros::cli
