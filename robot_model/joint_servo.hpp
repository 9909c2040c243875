#pragma once
// One joint's servo as one constraint row of Bullet's multibody solver, on the joint's own
// body only (Bullet's btMultiBodyJointMotor names the body on both sides of its row, with a
// zero Jacobian on the second, and so pays for both in set-up and in every iteration).
//
// Two laws, both with the servo's torque limit (impulse ±max_torque·h per step h):
//   velocity: the joint is driven to speed gain·(target − angle), clamped to the no-load
//             speed, as hard as the solver's iterations make it (the row is rigid);
//   pd:       an implicit PD law, τ = kp·(target − θ′) − kd·ω′ with θ′ = θ + h·ω′ the angle
//             at the end of the step: the row is soft (a constraint-force mixing term), so
//             its compliance is the servo's own, it is stable at any step, and a converged
//             solver gives the PD law exactly whatever the iteration count.

#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>

#include "engine/pd_servo.hpp"

namespace eros::robot_model {

class JointServo final : public btMultiBodyConstraint, public engine::PdServo {
 public:
  enum class Law { velocity, pd };

  /// `link` is the joint's child link (a revolute joint of one degree of freedom).
  JointServo(btMultiBody* body, int link, double max_torque_nm, double max_speed_rad_s);

  void set_velocity_law(double target_rad, double gain_per_s);
  void set_pd_law(double target_rad, double kp_nm_per_rad, double kd_nms_per_rad);

  // btMultiBodyConstraint
  void finalizeMultiDof() override;
  int getIslandIdA() const override;
  int getIslandIdB() const override { return getIslandIdA(); }  ///< one-sided: one island
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override;
  void debugDraw(btIDebugDraw*) override {}

  // engine::PdServo: the law for a solver that folds it into the mass matrix.
  bool pd_law(engine::PdServoLaw& out) const override;

 private:
  Law law_ = Law::velocity;
  double target_rad_ = 0;
  double gain_per_s_ = 0;
  double kp_nm_per_rad_ = 0, kd_nms_per_rad_ = 0;
  double max_torque_nm_, max_speed_rad_s_;
};

}  // namespace eros::robot_model
