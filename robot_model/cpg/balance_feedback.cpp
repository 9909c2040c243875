#include "robot_model/cpg/balance_feedback.hpp"

#include <algorithm>
#include <cmath>

#include "robot_model/cpg/matsuoka_network.hpp"

namespace eros::cpg {
namespace {
constexpr double kGravity_mps2 = 9.81;
constexpr double kMinLoad_n = 1.0;  // below this the feet carry nothing: no stance/swing split
constexpr double kContactN = 3.0;   // a foot carrying more is down (the gait metrics' rule)

bool finite_in(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

// The sole load of each foot (Sp_1..4 left, Sp_5..8 right), N.
std::array<double, 2> foot_loads_n(const robot_model::SensorReadings& sensors) {
  const auto& sole = sensors.sole_force_n;
  return {std::max(0.0, sole[0] + sole[1] + sole[2] + sole[3]), std::max(0.0, sole[4] + sole[5] + sole[6] + sole[7])};
}

// First-order low-pass; a time constant of 0 passes the input through.
double low_pass(double previous, double input, double filter_s, double tick_s) {
  const double alpha = filter_s > 0 ? tick_s / (filter_s + tick_s) : 1.0;
  return previous + alpha * (input - previous);
}
}  // namespace

bool BalanceFeedback::active() const {
  return hip_roll_per_roll_rate != 0 || ankle_roll_per_roll_rate != 0 || knee_per_pitch_rate != 0 ||
         ankle_pitch_per_pitch_rate != 0 || ankle_roll_per_torso_roll != 0 || shapes_stiffness() || entrains() ||
         times_steps() || hip_roll_per_capture_m != 0;
}

std::string validate(const BalanceFeedback& f) {
  for (const auto& [name, value] : {std::pair{"hip_roll_per_roll_rate", f.hip_roll_per_roll_rate},
                                    {"ankle_roll_per_roll_rate", f.ankle_roll_per_roll_rate},
                                    {"knee_per_pitch_rate", f.knee_per_pitch_rate},
                                    {"ankle_pitch_per_pitch_rate", f.ankle_pitch_per_pitch_rate},
                                    {"ankle_roll_per_torso_roll", f.ankle_roll_per_torso_roll},
                                    {"cpg_input_per_torso_roll", f.cpg_input_per_torso_roll},
                                    {"cpg_input_per_load_balance", f.cpg_input_per_load_balance},
                                    {"hip_roll_per_capture_m", f.hip_roll_per_capture_m}})
    if (!finite_in(value, -100, 100)) return std::string(name) + " must be in [-100, 100]";
  for (const auto& [name, value] : {std::pair{"ankle_roll_stiffness_stance", f.ankle_roll_stiffness_stance},
                                    {"ankle_roll_stiffness_swing", f.ankle_roll_stiffness_swing},
                                    {"ankle_pitch_stiffness", f.ankle_pitch_stiffness}})
    if (!finite_in(value, 0.01, 10)) return std::string(name) + " must be in [0.01, 10]";
  for (const auto& [name, value] : {std::pair{"rate_filter_s", f.rate_filter_s}, {"load_filter_s", f.load_filter_s}})
    if (!finite_in(value, 0, 10)) return std::string(name) + " must be in [0, 10] s";
  if (!finite_in(f.cpg_hold_without_contact, 0, 0.9)) return "cpg_hold_without_contact must be in [0, 0.9]";
  if (!finite_in(f.cpg_advance_on_contact, 0, 2)) return "cpg_advance_on_contact must be in [0, 2]";
  if (!finite_in(f.capture_height_m, 0.05, 2)) return "capture_height_m must be in [0.05, 2] m";
  if (!finite_in(f.capture_line_filter_s, 0.01, 100)) return "capture_line_filter_s must be in [0.01, 100] s";
  return {};
}

void add_balance_feedback(const BalanceFeedback& f, const BalanceJoints& joints, double ramp, double tick_s,
                          const robot_model::SensorReadings& sensors, const std::array<double, 2>& swing_share,
                          BalanceState& state, std::vector<double>& targets, std::vector<double>& stiffness) {
  const Eigen::Vector3d& gyro = sensors.torso_angular_velocity_rad_s;
  state.roll_rate_rad_s = low_pass(state.roll_rate_rad_s, gyro.x(), f.rate_filter_s, tick_s);
  state.pitch_rate_rad_s = low_pass(state.pitch_rate_rad_s, gyro.y(), f.rate_filter_s, tick_s);
  // Each foot's share of the sole load: 1 carries it all.
  const std::array<double, 2> load_n = foot_loads_n(sensors);
  const double total_n = load_n[0] + load_n[1];
  for (int side = 0; side < 2; ++side) {
    const double share = total_n > kMinLoad_n ? load_n[static_cast<std::size_t>(side)] / total_n : 1.0;
    state.stance_weight[side] = low_pass(state.stance_weight[side], share, f.load_filter_s, tick_s);
  }
  // The capture point's lateral deviation from the walking line, in the heading frame.
  const double yaw = sensors.torso_yaw_rad;
  const double lateral_m = -std::sin(yaw) * sensors.torso_position_m.x() + std::cos(yaw) * sensors.torso_position_m.y();
  const double lateral_mps = -std::sin(yaw) * sensors.torso_velocity_mps.x() + std::cos(yaw) * sensors.torso_velocity_mps.y();
  if (!state.started) state.line_y_m = lateral_m;
  state.started = true;
  state.line_y_m = low_pass(state.line_y_m, lateral_m, f.capture_line_filter_s, tick_s);
  const double omega0 = std::sqrt(kGravity_mps2 / f.capture_height_m);
  const double capture_dev_m = (lateral_m - state.line_y_m) + lateral_mps / omega0;

  const double roll = sensors.torso_roll_rad;
  for (int side = 0; side < 2; ++side) {
    targets[joints.hip_roll[side]] += ramp * (f.hip_roll_per_roll_rate * state.roll_rate_rad_s +
                                              f.hip_roll_per_capture_m * swing_share[side] * capture_dev_m);
    targets[joints.ankle_roll[side]] += ramp * (f.ankle_roll_per_roll_rate * state.roll_rate_rad_s +
                                                f.ankle_roll_per_torso_roll * roll);
    targets[joints.knee[side]] += ramp * f.knee_per_pitch_rate * state.pitch_rate_rad_s;
    targets[joints.ankle_pitch[side]] += ramp * f.ankle_pitch_per_pitch_rate * state.pitch_rate_rad_s;
  }
  if (!f.shapes_stiffness()) {
    stiffness.clear();
    return;
  }
  stiffness.assign(targets.size(), 1.0);
  for (int side = 0; side < 2; ++side) {
    const double w = std::clamp(state.stance_weight[side], 0.0, 1.0);
    // Blended in with the gait's ramp, so the robot stands up on the servos' own stiffness.
    const double roll_factor = w * f.ankle_roll_stiffness_stance + (1 - w) * f.ankle_roll_stiffness_swing;
    stiffness[joints.ankle_roll[side]] = 1 + ramp * (roll_factor - 1);
    stiffness[joints.ankle_pitch[side]] = 1 + ramp * (f.ankle_pitch_stiffness - 1);
  }
}

double cpg_time_rate(const BalanceFeedback& f, double ramp, const std::array<double, 2>& swing_share,
                     const robot_model::SensorReadings& sensors) {
  if (!f.times_steps()) return 1.0;
  const std::array<double, 2> load_n = foot_loads_n(sensors);
  double late = 0, early = 0;  // a stance leg still in the air; a swinging leg already down
  for (std::size_t side = 0; side < 2; ++side) {
    const bool down = load_n[side] > kContactN;
    if (swing_share[side] == 0 && !down) late = 1;
    if (swing_share[side] > 0 && down) early = std::max(early, swing_share[side]);
  }
  return 1 + ramp * (f.cpg_advance_on_contact * early - f.cpg_hold_without_contact * late);
}

void entrainment_inputs(const BalanceFeedback& f, const BalanceJoints& joints, double ramp,
                        const robot_model::SensorReadings& sensors, int neurons, Eigen::VectorXd& inputs) {
  inputs.setZero(neurons);
  const auto [left_n, right_n] = foot_loads_n(sensors);
  const double balance = left_n + right_n > kMinLoad_n ? (right_n - left_n) / (left_n + right_n) : 0.0;
  const double drive = ramp * (f.cpg_input_per_torso_roll * sensors.torso_roll_rad + f.cpg_input_per_load_balance * balance);
  // Into each hip roll's pair with opposite signs: the sensed sway speeds up one half of the
  // oscillation and holds back the other, as Taga's and Endo's walkers couple body and CPG.
  for (const int n : joints.hip_roll_table1) {
    if (extensor(n) >= neurons || flexor(n) >= neurons) continue;
    inputs[extensor(n)] += drive;
    inputs[flexor(n)] -= drive;
  }
}

}  // namespace eros::cpg
