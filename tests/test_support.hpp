#pragma once
// Shared by the tests: the EROS model, loaded once.

#include "robot_model/robot_model.hpp"

namespace eros::test {

inline const robot_model::RobotModel& eros_model() {
  static const robot_model::RobotModel model = robot_model::load_robot_model(robot_model::default_urdf_path());
  return model;
}

}  // namespace eros::test
