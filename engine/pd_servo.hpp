#pragma once
// What a joint servo constraint tells the joint-space solver (engine/joint_space_solver.hpp): the
// servo's PD law this step, which that solver folds into the mass matrix instead of solving
// it as a constraint row.

namespace eros::engine {

struct PdServoLaw {
  int link = -1;                 ///< the joint's child link (one degree of freedom)
  double target = 0;             ///< rad (m for a prismatic joint)
  double kp = 0;                 ///< N·m/rad: stiffness, > 0
  double kd = 0;                 ///< N·m·s/rad: damping, > 0
  double max_torque_nm = 0;      ///< |τ| limit
  double max_speed_rad_s = 0;    ///< the law's speed target is clamped to ±this
};

class PdServo {
 public:
  virtual ~PdServo() = default;
  /// False when the servo is not following a PD law (the joint-space solver cannot use it).
  virtual bool pd_law(PdServoLaw& out) const = 0;
};

}  // namespace eros::engine
