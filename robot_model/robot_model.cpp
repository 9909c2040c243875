#include "robot_model/robot_model.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include "robot_model/joint_map.hpp"

namespace eros::robot_model {
namespace {

[[noreturn]] void fail(const std::string& source, const std::string& problem) {
  throw ModelError("robot model '" + source + "': " + problem);
}

// urdfdom reports most problems only on its console; check the XML first so that our
// message names the element at fault.
void precheck_xml(const std::string& xml, const std::string& source) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) {
    std::ostringstream why;
    why << "not well-formed XML: " << doc.ErrorDesc() << " (line " << doc.ErrorRow() << ", column "
        << doc.ErrorCol() << ")";
    fail(source, why.str());
  }
  const TiXmlElement* robot = doc.RootElement();
  if (robot == nullptr || std::string(robot->Value()) != "robot") fail(source, "the root element is not <robot>");
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const char* name = j->Attribute("name");
    const std::string joint = name ? name : "(unnamed)";
    const char* type = j->Attribute("type");
    if (type == nullptr || std::string(type) != "revolute")
      fail(source, "joint '" + joint + "' has type '" + (type ? type : "") + "'; only revolute joints are supported");
    const TiXmlElement* limit = j->FirstChildElement("limit");
    if (limit == nullptr) fail(source, "joint '" + joint + "' has no <limit> (lower, upper, effort, velocity)");
    for (const char* attribute : {"lower", "upper", "effort", "velocity"}) {
      double value = 0;
      if (limit->QueryDoubleAttribute(attribute, &value) != TIXML_SUCCESS || !std::isfinite(value))
        fail(source, "joint '" + joint + "': <limit> has no numeric '" + attribute + "'");
    }
  }
}

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  t.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return t;
}

bool is_identity_rotation(const urdf::Rotation& r) {
  return std::abs(std::abs(r.w) - 1.0) < 1e-9;
}

Link convert_link(const urdf::Link& in, const std::string& source) {
  Link out;
  out.name = in.name;
  if (!in.inertial) fail(source, "link '" + in.name + "' has no <inertial>");
  const urdf::Inertial& inertial = *in.inertial;
  if (!(inertial.mass > 0 && std::isfinite(inertial.mass)))
    fail(source, "link '" + in.name + "' has a non-positive mass");
  if (!is_identity_rotation(inertial.origin.rotation))
    fail(source, "link '" + in.name + "': a rotated <inertial> frame is not supported");
  const double off_diagonal = std::abs(inertial.ixy) + std::abs(inertial.ixz) + std::abs(inertial.iyz);
  if (off_diagonal > 1e-12) fail(source, "link '" + in.name + "': the inertia must be diagonal in the link axes");
  if (!(inertial.ixx > 0 && inertial.iyy > 0 && inertial.izz > 0))
    fail(source, "link '" + in.name + "': the principal moments of inertia must be positive");
  out.mass_kg = inertial.mass;
  out.com_m = Eigen::Vector3d(inertial.origin.position.x, inertial.origin.position.y, inertial.origin.position.z);
  out.inertia_kgm2 = Eigen::Vector3d(inertial.ixx, inertial.iyy, inertial.izz);
  for (const auto& collision : in.collision_array) {
    if (!collision || !collision->geometry) continue;
    if (!is_identity_rotation(collision->origin.rotation))
      fail(source, "link '" + in.name + "': rotated collision shapes are not supported");
    Shape shape;
    shape.centre_m = Eigen::Vector3d(collision->origin.position.x, collision->origin.position.y,
                                     collision->origin.position.z);
    if (collision->geometry->type == urdf::Geometry::BOX) {
      const auto& box = static_cast<const urdf::Box&>(*collision->geometry);
      shape.kind = Shape::Kind::box;
      shape.box_size_m = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
      if (!(shape.box_size_m.minCoeff() > 0)) fail(source, "link '" + in.name + "': a box has a non-positive size");
    } else if (collision->geometry->type == urdf::Geometry::SPHERE) {
      shape.kind = Shape::Kind::sphere;
      shape.sphere_radius_m = static_cast<const urdf::Sphere&>(*collision->geometry).radius;
      if (!(shape.sphere_radius_m > 0)) fail(source, "link '" + in.name + "': a sphere has a non-positive radius");
    } else {
      fail(source, "link '" + in.name + "': only box and sphere collision shapes are supported");
    }
    out.shapes.push_back(shape);
  }
  if (out.shapes.empty()) fail(source, "link '" + in.name + "' has no collision shape (every link needs one)");
  return out;
}

}  // namespace

RobotModel parse_robot_model(const std::string& urdf_xml, const std::string& source) {
  precheck_xml(urdf_xml, source);
  const urdf::ModelInterfaceSharedPtr parsed = urdf::parseURDF(urdf_xml);
  if (!parsed) fail(source, "urdfdom rejected the URDF (its own message is printed above)");

  RobotModel model;
  model.name_ = parsed->getName();
  model.source_ = source;
  // Depth-first from the root, children in joint-name order: parents before children.
  std::function<void(const urdf::Link&)> visit = [&](const urdf::Link& link) {
    const int link_index = static_cast<int>(model.links_.size());
    model.links_.push_back(convert_link(link, source));
    std::vector<urdf::JointSharedPtr> children = link.child_joints;
    std::sort(children.begin(), children.end(), [](const auto& a, const auto& b) { return a->name < b->name; });
    for (const auto& j : children) {
      Joint joint;
      joint.name = j->name;
      joint.parent_link = link_index;
      joint.origin = to_isometry(j->parent_to_joint_origin_transform);
      joint.axis = Eigen::Vector3d(j->axis.x, j->axis.y, j->axis.z);
      if (!(joint.axis.norm() > 1e-9)) fail(source, "joint '" + j->name + "' has a zero axis");
      joint.axis.normalize();
      joint.lower_rad = j->limits->lower;
      joint.upper_rad = j->limits->upper;
      joint.max_torque_nm = j->limits->effort;
      joint.max_speed_rad_s = j->limits->velocity;
      if (!(joint.lower_rad < joint.upper_rad))
        fail(source, "joint '" + j->name + "': limit lower must be below upper");
      if (!(joint.max_torque_nm > 0 && joint.max_speed_rad_s > 0))
        fail(source, "joint '" + j->name + "': limit effort and velocity must be positive");
      const int joint_index = static_cast<int>(model.joints_.size());
      model.joints_.push_back(joint);
      const urdf::LinkConstSharedPtr child = parsed->getLink(j->child_link_name);
      model.joints_[joint_index].child_link = static_cast<int>(model.links_.size());
      visit(*child);
    }
  };
  visit(*parsed->getRoot());

  for (Joint& joint : model.joints_) {
    for (const PaperJoint& paper : paper_joints()) {
      if (joint.name == paper.name) {
        joint.paper_name = paper.paper_name;
        joint.table1_index = paper.table1_index;
      }
    }
  }
  // Sole sensors at the four bottom corners of each foot's box.
  for (const PaperSoleSensor& paper : paper_sole_sensors()) {
    const auto it = std::find_if(model.links_.begin(), model.links_.end(),
                                 [&](const Link& l) { return l.name == paper.foot_link; });
    if (it == model.links_.end()) fail(source, std::string("no link '") + paper.foot_link + "' for the sole sensors");
    if (it->shapes.size() != 1 || it->shapes[0].kind != Shape::Kind::box)
      fail(source, std::string("link '") + paper.foot_link + "' must have exactly one box collision (the sole)");
    const Shape& sole = it->shapes[0];
    const Eigen::Vector3d half = sole.box_size_m / 2;
    SoleSensor sensor;
    sensor.name = paper.name;
    sensor.paper_name = paper.paper_name;
    sensor.link = static_cast<int>(it - model.links_.begin());
    sensor.position_m = sole.centre_m + Eigen::Vector3d(paper.front ? half.x() : -half.x(),
                                                        paper.left ? half.y() : -half.y(), -half.z());
    model.sole_sensors_.push_back(sensor);
  }
  return model;
}

RobotModel load_robot_model(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) fail(path, "is a directory, not a URDF file");
  std::ifstream file(path, std::ios::binary);
  if (!file) fail(path, "cannot open the file (missing or unreadable)");
  std::ostringstream text;
  text << file.rdbuf();
  if (text.str().empty()) fail(path, "the file is empty");
  return parse_robot_model(text.str(), path);
}

double RobotModel::total_mass_kg() const {
  double sum = 0;
  for (const Link& l : links_) sum += l.mass_kg;
  return sum;
}

std::vector<Eigen::Isometry3d> RobotModel::link_poses(const std::vector<double>& joint_angles_rad) const {
  if (joint_angles_rad.size() != joints_.size())
    throw std::invalid_argument("link_poses: expected " + std::to_string(joints_.size()) + " joint angles");
  std::vector<Eigen::Isometry3d> poses(links_.size(), Eigen::Isometry3d::Identity());
  for (std::size_t j = 0; j < joints_.size(); ++j) {  // tree order: the parent pose is ready
    const Joint& joint = joints_[j];
    poses[joint.child_link] = poses[joint.parent_link] * joint.origin *
                              Eigen::AngleAxisd(joint_angles_rad[j], joint.axis);
  }
  return poses;
}

RobotModel::VerticalExtent RobotModel::vertical_extent(const std::vector<double>& joint_angles_rad) const {
  const std::vector<Eigen::Isometry3d> poses = link_poses(joint_angles_rad);
  VerticalExtent extent{1e9, -1e9};
  auto include = [&](double z) {
    extent.bottom_m = std::min(extent.bottom_m, z);
    extent.top_m = std::max(extent.top_m, z);
  };
  for (std::size_t l = 0; l < links_.size(); ++l) {
    for (const Shape& shape : links_[l].shapes) {
      if (shape.kind == Shape::Kind::sphere) {
        const double z = (poses[l] * shape.centre_m).z();
        include(z - shape.sphere_radius_m);
        include(z + shape.sphere_radius_m);
        continue;
      }
      for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d sign((corner & 1) ? 1 : -1, (corner & 2) ? 1 : -1, (corner & 4) ? 1 : -1);
        include((poses[l] * (shape.centre_m + sign.cwiseProduct(shape.box_size_m / 2))).z());
      }
    }
  }
  return extent;
}

double RobotModel::standing_height_m() const {
  const VerticalExtent extent = vertical_extent(std::vector<double>(joints_.size(), 0.0));
  return extent.top_m - extent.bottom_m;
}

int RobotModel::joint_index(const std::string& joint_name) const {
  for (std::size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == joint_name) return static_cast<int>(i);
  throw ModelError("robot model '" + source_ + "': no joint named '" + joint_name + "'");
}

int RobotModel::link_index(const std::string& link_name) const {
  for (std::size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == link_name) return static_cast<int>(i);
  throw ModelError("robot model '" + source_ + "': no link named '" + link_name + "'");
}

std::vector<std::string> bundled_urdf_candidates() {
  std::error_code error;
  const std::filesystem::path binary = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return {};
  const std::filesystem::path folder = binary.parent_path();
  return {(folder / "share/eros/eros.urdf").string(),
          (folder.parent_path() / "share/eros/eros.urdf").string()};
}

std::string default_urdf_path() {
  for (const std::string& candidate : bundled_urdf_candidates()) {
    std::error_code error;
    if (std::filesystem::is_regular_file(candidate, error)) return candidate;
  }
  return {};
}

}  // namespace eros::robot_model
