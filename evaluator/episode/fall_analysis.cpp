#include "evaluator/episode/fall_analysis.hpp"

#include <algorithm>
#include <cmath>

namespace eros::evaluator {
namespace {
constexpr double kStanceShare = 0.7;     // a foot carrying this share of the sole load is the stance foot
constexpr double kLoadedN = 3.0;         // below this in all, no foot is down (the gait metrics' 3 N)
constexpr double kRateSign_rad_s = 1.0;  // warning signs: a torso rate beyond this,
constexpr double kTiltSign_rad = 0.1;    //   a tilt beyond this, or no foot on the ground,
constexpr double kSignLead_s = 0.5;      //   looked for from this long before the onset
}  // namespace

FallRecorder::FallRecorder(double tick_s, double window_s)
    : ring_(static_cast<std::size_t>(std::max(2.0, std::ceil(window_s / tick_s)))) {}

void FallRecorder::record(double time_s, const robot_model::SensorReadings& s) {
  const auto& sole = s.sole_force_n;
  ring_[next_] = {time_s,
                  s.torso_roll_rad,
                  s.torso_pitch_rad,
                  s.torso_angular_velocity_rad_s.x(),
                  s.torso_angular_velocity_rad_s.y(),
                  std::max(0.0, sole[0] + sole[1] + sole[2] + sole[3]),
                  std::max(0.0, sole[4] + sole[5] + sole[6] + sole[7])};
  next_ = (next_ + 1) % ring_.size();
  count_ = std::min(count_ + 1, ring_.size());
}

const FallRecorder::Sample& FallRecorder::at(std::size_t back) const {
  return ring_[(next_ + ring_.size() - 1 - back) % ring_.size()];
}

namespace {
std::string stance_of(double left_n, double right_n) {
  const double total = left_n + right_n;
  if (total < kLoadedN) return "none";
  if (left_n >= kStanceShare * total) return "left";
  if (right_n >= kStanceShare * total) return "right";
  return "both";
}
}  // namespace

FallAnalysis FallRecorder::analyse() const {
  FallAnalysis out;
  if (count_ == 0) return out;
  const Sample& last = at(0);
  const bool sideways = std::abs(last.roll_rad) >= std::abs(last.pitch_rad);
  // Signed tilt toward the fall: roll > 0 leans to the robot's right, pitch > 0 forward.
  const double sign = sideways ? (last.roll_rad >= 0 ? 1 : -1) : (last.pitch_rad >= 0 ? 1 : -1);
  auto toward = [&](const Sample& s) { return sign * (sideways ? s.roll_rad : s.pitch_rad); };
  std::size_t onset = count_ - 1;
  for (std::size_t b = 0; b < count_; ++b)
    if (toward(at(b)) <= kOnsetTilt_rad) {
      onset = b;
      break;
    }
  const Sample& start = at(onset);
  out.onset_s = start.time_s;
  // The stance foot is the one that carried the body from the onset to the fall.
  double left_n = 0, right_n = 0;
  for (std::size_t b = 0; b <= onset; ++b) {
    left_n += at(b).left_n / static_cast<double>(onset + 1);
    right_n += at(b).right_n / static_cast<double>(onset + 1);
  }
  out.stance = stance_of(left_n, right_n);
  if (sideways) {
    out.side = sign > 0 ? "right" : "left";
    out.direction = out.stance == out.side ? "outward" : "inward";
  } else {
    out.direction = sign > 0 ? "forward" : "backward";
  }
  // How long the stance foot had carried the body alone at the onset: back to the last tick
  // it was not the stance foot (double support, the other foot, or none).
  out.single_support_s = -1;
  if (out.stance == "left" || out.stance == "right") {
    for (std::size_t b = onset; b < count_; ++b)
      if (stance_of(at(b).left_n, at(b).right_n) != out.stance) {
        out.single_support_s = start.time_s - at(b).time_s;
        break;
      }
  }
  // The first warning sign from half a second before the onset to the fall.
  struct Sign {
    const char* name;
    bool (*shows)(const Sample&);
  };
  static constexpr Sign kSigns[] = {
      {"roll_rate", [](const Sample& s) { return std::abs(s.roll_rate_rad_s) > kRateSign_rad_s; }},
      {"pitch_rate", [](const Sample& s) { return std::abs(s.pitch_rate_rad_s) > kRateSign_rad_s; }},
      {"roll", [](const Sample& s) { return std::abs(s.roll_rad) > kTiltSign_rad; }},
      {"pitch", [](const Sample& s) { return std::abs(s.pitch_rad) > kTiltSign_rad; }},
      {"no_foot_down", [](const Sample& s) { return s.left_n + s.right_n < kLoadedN; }},
  };
  const double window_start_s = start.time_s - kSignLead_s;
  for (std::size_t b = count_; b-- > 0;) {
    const Sample& s = at(b);
    if (s.time_s < window_start_s) continue;
    for (const Sign& kind : kSigns)
      if (kind.shows(s)) {
        out.first_sign = kind.name;
        out.first_sign_s = s.time_s;
        return out;
      }
  }
  return out;
}

}  // namespace eros::evaluator
