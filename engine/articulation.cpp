#include "engine/articulation.hpp"

#include <stdexcept>
#include <string>

namespace eros::engine {
namespace {

constexpr int kMaxBodies = 128;  // the base and its links
constexpr int kMaxDofs = 6 + 128;

}  // namespace

Articulation::Articulation(const btMultiBody& body)
    : body_(body), dofs_(6 + body.getNumDofs()), fixed_base_(body.hasFixedBase()) {
  const int links = body.getNumLinks();
  if (links + 1 > kMaxBodies || dofs_ > kMaxDofs) throw std::invalid_argument("articulation: more than 127 links");
  joints_.resize(links);
  dof_parents_.assign(dofs_, -1);
  for (int d = 1; d < 6; ++d) dof_parents_[d] = fixed_base_ ? -1 : d - 1;
  for (int l = 0; l < links; ++l) {
    const btMultibodyLink& link = body.getLink(l);
    Joint& joint = joints_[l];
    joint.parent = link.m_parent;
    joint.prismatic = link.m_jointType == btMultibodyLink::ePrismatic;
    if (link.m_jointType == btMultibodyLink::eFixed)
      joint.column = -1;
    else if (link.m_jointType == btMultibodyLink::eRevolute || joint.prismatic)
      joint.column = 6 + link.m_dofOffset;
    else
      throw std::invalid_argument("articulation: link " + std::to_string(l) +
                                  " has a joint that is not revolute, prismatic or fixed");
    if (joint.column >= 0) {
      int ancestor = joint.parent;
      while (ancestor != -1 && joints_[ancestor].column < 0) ancestor = joints_[ancestor].parent;
      dof_parents_[joint.column] = ancestor != -1 ? joints_[ancestor].column : (fixed_base_ ? -1 : 5);
    }
  }
  frames_.resize(links + 1);
  mass_.resize(links + 1);
  mass_[0] = body.getBaseMass();
  for (int l = 0; l < links; ++l) mass_[l + 1] = body.getLinkMass(l);
}

void Articulation::update() {
  auto world_inertia = [](const btMatrix3x3& rotation, const btVector3& principal) {
    return rotation.scaled(principal) * rotation.transpose();  // R·diag(I)·Rᵀ
  };
  Frame& base = frames_[0];
  const btMatrix3x3 base_rotation(body_.getWorldToBaseRot().inverse());
  base.com = body_.getBasePos();
  base.inertia_world = world_inertia(base_rotation, body_.getBaseInertia());
  for (int l = 0; l < static_cast<int>(joints_.size()); ++l) {
    const btMultibodyLink& link = body_.getLink(l);
    const btTransform& pose = link.m_cachedWorldTransform;  // the link's centre-of-mass frame
    Frame& frame = frames_[l + 1];
    frame.com = pose.getOrigin();
    frame.inertia_world = world_inertia(pose.getBasis(), link.m_inertiaLocal);
    if (joints_[l].prismatic) {
      frame.axis = pose.getBasis() * link.getAxisBottom(0);
      frame.pivot = frame.com;
    } else {
      frame.axis = pose.getBasis() * link.getAxisTop(0);
      frame.pivot = frame.com - pose.getBasis() * link.m_dVector;  // m_dVector: joint to centre of mass
    }
  }
}

void Articulation::add_mass_matrix(double* out) const {
  // The composite-rigid-body algorithm with every spatial quantity about the world origin, so
  // that composites add without transforms: a body's spatial inertia there is
  //   [[Ī, [h]×], [−[h]×, m]],  Ī = I_c + m·(|c|²·1 − c·cᵀ),  h = m·c,
  // and M_ij = S_iᵀ·I_j·S_j for the motion axes S (angular, linear at the origin) of index i
  // and of its descendant j, I_j the composite inertia of everything j moves.
  struct Composite {
    btMatrix3x3 rotational;
    btVector3 first_moment;
    double mass;
  };
  const int bodies = static_cast<int>(frames_.size());
  Composite composite[kMaxBodies];
  for (int b = 0; b < bodies; ++b) {
    const btVector3& c = frames_[b].com;
    const double m = mass_[b];
    btMatrix3x3 parallel(c.dot(c), 0, 0, 0, c.dot(c), 0, 0, 0, c.dot(c));
    for (int r = 0; r < 3; ++r)
      for (int q = 0; q < 3; ++q) parallel[r][q] -= c[r] * c[q];
    composite[b] = {frames_[b].inertia_world + parallel * m, c * m, m};
  }
  for (int b = bodies - 1; b >= 1; --b) {  // children come after their parents
    const int parent = joints_[b - 1].parent + 1;
    composite[parent].rotational += composite[b].rotational;
    composite[parent].first_moment += composite[b].first_moment;
    composite[parent].mass += composite[b].mass;
  }
  // Motion axes of every velocity index, and the body whose subtree each one moves.
  btVector3 angular[kMaxDofs], linear[kMaxDofs];
  int moves[kMaxDofs];
  const btVector3 axes[3] = {btVector3(1, 0, 0), btVector3(0, 1, 0), btVector3(0, 0, 1)};
  const btVector3 zero(0, 0, 0);
  const btVector3& base_com = frames_[0].com;
  for (int i = 0; i < 3; ++i) {
    angular[i] = axes[i], linear[i] = base_com.cross(axes[i]), moves[i] = 0;  // v_O = v_c + c × ω
    angular[3 + i] = zero, linear[3 + i] = axes[i], moves[3 + i] = 0;
  }
  for (int l = 0; l < static_cast<int>(joints_.size()); ++l) {
    const int column = joints_[l].column;
    if (column < 0) continue;
    const Frame& frame = frames_[l + 1];
    moves[column] = l + 1;
    if (joints_[l].prismatic)
      angular[column] = zero, linear[column] = frame.axis;
    else
      angular[column] = frame.axis, linear[column] = frame.pivot.cross(frame.axis);
  }
  const int first = fixed_base_ ? 6 : 0;
  for (int j = first; j < dofs_; ++j) {
    const Composite& inertia = composite[moves[j]];
    const btVector3 force_angular = inertia.rotational * angular[j] + inertia.first_moment.cross(linear[j]);
    const btVector3 force_linear = linear[j] * inertia.mass - inertia.first_moment.cross(angular[j]);
    out[j * dofs_ + j] += angular[j].dot(force_angular) + linear[j].dot(force_linear);
    for (int i = dof_parents_[j]; i != -1; i = dof_parents_[i]) {
      const double entry = angular[i].dot(force_angular) + linear[i].dot(force_linear);
      out[j * dofs_ + i] += entry;
      out[i * dofs_ + j] += entry;
    }
  }
  if (fixed_base_)
    for (int i = 0; i < 6; ++i) out[i * dofs_ + i] += 1;
}

void Articulation::add_free_forces(double* out) const {
  // Newton–Euler with u̇ = 0, in the world frame: each body's angular and centre-of-mass
  // accelerations from the velocities alone, the wrench each body then needs, and each
  // velocity index's share of the wrenches of everything it moves (Jᵀ·wrench, from the
  // leaves in). The base's coordinates are its angular velocity and its centre of mass's
  // velocity, whose derivatives are the classical accelerations: zero here.
  const int bodies = static_cast<int>(frames_.size());
  btVector3 omega[kMaxBodies], velocity[kMaxBodies], alpha[kMaxBodies], acceleration[kMaxBodies];
  btVector3 force[kMaxBodies], moment[kMaxBodies];  ///< needed wrench; moment about the world origin
  const btVector3 zero(0, 0, 0);
  omega[0] = fixed_base_ ? zero : body_.getBaseOmega();
  velocity[0] = fixed_base_ ? zero : body_.getBaseVel();
  alpha[0] = acceleration[0] = zero;
  for (int b = 1; b < bodies; ++b) {
    const int l = b - 1, parent = joints_[l].parent + 1;
    const Frame& frame = frames_[b];
    const btVector3& w = omega[parent];
    const btVector3 rate = joints_[l].column >= 0 ? frame.axis * body_.getJointVel(l) : zero;
    if (joints_[l].column >= 0 && !joints_[l].prismatic) {
      // The pivot is a point of both bodies: the parent's velocity there, then the child's spin.
      const btVector3 to_pivot = frame.pivot - frames_[parent].com, to_com = frame.com - frame.pivot;
      const btVector3 pivot_velocity = velocity[parent] + w.cross(to_pivot);
      omega[b] = w + rate;
      velocity[b] = pivot_velocity + omega[b].cross(to_com);
      alpha[b] = alpha[parent] + w.cross(rate);  // the axis turns with the parent
      const btVector3 pivot_acceleration =
          acceleration[parent] + alpha[parent].cross(to_pivot) + w.cross(pivot_velocity - velocity[parent]);
      acceleration[b] = pivot_acceleration + alpha[b].cross(to_com) + omega[b].cross(velocity[b] - pivot_velocity);
    } else {
      // Prismatic (the slide `rate` along an axis carried by the parent) or fixed (no rate).
      const btVector3 to_com = frame.com - frames_[parent].com;
      omega[b] = w;
      velocity[b] = velocity[parent] + w.cross(to_com) + rate;
      alpha[b] = alpha[parent];
      acceleration[b] = acceleration[parent] + alpha[parent].cross(to_com) +
                        w.cross(velocity[b] - velocity[parent]) + w.cross(rate);
    }
  }
  const bool gyroscopic = body_.getUseGyroTerm();
  for (int b = 0; b < bodies; ++b) {
    const btVector3 applied_force = b == 0 ? body_.getBaseForce() : body_.getLinkForce(b - 1);
    const btVector3 applied_torque = b == 0 ? body_.getBaseTorque() : body_.getLinkTorque(b - 1);
    const btMatrix3x3& inertia = frames_[b].inertia_world;
    btVector3 torque = inertia * alpha[b] - applied_torque;  // about the centre of mass
    if (gyroscopic) torque += omega[b].cross(inertia * omega[b]);
    force[b] = acceleration[b] * mass_[b] - applied_force;
    moment[b] = torque + frames_[b].com.cross(force[b]);
  }
  for (int b = bodies - 1; b >= 1; --b) {  // children come after their parents
    const int l = b - 1, parent = joints_[l].parent + 1;
    if (const int column = joints_[l].column; column >= 0) {
      const Frame& frame = frames_[b];
      const double needed = joints_[l].prismatic ? frame.axis.dot(force[b])
                                                 : frame.axis.dot(moment[b] - frame.pivot.cross(force[b]));
      out[column] += body_.getJointTorque(l) - needed;
    }
    force[parent] += force[b];
    moment[parent] += moment[b];
  }
  if (!fixed_base_) {
    const btVector3 about_base = moment[0] - frames_[0].com.cross(force[0]);
    for (int i = 0; i < 3; ++i) out[i] -= about_base[i];
    for (int i = 0; i < 3; ++i) out[3 + i] -= force[0][i];
  }
}

void Articulation::add_jacobian_row(int link, const btVector3& point, const btVector3& linear, const btVector3& angular,
                                    double sign, double* row) const {
  // v(point) = v_base + ω_base × (point − c_base) + Σ joints a·q̇ × (point − pivot), ω = ω_base + Σ a·q̇.
  if (!fixed_base_) {
    const btVector3 base_angular = (point - frames_[0].com).cross(linear) + angular;
    for (int i = 0; i < 3; ++i) row[i] += sign * base_angular[i];
    for (int i = 0; i < 3; ++i) row[3 + i] += sign * linear[i];
  }
  for (int l = link; l != -1; l = joints_[l].parent) {
    if (joints_[l].column < 0) continue;
    const Frame& joint = frames_[l + 1];
    const double value = joints_[l].prismatic ? joint.axis.dot(linear)
                                              : joint.axis.dot((point - joint.pivot).cross(linear) + angular);
    row[joints_[l].column] += sign * value;
  }
}

}  // namespace eros::engine
