#pragma once
// The robot as loaded from a URDF: an immutable description (links, joints, shapes,
// limits, sole sensors) shared read-only by every thread and every episode.

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

namespace eros::robot_model {

/// A URDF that cannot be used: the message names the file and the problem.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Shape {
  enum class Kind { box, sphere };
  Kind kind = Kind::box;
  Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();  ///< in the link frame
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Zero();  ///< full edge lengths (box)
  double sphere_radius_m = 0;
};

struct Link {
  std::string name;
  double mass_kg = 0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();      ///< centre of mass in the link frame
  Eigen::Vector3d inertia_kgm2 = Eigen::Vector3d::Zero();  ///< principal moments about the COM, link axes
  std::vector<Shape> shapes;                             ///< collision shapes
};

struct Joint {
  std::string name;
  int parent_link = -1;  ///< index into RobotModel::links
  int child_link = -1;
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< child frame in the parent frame at angle 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();           ///< unit, in the child frame
  double lower_rad = 0, upper_rad = 0;
  double max_torque_nm = 0;      ///< URDF limit effort
  double max_speed_rad_s = 0;    ///< URDF limit velocity
  // From the paper (robot_model/joint_map.cpp); empty / nullopt when the joint is not in it.
  std::string paper_name;
  std::optional<int> table1_index;
};

/// One ground-reaction point sensor at a sole corner (docs/paper.md §2).
struct SoleSensor {
  std::string name;        ///< e.g. "left_front_left"
  std::string paper_name;  ///< "Sp_1" .. "Sp_8"
  int link = -1;           ///< the foot link
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  ///< in the foot's link frame
};

class RobotModel {
 public:
  const std::string& name() const { return name_; }
  const std::string& source() const { return source_; }
  /// Links in tree order: the root (torso) first, every parent before its children.
  const std::vector<Link>& links() const { return links_; }
  /// Joints in tree order; joint i moves links()[joints()[i].child_link].
  const std::vector<Joint>& joints() const { return joints_; }
  const std::vector<SoleSensor>& sole_sensors() const { return sole_sensors_; }

  double total_mass_kg() const;
  /// Top of the highest shape minus bottom of the lowest, all joints at 0 (m).
  double standing_height_m() const;
  /// Lowest and highest point of all collision shapes in the root frame (m), at these angles.
  struct VerticalExtent {
    double bottom_m, top_m;
  };
  VerticalExtent vertical_extent(const std::vector<double>& joint_angles_rad) const;
  /// Link frames in the root frame with every joint at the given angles (size = joints()).
  std::vector<Eigen::Isometry3d> link_poses(const std::vector<double>& joint_angles_rad) const;

  /// Index of the joint or link with that name; throws ModelError when there is none.
  int joint_index(const std::string& joint_name) const;
  int link_index(const std::string& link_name) const;

 private:
  friend RobotModel load_robot_model(const std::string& path);
  friend RobotModel parse_robot_model(const std::string& urdf_xml, const std::string& source);
  std::string name_, source_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  std::vector<SoleSensor> sole_sensors_;
};

/// Reads and checks a URDF file. Throws ModelError naming the file and the problem.
RobotModel load_robot_model(const std::string& path);
/// Same for URDF text; `source` names it in messages.
RobotModel parse_robot_model(const std::string& urdf_xml, const std::string& source);

/// Where the EROS URDF shipped with eros is looked for, relative to the running binary:
/// `<its folder>/share/eros/eros.urdf` (a build tree) and `<its folder>/../share/eros/eros.urdf`
/// (an install prefix: bin/eros beside share/eros). Nothing is fixed at build time, so a
/// moved build tree or an installed copy finds its own model.
std::vector<std::string> bundled_urdf_candidates();
/// The first of those that exists; empty when none does.
std::string default_urdf_path();

}  // namespace eros::robot_model
