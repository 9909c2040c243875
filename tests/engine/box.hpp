#pragma once
// A test body for the engine's tests.

#include <memory>

#include "engine/world.hpp"

namespace eros::test {

// A free one-body multibody of `shape` at `at`, its collider on the world's ground.
inline btMultiBody* add_free_body(eros::engine::World& world, std::unique_ptr<btCollisionShape> shape, double mass,
                                  const btVector3& inertia, const btVector3& at) {
  auto body = std::make_unique<btMultiBody>(0, static_cast<btScalar>(mass), inertia, false, false);
  body->setBasePos(at);
  body->finalizeMultiDof();
  body->setLinearDamping(0);
  body->setAngularDamping(0);
  auto collider = std::make_unique<btMultiBodyLinkCollider>(body.get(), -1);
  collider->setCollisionShape(world.own(std::move(shape)));
  btTransform t;
  t.setIdentity();
  t.setOrigin(at);
  collider->setWorldTransform(t);
  body->setBaseCollider(world.add_collider(std::move(collider), btBroadphaseProxy::DefaultFilter,
                                           btBroadphaseProxy::StaticFilter));
  return world.add_multibody(std::move(body));
}

// A free 1 kg box (0.1 m cube) at (x, y, z), as a one-body multibody.
inline btMultiBody* add_box(eros::engine::World& world, double z, double x = 0, double y = 0) {
  const btScalar half = 0.05;
  const btScalar mass = 1.0;
  const btScalar inertia = mass * (2 * (2 * half) * (2 * half)) / 12;
  auto shape = std::make_unique<btBoxShape>(btVector3(half, half, half));
  shape->setMargin(0.001);
  return add_free_body(world, std::move(shape), mass, btVector3(inertia, inertia, inertia),
                       btVector3(btScalar(x), btScalar(y), btScalar(z)));
}

}  // namespace eros::test
