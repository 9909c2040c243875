#pragma once
// Named postures of the EROS body, as joint angles in RobotModel::joints() order.

#include <vector>

#include "robot_model/robot_model.hpp"

namespace eros::robot_model {

/// The standing posture: a slight crouch (hip 0.25, knee −0.5, ankle 0.25 rad, so the torso
/// stays upright and the soles flat) with the arms a little out and bent. Joints the model
/// lacks are skipped; joints the posture does not name stay at 0.
std::vector<double> standing_posture(const RobotModel& model);

}  // namespace eros::robot_model
