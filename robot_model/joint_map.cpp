#include "robot_model/joint_map.hpp"

namespace eros::robot_model {

const std::vector<PaperJoint>& paper_joints() {
  static const std::vector<PaperJoint> table = {
      {"left_hip_yaw", "hip-z (leg A)", std::nullopt},
      {"left_hip_roll", "hip-y (leg A)", 6},
      {"left_hip_pitch", "hip-x (leg A)", 3},
      {"left_knee", "knee (leg A)", 4},
      {"left_ankle_pitch", "ankle-x (leg A)", 8},
      {"left_ankle_roll", "ankle-y (leg A)", 10},
      {"right_hip_yaw", "hip-z (leg B)", std::nullopt},
      {"right_hip_roll", "hip-y (leg B)", 5},
      {"right_hip_pitch", "hip-x (leg B)", 1},
      {"right_knee", "knee (leg B)", 2},
      {"right_ankle_pitch", "ankle-x (leg B)", 7},
      {"right_ankle_roll", "ankle-y (leg B)", 9},
      {"left_shoulder_pitch", "hand-x (left arm)", 13},
      {"left_shoulder_roll", "hand-y (left arm)", 14},
      {"left_elbow", "elbow (left arm)", std::nullopt},
      {"right_shoulder_pitch", "hand-x (right arm)", 12},
      {"right_shoulder_roll", "hand-y (right arm)", 11},
      {"right_elbow", "elbow (right arm)", std::nullopt},
  };
  return table;
}

const std::vector<PaperSoleSensor>& paper_sole_sensors() {
  static const std::vector<PaperSoleSensor> table = {
      {"left_front_left", "Sp_1", "left_foot", true, true},
      {"left_front_right", "Sp_2", "left_foot", true, false},
      {"left_rear_right", "Sp_3", "left_foot", false, false},
      {"left_rear_left", "Sp_4", "left_foot", false, true},
      {"right_front_left", "Sp_5", "right_foot", true, true},
      {"right_front_right", "Sp_6", "right_foot", true, false},
      {"right_rear_right", "Sp_7", "right_foot", false, false},
      {"right_rear_left", "Sp_8", "right_foot", false, true},
  };
  return table;
}

}  // namespace eros::robot_model
