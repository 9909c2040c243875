#include "engine/articulation.hpp"

#include <stdexcept>
#include <string>

namespace eros::engine {
namespace {

constexpr int kMaxChainColumns = 64;  // 6 base columns and the joints from a link to the base

}  // namespace

Articulation::Articulation(const btMultiBody& body) : body_(body), dofs_(6 + body.getNumDofs()) {
  const int links = body.getNumLinks();
  joints_.resize(links);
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
    int depth = 0;
    for (int a = l; a != -1; a = body.getLink(a).m_parent) ++depth;
    if (6 + depth > kMaxChainColumns) throw std::invalid_argument("articulation: the chain of links is too deep");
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
  // M = Σ_bodies m·Jvᵀ·Jv + Jωᵀ·I·Jω over the columns that move each body: its chain to the base.
  int columns[kMaxChainColumns];
  btVector3 jv[kMaxChainColumns], jw[kMaxChainColumns], inertia_jw[kMaxChainColumns];
  const btVector3 axes[3] = {btVector3(1, 0, 0), btVector3(0, 1, 0), btVector3(0, 0, 1)};
  const btVector3 zero(0, 0, 0);
  for (int b = 0; b < static_cast<int>(frames_.size()); ++b) {
    const Frame& frame = frames_[b];
    const btVector3 from_base = frame.com - frames_[0].com;
    int k = 0;
    for (int i = 0; i < 3; ++i) columns[k] = i, jw[k] = axes[i], jv[k] = axes[i].cross(from_base), ++k;
    for (int i = 0; i < 3; ++i) columns[k] = 3 + i, jw[k] = zero, jv[k] = axes[i], ++k;
    for (int l = b - 1; l != -1; l = joints_[l].parent) {
      if (joints_[l].column < 0) continue;
      const Frame& joint = frames_[l + 1];
      columns[k] = joints_[l].column;
      if (joints_[l].prismatic)
        jw[k] = zero, jv[k] = joint.axis;
      else
        jw[k] = joint.axis, jv[k] = joint.axis.cross(frame.com - joint.pivot);
      ++k;
    }
    for (int q = 0; q < k; ++q) inertia_jw[q] = frame.inertia_world * jw[q];
    const double mass = mass_[b];
    for (int p = 0; p < k; ++p)
      for (int q = 0; q <= p; ++q) {
        const double entry = mass * jv[p].dot(jv[q]) + jw[p].dot(inertia_jw[q]);
        out[columns[p] * dofs_ + columns[q]] += entry;
        if (q != p) out[columns[q] * dofs_ + columns[p]] += entry;
      }
  }
}

void Articulation::add_jacobian_row(int link, const btVector3& point, const btVector3& linear, const btVector3& angular,
                                    double sign, double* row) const {
  // v(point) = v_base + ω_base × (point − c_base) + Σ joints a·q̇ × (point − pivot), ω = ω_base + Σ a·q̇.
  const btVector3 base_angular = (point - frames_[0].com).cross(linear) + angular;
  for (int i = 0; i < 3; ++i) row[i] += sign * base_angular[i];
  for (int i = 0; i < 3; ++i) row[3 + i] += sign * linear[i];
  for (int l = link; l != -1; l = joints_[l].parent) {
    if (joints_[l].column < 0) continue;
    const Frame& joint = frames_[l + 1];
    const double value = joints_[l].prismatic ? joint.axis.dot(linear)
                                              : joint.axis.dot((point - joint.pivot).cross(linear) + angular);
    row[joints_[l].column] += sign * value;
  }
}

}  // namespace eros::engine
