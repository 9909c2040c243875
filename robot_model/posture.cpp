#include "robot_model/posture.hpp"

#include <string>
#include <utility>

namespace eros::robot_model {

std::vector<double> standing_posture(const RobotModel& model) {
  static constexpr std::pair<const char*, double> kAngles[] = {
      {"left_hip_pitch", 0.25},      {"right_hip_pitch", 0.25},     {"left_knee", -0.5},
      {"right_knee", -0.5},          {"left_ankle_pitch", 0.25},    {"right_ankle_pitch", 0.25},
      {"left_shoulder_roll", 0.10},  {"right_shoulder_roll", -0.10}, {"left_elbow", 0.30},
      {"right_elbow", 0.30},
  };
  std::vector<double> angles(model.joints().size(), 0.0);
  for (std::size_t j = 0; j < angles.size(); ++j)
    for (const auto& [name, angle] : kAngles)
      if (model.joints()[j].name == name) angles[j] = angle;
  return angles;
}

}  // namespace eros::robot_model
