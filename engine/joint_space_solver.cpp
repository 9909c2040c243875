#include "engine/joint_space_solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include "engine/pd_servo.hpp"

namespace eros::engine {
namespace {

constexpr int kMaxActiveSetPasses = 8;

// In-place Cholesky factor of a symmetric positive-definite n × n row-major matrix: its lower
// triangle becomes L with A = L·Lᵀ. False when A is not positive definite.
bool cholesky(double* a, int n) {
  for (int j = 0; j < n; ++j) {
    double* row_j = a + j * n;
    double diagonal = row_j[j];
    for (int k = 0; k < j; ++k) diagonal -= row_j[k] * row_j[k];
    if (!(diagonal > 0)) return false;
    diagonal = std::sqrt(diagonal);
    row_j[j] = diagonal;
    for (int i = j + 1; i < n; ++i) {
      double* row_i = a + i * n;
      double sum = row_i[j];
      for (int k = 0; k < j; ++k) sum -= row_i[k] * row_j[k];
      row_i[j] = sum / diagonal;
    }
  }
  return true;
}

void solve_lower(const double* l, int n, double* x) {  // x ← L⁻¹·x
  for (int i = 0; i < n; ++i) {
    const double* row = l + i * n;
    double sum = x[i];
    for (int k = 0; k < i; ++k) sum -= row[k] * x[k];
    x[i] = sum / row[i];
  }
}

void solve_upper(const double* l, int n, double* x) {  // x ← L⁻ᵀ·x
  for (int i = n - 1; i >= 0; --i) {
    x[i] /= l[i * n + i];
    for (int k = 0; k < i; ++k) x[k] -= l[i * n + k] * x[i];
  }
}

double dot(const double* a, const double* b, int n) {
  double sum = 0;
  for (int i = 0; i < n; ++i) sum += a[i] * b[i];
  return sum;
}

btMultiBody* multibody_of(const btCollisionObject* object) {
  const btMultiBodyLinkCollider* collider = btMultiBodyLinkCollider::upcast(object);
  return collider ? collider->m_multiBody : nullptr;
}

void check_static(const btCollisionObject* object) {
  if (!multibody_of(object) && !object->isStaticOrKinematicObject())
    throw std::invalid_argument("joint-space solver: a contact with a moving rigid body (only static ground is supported)");
}

}  // namespace

JointSpaceSolver::JointSpaceSolver(int max_sweeps, double tolerance_ns)
    : max_sweeps_(max_sweeps), tolerance_ns_(tolerance_ns) {
  if (max_sweeps < 1) throw std::invalid_argument("joint-space solver: max_sweeps must be at least 1");
  if (!(tolerance_ns >= 0)) throw std::invalid_argument("joint-space solver: tolerance_ns must be >= 0");
}

Articulation& JointSpaceSolver::articulation_of(const btMultiBody& body) {
  for (auto& [key, articulation] : articulations_)
    if (key == &body) return articulation;
  articulations_.emplace_back(&body, Articulation(body));
  return articulations_.back().second;
}

void JointSpaceSolver::solveMultiBodyGroup(btCollisionObject**, int, btPersistentManifold** manifolds, int numManifolds,
                                           btTypedConstraint**, int numConstraints,
                                           btMultiBodyConstraint** multiBodyConstraints, int numMultiBodyConstraints,
                                           const btContactSolverInfo& info, btIDebugDraw*, btDispatcher*) {
  if (numConstraints > 0) throw std::invalid_argument("joint-space solver: rigid-body constraints are not supported");
  // The bodies of this group: every multibody named by a manifold or a servo.
  std::vector<btMultiBody*> bodies;
  auto note = [&](btMultiBody* body) {
    if (body && std::find(bodies.begin(), bodies.end(), body) == bodies.end()) bodies.push_back(body);
  };
  for (int m = 0; m < numManifolds; ++m) {
    btMultiBody* a = multibody_of(manifolds[m]->getBody0());
    btMultiBody* b = multibody_of(manifolds[m]->getBody1());
    if (a && b && a != b) throw std::invalid_argument("joint-space solver: a contact between two multibodies");
    check_static(manifolds[m]->getBody0());
    check_static(manifolds[m]->getBody1());
    note(a);
    note(b);
  }
  for (int c = 0; c < numMultiBodyConstraints; ++c) note(multiBodyConstraints[c]->getMultiBodyA());
  for (btMultiBody* body : bodies) solve_body(*body, manifolds, numManifolds, multiBodyConstraints, numMultiBodyConstraints, info);
}

void JointSpaceSolver::add_contact_rows(btMultiBody& body, btPersistentManifold& manifold, const btContactSolverInfo& info) {
  const btMultiBodyLinkCollider* a = btMultiBodyLinkCollider::upcast(manifold.getBody0());
  const btMultiBodyLinkCollider* b = btMultiBodyLinkCollider::upcast(manifold.getBody1());
  const bool on_a = a && a->m_multiBody == &body, on_b = b && b->m_multiBody == &body;
  if (!on_a && !on_b) return;
  const Articulation& articulation = articulation_of(body);
  const int dofs = articulation.dofs();
  const double h = info.m_timeStep;
  for (int p = 0; p < manifold.getNumContacts(); ++p) {
    btManifoldPoint& point = manifold.getContactPoint(p);
    if (point.getDistance() > manifold.getContactProcessingThreshold()) continue;
    const bool torsion = point.m_combinedSpinningFriction > 0;
    const int row = contacts_.empty() ? 0 : contacts_.back().row + (contacts_.back().torsion ? 4 : 3);
    const int rows = row + (torsion ? 4 : 3);
    if (static_cast<int>(target_.size()) < rows) target_.resize(rows);
    jacobian_.resize(static_cast<std::size_t>(rows) * dofs);
    std::fill(jacobian_.begin() + static_cast<std::ptrdiff_t>(row) * dofs, jacobian_.end(), 0.0);
    const btVector3 normal = point.m_normalWorldOnB;  // from B to A
    btVector3 tangent1, tangent2;
    btPlaneSpace1(normal, tangent1, tangent2);
    point.m_lateralFrictionDir1 = tangent1;
    point.m_lateralFrictionDir2 = tangent2;
    const btVector3 zero(0, 0, 0);
    auto fill = [&](int r, const btVector3& linear, const btVector3& angular) {
      double* out = jacobian_.data() + static_cast<std::ptrdiff_t>(r) * dofs;
      if (on_a) articulation.add_jacobian_row(a->m_link, point.getPositionWorldOnA(), linear, angular, 1, out);
      if (on_b) articulation.add_jacobian_row(b->m_link, point.getPositionWorldOnB(), linear, angular, -1, out);
    };
    fill(row, normal, zero);
    fill(row + 1, tangent1, zero);
    fill(row + 2, tangent2, zero);
    if (torsion) fill(row + 3, zero, normal);
    // Bullet's normal law: close a gap of distance d > 0 no faster than d/h; push out of a
    // penetration at erp2·|d|/h.
    const double distance = point.getDistance() + info.m_linearSlop;
    target_[row] = distance > 0 ? -distance / h : -distance * info.m_erp2 / h;
    target_[row + 1] = target_[row + 2] = 0;
    if (torsion) target_[row + 3] = 0;
    contacts_.push_back({&point, row, torsion, point.m_combinedFriction, point.m_combinedSpinningFriction});
  }
}

int JointSpaceSolver::gauss_seidel(int rows) {
  const double* A = delassus_.data();
  double* lambda = impulse_.data();
  int sweep = 0;
  while (sweep < max_sweeps_) {
    ++sweep;
    double largest_change = 0;
    auto relax = [&](int i) {  // one unconstrained Gauss–Seidel update of row i; returns the old value
      const double old = lambda[i];
      const double diagonal = A[i * rows + i];
      if (diagonal > 1e-300) lambda[i] = old - (dot(A + i * rows, lambda, rows) + bias_[i] - target_[i]) / diagonal;
      return old;
    };
    for (const Contact& contact : contacts_) {
      const int n = contact.row;
      const double old_normal = relax(n);
      lambda[n] = std::max(0.0, lambda[n]);
      const double old1 = relax(n + 1), old2 = relax(n + 2);
      const double limit = contact.friction * lambda[n];  // Coulomb cone
      const double length_squared = lambda[n + 1] * lambda[n + 1] + lambda[n + 2] * lambda[n + 2];
      if (length_squared > limit * limit) {
        const double scale = limit / std::sqrt(length_squared);
        lambda[n + 1] *= scale;
        lambda[n + 2] *= scale;
      }
      largest_change = std::max({largest_change, std::abs(lambda[n] - old_normal), std::abs(lambda[n + 1] - old1),
                                 std::abs(lambda[n + 2] - old2)});
      if (contact.torsion) {
        const double old_twist = relax(n + 3);
        const double twist_limit = contact.spinning_friction * lambda[n];
        lambda[n + 3] = std::clamp(lambda[n + 3], -twist_limit, twist_limit);
        largest_change = std::max(largest_change, std::abs(lambda[n + 3] - old_twist));
      }
    }
    if (largest_change <= tolerance_ns_) return sweep;
  }
  ++stats_.unconverged;
  return sweep;
}

void JointSpaceSolver::solve_body(btMultiBody& body, btPersistentManifold** manifolds, int numManifolds,
                                  btMultiBodyConstraint** constraints, int numConstraints, const btContactSolverInfo& info) {
  Articulation& articulation = articulation_of(body);
  articulation.update();
  const int dofs = articulation.dofs();
  const double h = info.m_timeStep;
  const std::size_t square = static_cast<std::size_t>(dofs) * dofs;
  mass_.assign(square, 0.0);
  articulation.add_mass_matrix(mass_.data());
  free_velocity_.assign(body.getVelocityVector(), body.getVelocityVector() + dofs);
  momentum_.resize(dofs);
  for (int i = 0; i < dofs; ++i) momentum_[i] = dot(mass_.data() + i * dofs, free_velocity_.data(), dofs);

  servos_.clear();
  for (int c = 0; c < numConstraints; ++c) {
    if (constraints[c]->getMultiBodyA() != &body) continue;
    const auto* servo = dynamic_cast<const PdServo*>(constraints[c]);
    PdServoLaw law;
    if (!servo || !servo->pd_law(law))
      throw std::invalid_argument("joint-space solver: a multibody constraint that is not a PD servo");
    const double resistance = law.kp * h + law.kd;
    const double angle = body.getJointPosMultiDof(law.link)[0];
    // The implicit PD law p = h·kp·(target − θ) − h·(kp·h + kd)·ω′ (engine/pd_servo.hpp), with
    // its speed target clamped to the servo's no-load speed.
    const double target_speed = std::clamp(law.kp * (law.target - angle) / resistance, -law.max_speed_rad_s, law.max_speed_rad_s);
    servos_.push_back({6 + body.getLink(law.link).m_dofOffset, h * resistance, target_speed, law.max_torque_nm * h, 0});
  }

  contacts_.clear();
  jacobian_.clear();
  for (int m = 0; m < numManifolds; ++m) add_contact_rows(body, *manifolds[m], info);
  const int rows = contacts_.empty() ? 0 : contacts_.back().row + (contacts_.back().torsion ? 4 : 3);
  reduced_.resize(static_cast<std::size_t>(rows) * dofs);
  delassus_.resize(static_cast<std::size_t>(rows) * rows);
  bias_.resize(rows);
  impulse_.resize(rows);
  velocity_.resize(dofs);
  scratch_.resize(dofs);
  // Warm start from the last step's impulses (torsion from zero: a manifold point keeps none).
  for (const Contact& contact : contacts_) {
    impulse_[contact.row] = contact.point->m_appliedImpulse;
    impulse_[contact.row + 1] = contact.point->m_appliedImpulseLateral1;
    impulse_[contact.row + 2] = contact.point->m_appliedImpulseLateral2;
    if (contact.torsion) impulse_[contact.row + 3] = 0;
  }

  for (int pass = 0; pass < kMaxActiveSetPasses; ++pass) {
    ++stats_.active_set_passes;
    // (M + K)·u′ = M·u_free + servo impulses + Jᵀ·λ, K = h·(kp·h + kd) on each free servo.
    factor_ = mass_;
    velocity_ = momentum_;
    for (const Servo& servo : servos_) {
      if (servo.saturated == 0) {
        factor_[servo.column * dofs + servo.column] += servo.stiffness;
        velocity_[servo.column] += servo.stiffness * servo.target_speed;
      } else {
        velocity_[servo.column] += servo.saturated * servo.max_impulse;
      }
    }
    if (!cholesky(factor_.data(), dofs))
      throw std::runtime_error("joint-space solver: the mass matrix is not positive definite");
    solve_lower(factor_.data(), dofs, velocity_.data());
    solve_upper(factor_.data(), dofs, velocity_.data());  // the velocity without contact impulses
    if (rows > 0) {
      // With Y = L⁻¹·Jᵀ the contacts' Delassus matrix is Yᵀ·Y and an impulse λ moves u by L⁻ᵀ·Y·λ.
      for (int r = 0; r < rows; ++r) {
        double* y = reduced_.data() + static_cast<std::ptrdiff_t>(r) * dofs;
        std::copy_n(jacobian_.data() + static_cast<std::ptrdiff_t>(r) * dofs, dofs, y);
        solve_lower(factor_.data(), dofs, y);
        bias_[r] = dot(jacobian_.data() + static_cast<std::ptrdiff_t>(r) * dofs, velocity_.data(), dofs);
      }
      for (int r = 0; r < rows; ++r)
        for (int c = 0; c <= r; ++c)
          delassus_[r * rows + c] = delassus_[c * rows + r] =
              dot(reduced_.data() + static_cast<std::ptrdiff_t>(r) * dofs, reduced_.data() + static_cast<std::ptrdiff_t>(c) * dofs, dofs);
      stats_.sweeps += gauss_seidel(rows);
      std::fill(scratch_.begin(), scratch_.end(), 0.0);
      for (int r = 0; r < rows; ++r) {
        const double* y = reduced_.data() + static_cast<std::ptrdiff_t>(r) * dofs;
        for (int d = 0; d < dofs; ++d) scratch_[d] += impulse_[r] * y[d];
      }
      solve_upper(factor_.data(), dofs, scratch_.data());
      for (int d = 0; d < dofs; ++d) velocity_[d] += scratch_[d];
    }
    bool changed = false;
    for (Servo& servo : servos_) {
      const double demand = servo.stiffness * (servo.target_speed - velocity_[servo.column]);
      if (servo.saturated == 0 && std::abs(demand) > servo.max_impulse) {
        servo.saturated = demand > 0 ? 1 : -1;
        changed = true;
      } else if (servo.saturated != 0 && demand * servo.saturated < servo.max_impulse) {
        servo.saturated = 0;
        changed = true;
      }
    }
    if (!changed) break;
  }
  ++stats_.solves;

  for (const Contact& contact : contacts_) {
    contact.point->m_appliedImpulse = impulse_[contact.row];
    contact.point->m_appliedImpulseLateral1 = impulse_[contact.row + 1];
    contact.point->m_appliedImpulseLateral2 = impulse_[contact.row + 2];
  }
  for (int d = 0; d < dofs; ++d) velocity_[d] -= free_velocity_[d];
  body.applyDeltaVeeMultiDof(velocity_.data(), 1);
}

}  // namespace eros::engine
