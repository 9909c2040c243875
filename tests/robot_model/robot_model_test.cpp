#include "robot_model/robot_model.hpp"

#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>
#include "tests/test_support.hpp"

using eros::robot_model::load_robot_model;
using eros::robot_model::ModelError;
using eros::robot_model::parse_robot_model;
using eros::robot_model::RobotModel;
using eros::robot_model::Shape;

namespace {

const RobotModel& eros_model() {
  static const RobotModel model = load_robot_model(eros::test::urdf_path());
  return model;
}

std::string error_of(const std::string& xml) {
  try {
    parse_robot_model(xml, "inline.urdf");
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

// A small valid robot (a base and two box feet); tests break one piece at a time.
std::string tiny_urdf(const std::string& hinge_limit = R"(<limit lower="-1" upper="1" effort="2" velocity="5"/>)",
                      const std::string& foot = "left_foot") {
  const std::string body = R"(
    <inertial><origin xyz="0 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>)";
  return R"(<?xml version="1.0"?><robot name="tiny"><link name="base">)" + body + "</link><link name=\"" + foot +
         "\">" + body + R"(</link><link name="right_foot">)" + body +
         R"(</link><joint name="hinge" type="revolute"><parent link="base"/><child link=")" + foot +
         R"("/><origin xyz="0 0.1 -0.1"/><axis xyz="0 1 0"/>)" + hinge_limit +
         R"(</joint><joint name="other" type="revolute"><parent link="base"/><child link="right_foot"/>
         <origin xyz="0 -0.1 -0.1"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="2" velocity="5"/>
         </joint></robot>)";
}

}  // namespace

TEST_CASE("the EROS model has 18 revolute joints, 3.000 kg and 0.60 m") {
  const RobotModel& model = eros_model();
  CHECK(model.joints().size() == 18);
  CHECK(model.links().size() == 19);
  CHECK(model.total_mass_kg() == Approx(3.0).epsilon(0.01));
  CHECK(model.standing_height_m() == Approx(0.60).epsilon(0.02));
  CHECK(model.links()[0].name == "torso");
}

TEST_CASE("every joint limit is the one docs/paper.md §1 specifies") {
  using std::numbers::pi;
  const RobotModel& model = eros_model();
  auto limits = [&](const std::string& name) {
    const auto& j = model.joints()[model.joint_index(name)];
    return std::pair{j.lower_rad, j.upper_rad};
  };
  for (const std::string side : {"left_", "right_"}) {
    INFO(side);
    for (const std::string j : {"hip_pitch", "ankle_pitch", "hip_yaw", "shoulder_pitch", "shoulder_roll"}) {
      INFO(j);
      CHECK(limits(side + j).first == Approx(-pi / 2).margin(1e-6));
      CHECK(limits(side + j).second == Approx(pi / 2).margin(1e-6));
    }
    for (const std::string j : {"hip_roll", "ankle_roll"}) {
      INFO(j);
      CHECK(limits(side + j).first == Approx(-pi / 3).margin(1e-6));
      CHECK(limits(side + j).second == Approx(pi / 3).margin(1e-6));
    }
    CHECK(limits(side + "knee").first == Approx(-pi / 2).margin(1e-6));
    CHECK(limits(side + "knee").second == 0.0);
    CHECK(limits(side + "elbow").first == 0.0);
    CHECK(limits(side + "elbow").second == Approx(pi / 2).margin(1e-6));
  }
}

TEST_CASE("servo limits are those of the modelled Dynamixel servos at 12 V") {
  const RobotModel& model = eros_model();
  for (const auto& j : model.joints()) {
    INFO(j.name);
    const bool arm = j.name.find("shoulder") != std::string::npos || j.name.find("elbow") != std::string::npos;
    CHECK(j.max_torque_nm == Approx(arm ? 2.5 : 6.0));                                   // MX-28 : MX-64
    CHECK(j.max_speed_rad_s == Approx((arm ? 55.0 : 63.0) * 2 * std::numbers::pi / 60).epsilon(1e-4));  // rpm
  }
}

TEST_CASE("each link's inertia is that of its collision shapes") {
  for (const auto& link : eros_model().links()) {
    INFO(link.name);
    // Mass per shape is proportional to its volume only for uniform links, so rebuild the
    // inertia from equal-density shapes and compare: the generator uses per-shape masses
    // that are uniform within each link except the torso (trunk + head), checked apart.
    if (link.shapes.size() != 1) continue;
    const Shape& s = link.shapes[0];
    Eigen::Vector3d expected;
    if (s.kind == Shape::Kind::box) {
      const Eigen::Vector3d d2 = s.box_size_m.cwiseProduct(s.box_size_m);
      expected = link.mass_kg / 12 * Eigen::Vector3d(d2.y() + d2.z(), d2.x() + d2.z(), d2.x() + d2.y());
    } else {
      expected = Eigen::Vector3d::Constant(0.4 * link.mass_kg * s.sphere_radius_m * s.sphere_radius_m);
    }
    CHECK((s.centre_m - link.com_m).norm() < 1e-9);
    for (int k = 0; k < 3; ++k) CHECK(link.inertia_kgm2[k] == Approx(expected[k]).epsilon(1e-3));
  }
}

TEST_CASE("the torso's inertia is trunk plus head about their common centre of mass") {
  const auto& torso = eros_model().links()[0];
  REQUIRE(torso.shapes.size() == 2);
  const double trunk_kg = 1.00, head_kg = 0.14;  // the generator's split of the torso's 1.14 kg
  REQUIRE(torso.mass_kg == Approx(trunk_kg + head_kg));
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < 2; ++i) {
    const Shape& s = torso.shapes[i];
    const double m = i == 0 ? trunk_kg : head_kg;
    const Eigen::Vector3d d2 = s.box_size_m.cwiseProduct(s.box_size_m);
    const Eigen::Vector3d r = s.centre_m - torso.com_m;
    sum += m / 12 * Eigen::Vector3d(d2.y() + d2.z(), d2.x() + d2.z(), d2.x() + d2.y()) +
           m * Eigen::Vector3d(r.y() * r.y() + r.z() * r.z(), r.x() * r.x() + r.z() * r.z(), r.x() * r.x() + r.y() * r.y());
  }
  for (int k = 0; k < 3; ++k) CHECK(torso.inertia_kgm2[k] == Approx(sum[k]).epsilon(1e-3));
}

TEST_CASE("sole sensors sit at the four bottom corners of each sole, in the order of docs/paper.md §2") {
  const RobotModel& model = eros_model();
  REQUIRE(model.sole_sensors().size() == 8);
  const std::vector<Eigen::Isometry3d> poses = model.link_poses(std::vector<double>(18, 0.0));
  const char* expected_names[] = {"left_front_left",  "left_front_right",  "left_rear_right",  "left_rear_left",
                                  "right_front_left", "right_front_right", "right_rear_right", "right_rear_left"};
  double sole_z = 0;
  for (int i = 0; i < 8; ++i) {
    const auto& s = model.sole_sensors()[i];
    INFO(s.name);
    CHECK(s.name == expected_names[i]);
    CHECK(s.paper_name == "Sp_" + std::to_string(i + 1));
    CHECK(model.links()[s.link].name == (i < 4 ? "left_foot" : "right_foot"));
    const Eigen::Vector3d p = poses[s.link] * s.position_m;  // in the torso frame, standing straight
    const bool front = i % 4 < 2, left = i % 4 == 0 || i % 4 == 3;
    const Eigen::Vector3d centre = poses[s.link] * model.links()[s.link].shapes[0].centre_m;
    CHECK((p.x() > centre.x()) == front);
    CHECK((p.y() > centre.y()) == left);
    if (i == 0) sole_z = p.z();
    CHECK(p.z() == Approx(sole_z).margin(1e-12));  // all on the sole plane
  }
  CHECK(-sole_z == Approx(model.standing_height_m() - 0.285).margin(1e-9));  // torso frame above the soles
}

TEST_CASE("a missing URDF file is an error naming the file") {
  try {
    load_robot_model("/nonexistent/robot.urdf");
    FAIL("no error");
  } catch (const ModelError& e) {
    CHECK_THAT(e.what(), Catch::Contains("/nonexistent/robot.urdf") && Catch::Contains("cannot open"));
  }
}

TEST_CASE("malformed XML is an error with the line") {
  const std::string message = error_of("<robot name=\"x\">\n<link name=\"a\">\n</robot>");
  CHECK_THAT(message, Catch::Contains("inline.urdf") && Catch::Contains("not well-formed XML") &&
                          Catch::Contains("line"));
}

TEST_CASE("a joint without limits is an error naming the joint") {
  CHECK(error_of(tiny_urdf()).empty());
  CHECK_THAT(error_of(tiny_urdf("")), Catch::Contains("joint 'hinge'") && Catch::Contains("no <limit>"));
  CHECK_THAT(error_of(tiny_urdf(R"(<limit lower="-1" upper="1" velocity="5"/>)")),
             Catch::Contains("'effort'"));
}

TEST_CASE("other unusable URDFs are errors that say why") {
  CHECK_THAT(error_of("<notarobot/>"), Catch::Contains("root element"));
  CHECK_THAT(error_of(""), Catch::Contains("not well-formed"));
  std::string fixed = tiny_urdf();
  fixed.replace(fixed.find("revolute"), 8, "fixed");
  CHECK_THAT(error_of(fixed), Catch::Contains("only revolute"));
  std::string no_mass = tiny_urdf();
  no_mass.replace(no_mass.find("<mass value=\"1\"/>"), 17, "<mass value=\"0\"/>");
  CHECK_THAT(error_of(no_mass), Catch::Contains("non-positive mass"));
}

TEST_CASE("a URDF without feet cannot place the sole sensors") {
  CHECK_THAT(error_of(tiny_urdf(R"(<limit lower="-1" upper="1" effort="2" velocity="5"/>)", "hand")),
             Catch::Contains("no link 'left_foot'"));
}

TEST_CASE("a valid small URDF loads in tree order") {
  const RobotModel model = parse_robot_model(tiny_urdf(), "inline.urdf");
  REQUIRE(model.joints().size() == 2);
  CHECK(model.joints()[0].name == "hinge");
  CHECK(model.links()[model.joints()[0].child_link].name == "left_foot");
  CHECK(model.joints()[0].paper_name.empty());
  CHECK_FALSE(model.joints()[0].table1_index.has_value());
  CHECK(model.total_mass_kg() == Approx(3.0));
}
