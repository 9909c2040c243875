#include "engine/articulation.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

namespace {

// A floating base with a branch of revolute, fixed and prismatic joints on odd axes, posed
// and moving: every column kind the articulation has.
std::unique_ptr<btMultiBody> make_chain(bool fixed_base) {
  auto body = std::make_unique<btMultiBody>(4, 1.3, btVector3(0.02, 0.03, 0.015), fixed_base, false);
  const btQuaternion tilt(btVector3(1, 2, 3).normalized(), 0.4);
  body->setupRevolute(0, 0.5, btVector3(0.004, 0.002, 0.003), -1, tilt, btVector3(0, 1, 0), btVector3(0.1, 0, -0.05),
                      btVector3(0, 0.02, -0.08), true);
  body->setupFixed(1, 0.2, btVector3(0.001, 0.001, 0.002), 0, btQuaternion(btVector3(0, 0, 1), 0.3),
                   btVector3(0, 0, -0.1), btVector3(0.01, 0, -0.03), true);
  body->setupRevolute(2, 0.4, btVector3(0.003, 0.004, 0.001), 1, btQuaternion::getIdentity(),
                      btVector3(1, 1, 0).normalized(), btVector3(0, 0.03, -0.05), btVector3(0, 0, -0.07), true);
  body->setupPrismatic(3, 0.3, btVector3(0.002, 0.002, 0.002), 0, btQuaternion(btVector3(1, 0, 0), -0.2),
                       btVector3(0, 0, 1), btVector3(-0.05, 0.04, 0.02), btVector3(0.01, 0.01, 0), true);
  body->finalizeMultiDof();
  body->setBasePos(btVector3(0.7, -0.2, 0.5));
  body->setWorldToBaseRot(btQuaternion(btVector3(0.3, -1, 0.5).normalized(), 0.9));
  body->setJointPos(0, 0.6);
  body->setJointPos(2, -0.9);
  body->setJointPos(3, 0.05);
  if (!fixed_base) {
    body->setBaseOmega(btVector3(0.2, -0.4, 0.1));
    body->setBaseVel(btVector3(0.3, 0.1, -0.2));
  }
  body->setJointVel(0, 1.1);
  body->setJointVel(2, -0.7);
  body->setJointVel(3, 0.2);
  btAlignedObjectArray<btQuaternion> q;
  btAlignedObjectArray<btVector3> v;
  body->forwardKinematics(q, v);
  return body;
}

// Bullet's own M⁻¹·f, by its articulated-body pass.
std::vector<double> bullet_inverse_mass_times(btMultiBody& body, const std::vector<double>& force) {
  btAlignedObjectArray<btScalar> r;
  btAlignedObjectArray<btVector3> v;
  btAlignedObjectArray<btMatrix3x3> m;
  body.computeAccelerationsArticulatedBodyAlgorithmMultiDof(0, r, v, m, false, false, false);  // caches the articulated inertias
  std::vector<double> out(force.size());
  body.calcAccelerationDeltasMultiDof(force.data(), out.data(), r, v);
  return out;
}

}  // namespace

TEST_CASE("articulation: the mass matrix inverts Bullet's articulated-body solve") {
  for (const bool fixed_base : {false, true}) {
    auto body = make_chain(fixed_base);
    eros::engine::Articulation articulation(*body);
    const int n = articulation.dofs();
    REQUIRE(n == 6 + 3);
    articulation.update();
    std::vector<double> mass(n * n, 0.0);
    articulation.add_mass_matrix(mass.data());
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) CHECK(mass[i * n + j] == Approx(mass[j * n + i]).margin(1e-14));
    const int first = fixed_base ? 6 : 0;  // Bullet leaves a fixed base's six out
    for (int column = first; column < n; ++column) {
      std::vector<double> unit(n, 0.0);
      unit[column] = 1;
      const std::vector<double> response = bullet_inverse_mass_times(*body, unit);
      for (int i = first; i < n; ++i) {
        double product = 0;
        for (int k = first; k < n; ++k) product += mass[i * n + k] * response[k];
        CHECK(product == Approx(i == column ? 1.0 : 0.0).margin(1e-9));
      }
    }
  }
}

TEST_CASE("articulation: Jacobian rows match Bullet's, and the kinetic energy agrees") {
  auto body = make_chain(false);
  eros::engine::Articulation articulation(*body);
  articulation.update();
  const int n = articulation.dofs();
  btAlignedObjectArray<btScalar> r;
  btAlignedObjectArray<btVector3> v;
  btAlignedObjectArray<btMatrix3x3> m;
  const btVector3 point(0.65, -0.1, 0.3), direction = btVector3(0.2, -0.5, 0.8).normalized(), zero(0, 0, 0);
  for (int link : {-1, 0, 1, 2, 3}) {
    std::vector<double> bullet(n), ours(n, 0.0);
    body->fillContactJacobianMultiDof(link, point, direction, bullet.data(), r, v, m);
    articulation.add_jacobian_row(link, point, direction, zero, 1, ours.data());
    for (int i = 0; i < n; ++i) CHECK(ours[i] == Approx(bullet[i]).margin(1e-12));
    std::fill(ours.begin(), ours.end(), 0.0);
    body->fillConstraintJacobianMultiDof(link, point, direction, zero, bullet.data(), r, v, m);
    articulation.add_jacobian_row(link, point, zero, direction, -2, ours.data());
    for (int i = 0; i < n; ++i) CHECK(ours[i] == Approx(-2 * bullet[i]).margin(1e-12));
  }
  // ½·uᵀ·M·u against the bodies' own ½·m·v² + ½·ωᵀ·I·ω, with v and ω from Bullet's Jacobians.
  std::vector<double> mass(n * n, 0.0);
  articulation.add_mass_matrix(mass.data());
  const btScalar* u = body->getVelocityVector();
  double energy = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) energy += 0.5 * u[i] * mass[i * n + j] * u[j];
  double expected = 0;
  for (int link = -1; link < body->getNumLinks(); ++link) {
    const btTransform pose = link < 0 ? body->getBaseWorldTransform() : body->getLink(link).m_cachedWorldTransform;
    const btVector3 principal = link < 0 ? body->getBaseInertia() : body->getLink(link).m_inertiaLocal;
    const double link_mass = link < 0 ? body->getBaseMass() : body->getLinkMass(link);
    btVector3 velocity, omega;
    for (int axis = 0; axis < 3; ++axis) {
      btVector3 unit(0, 0, 0);
      unit[axis] = 1;
      std::vector<double> jac(n);
      body->fillConstraintJacobianMultiDof(link, pose.getOrigin(), zero, unit, jac.data(), r, v, m);
      velocity[axis] = 0;
      for (int i = 0; i < n; ++i) velocity[axis] += jac[i] * u[i];
      body->fillConstraintJacobianMultiDof(link, pose.getOrigin(), unit, zero, jac.data(), r, v, m);
      omega[axis] = 0;
      for (int i = 0; i < n; ++i) omega[axis] += jac[i] * u[i];
    }
    const btVector3 local_omega = pose.getBasis().transpose() * omega;
    expected += 0.5 * link_mass * velocity.length2() + 0.5 * local_omega.dot(principal * local_omega);
  }
  CHECK(energy == Approx(expected).epsilon(1e-10));
  CHECK(energy > 0.01);  // the chain really moves
}

TEST_CASE("articulation: the velocity tree hangs each joint from its nearest moving ancestor") {
  auto body = make_chain(false);
  eros::engine::Articulation articulation(*body);
  const std::vector<int> expected = {-1, 0, 1, 2, 3, 4, /*link 0*/ 5, /*link 2, under fixed link 1*/ 6, /*link 3*/ 6};
  CHECK(articulation.dof_parents() == expected);
}

TEST_CASE("articulation: the free forces give Bullet's articulated-body accelerations") {
  // Gravity, a push on the base, a torque on a link and a joint torque, all while moving:
  // M·u̇ = the free forces, with u̇ from Bullet's own pass (velocity damping off, as the
  // joint-space solver requires).
  for (const bool fixed_base : {false, true}) {
    for (const bool gyroscopic : {true, false}) {
      auto body = make_chain(fixed_base);
      body->setLinearDamping(0);
      body->setAngularDamping(0);
      body->setUseGyroTerm(gyroscopic);
      const btVector3 g(0, 0, -9.81);
      body->addBaseForce(g * body->getBaseMass() + btVector3(0.4, -0.3, 0.2));
      body->addBaseTorque(btVector3(0.01, 0.02, -0.03));
      for (int l = 0; l < body->getNumLinks(); ++l) body->addLinkForce(l, g * body->getLinkMass(l));
      body->addLinkTorque(2, btVector3(-0.02, 0.01, 0.005));
      body->addJointTorque(0, 0.07);
      eros::engine::Articulation articulation(*body);
      const int n = articulation.dofs();
      articulation.update();
      std::vector<double> mass(n * n, 0.0), free(n, 0.0);
      articulation.add_mass_matrix(mass.data());
      articulation.add_free_forces(free.data());

      btAlignedObjectArray<btScalar> r;
      btAlignedObjectArray<btVector3> v;
      btAlignedObjectArray<btMatrix3x3> m;
      body->computeAccelerationsArticulatedBodyAlgorithmMultiDof(0, r, v, m, false, false, false);
      const double* acceleration = &r[body->getNumDofs()];  // Bullet's output: 6 base, then the joints
      const int first = fixed_base ? 6 : 0;
      double largest = 0;
      for (int i = first; i < n; ++i) {
        double product = 0;
        for (int k = first; k < n; ++k) product += mass[i * n + k] * acceleration[k];
        CHECK(free[i] == Approx(product).margin(1e-10));
        largest = std::max(largest, std::abs(product));
      }
      CHECK(largest > 0.1);  // the comparison is of real forces, not of zeros
      if (fixed_base)
        for (int i = 0; i < 6; ++i) CHECK(free[i] == 0);
    }
  }
}
