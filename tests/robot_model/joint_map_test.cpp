#include "robot_model/joint_map.hpp"

#include <set>

#include <catch2/catch.hpp>

#include "robot_model/robot_model.hpp"
#include "tests/test_support.hpp"

using namespace eros::robot_model;

TEST_CASE("Table 1 numbers 14 joints once each, as docs/paper.md §2 reads them") {
  std::set<int> seen;
  for (const PaperJoint& j : paper_joints())
    if (j.table1_index) CHECK(seen.insert(*j.table1_index).second);
  CHECK(seen.size() == 14);
  CHECK(*seen.begin() == 1);
  CHECK(*seen.rbegin() == 14);
}

TEST_CASE("Table 1 joint numbers against docs/paper.md §2, joint by joint") {
  // n: 1,3 hip-x of leg B, A; 2,4 knee B, A; 5,6 hip-y B, A; 7,8 ankle-x B, A; 9,10 ankle-y B, A;
  // 11,14 hand-y (right, left); 12,13 hand-x (right, left). Leg A = left.
  const std::pair<const char*, int> expected[] = {
      {"right_hip_pitch", 1},      {"right_knee", 2},           {"left_hip_pitch", 3},  {"left_knee", 4},
      {"right_hip_roll", 5},       {"left_hip_roll", 6},        {"right_ankle_pitch", 7}, {"left_ankle_pitch", 8},
      {"right_ankle_roll", 9},     {"left_ankle_roll", 10},     {"right_shoulder_roll", 11},
      {"right_shoulder_pitch", 12}, {"left_shoulder_pitch", 13}, {"left_shoulder_roll", 14}};
  const RobotModel model = load_robot_model(eros::test::urdf_path());
  for (const auto& [name, n] : expected) {
    INFO(name);
    const Joint& j = model.joints()[model.joint_index(name)];
    REQUIRE(j.table1_index.has_value());
    CHECK(*j.table1_index == n);
  }
  for (const char* name : {"left_hip_yaw", "right_hip_yaw", "left_elbow", "right_elbow"}) {
    INFO(name);
    CHECK_FALSE(model.joints()[model.joint_index(name)].table1_index.has_value());
  }
}

TEST_CASE("every EROS joint has a paper name and every paper joint is in the URDF") {
  const RobotModel model = load_robot_model(eros::test::urdf_path());
  for (const Joint& j : model.joints()) CHECK_FALSE(j.paper_name.empty());
  for (const PaperJoint& p : paper_joints()) CHECK_NOTHROW(model.joint_index(p.name));
}
