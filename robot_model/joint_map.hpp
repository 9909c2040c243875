#pragma once
// The paper's names for the EROS joints and their numbers in Table 1 (docs/paper.md §2).

#include <optional>
#include <string>
#include <vector>

namespace eros::robot_model {

struct PaperJoint {
  const char* name;           ///< URDF joint name
  const char* paper_name;     ///< the paper's name, with leg A = left
  std::optional<int> table1_index;  ///< n of Table 1, or none (hip-z, elbows)
};

/// All 18 EROS joints. Leg A is the left leg; joints 12/11 are the right arm, 13/14 the left.
const std::vector<PaperJoint>& paper_joints();

/// Sole sensors Sp_1..Sp_8: per sole front-left, front-right, rear-right, rear-left;
/// Sp_1..Sp_4 on the left foot (leg A), Sp_5..Sp_8 on the right foot (leg B).
struct PaperSoleSensor {
  const char* name;        ///< e.g. "left_front_left"
  const char* paper_name;  ///< "Sp_1"
  const char* foot_link;   ///< "left_foot"
  bool front;              ///< front (+x) or rear edge of the sole
  bool left;               ///< left (+y) or right edge of the sole
};
const std::vector<PaperSoleSensor>& paper_sole_sensors();

}  // namespace eros::robot_model
