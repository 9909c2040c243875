#pragma once
// Dense joint-space quantities of a Bullet multibody at its current pose: the mass matrix
// and the Jacobian rows of points and directions, in Bullet's velocity coordinates (base
// angular velocity and base centre-of-mass velocity in the world frame, then one speed
// per joint degree of freedom). Bullet itself never forms either; a solver that treats the
// joint servos implicitly needs both.

#include <vector>

#include <BulletDynamics/Featherstone/btMultiBody.h>

namespace eros::engine {

class Articulation {
 public:
  /// Reads the body's structure. Revolute, prismatic and fixed joints only (throws
  /// std::invalid_argument otherwise).
  explicit Articulation(const btMultiBody& body);

  int dofs() const { return dofs_; }  ///< 6 + the joints' degrees of freedom
  bool fixed_base() const { return fixed_base_; }
  /// The velocity index each index hangs from (−1: a root): the base's six in a chain, then
  /// each joint from its nearest moving ancestor. Always smaller than the index itself, so
  /// M factors along this tree without fill (engine/joint_space_solver.cpp).
  const std::vector<int>& dof_parents() const { return dof_parents_; }

  /// Reads the pose from the links' cached world transforms (Bullet's forwardKinematics
  /// must have run, as it has inside a world step before the constraint solver).
  void update();

  /// Adds the mass matrix M to `out` (dofs × dofs, row-major; both triangles). A fixed base's
  /// six rows and columns are the identity, uncoupled.
  void add_mass_matrix(double* out) const;

  /// Adds to `out` (dofs) the generalised force of everything but the constraints: the
  /// applied forces and torques that Bullet accumulates on the body (gravity among them) and
  /// the joint torques, less the velocity-product terms (centripetal, Coriolis and, when the
  /// body uses it, gyroscopic), so that M·u̇ = out + the constraints' generalised force.
  /// Reads the body's velocities and forces now; update() must have run. Bullet's own
  /// articulated-body pass computes the same motion; this costs a tenth of it.
  void add_free_forces(double* out) const;

  /// Writes into `row` (dofs) the Jacobian of `linear`·v(point) + `angular`·ω of body
  /// `link` (−1: the base), times `sign`, added to what is there: J·u is that velocity. A
  /// fixed base's columns stay zero.
  void add_jacobian_row(int link, const btVector3& point, const btVector3& linear, const btVector3& angular,
                        double sign, double* row) const;

 private:
  struct Joint {
    int parent;  ///< −1: the base
    int column;  ///< velocity index of its degree of freedom, −1 for a fixed joint
    bool prismatic;
  };
  struct Frame {
    btVector3 com;    ///< centre of mass, world (m)
    btVector3 axis;   ///< joint axis, world
    btVector3 pivot;  ///< a point on the joint axis, world (m)
    btMatrix3x3 inertia_world;
  };
  const btMultiBody& body_;
  int dofs_;
  bool fixed_base_;
  std::vector<int> dof_parents_;
  std::vector<Joint> joints_;
  std::vector<Frame> frames_;  ///< index 0: the base; link l at l + 1
  std::vector<double> mass_;   ///< same indexing
};

}  // namespace eros::engine
