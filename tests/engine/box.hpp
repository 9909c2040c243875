#pragma once
// A test body for the engine's tests.

#include <memory>

#include "engine/world.hpp"

namespace eros::test {

// A free 1 kg box (0.1 m cube) at (x, y, z), as a one-body multibody.
inline btMultiBody* add_box(eros::engine::World& world, double z, double x = 0, double y = 0) {
  const btScalar half = 0.05;
  const btScalar mass = 1.0;
  const btScalar inertia = mass * (2 * (2 * half) * (2 * half)) / 12;
  auto body = std::make_unique<btMultiBody>(0, mass, btVector3(inertia, inertia, inertia), false, false);
  body->setBasePos(btVector3(btScalar(x), btScalar(y), btScalar(z)));
  body->finalizeMultiDof();
  body->setLinearDamping(0);
  body->setAngularDamping(0);
  auto shape = std::make_unique<btBoxShape>(btVector3(half, half, half));
  shape->setMargin(0.001);
  auto collider = std::make_unique<btMultiBodyLinkCollider>(body.get(), -1);
  collider->setCollisionShape(world.own(std::move(shape)));
  btTransform t;
  t.setIdentity();
  t.setOrigin(body->getBasePos());
  collider->setWorldTransform(t);
  body->setBaseCollider(world.add_collider(std::move(collider), btBroadphaseProxy::DefaultFilter,
                                           btBroadphaseProxy::StaticFilter));
  return world.add_multibody(std::move(body));
}


}  // namespace eros::test
