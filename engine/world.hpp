#pragma once
// A headless Bullet multibody world: fixed time step, the ground (a flat plane, or a
// heightfield: engine/terrain.hpp), ownership of everything added to it, and contact-force
// queries. Nothing here knows about EROS.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <btBulletDynamicsCommon.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <BulletCollision/CollisionShapes/btHeightfieldTerrainShape.h>

#include "engine/bullet_build.hpp"
#include "engine/joint_space_solver.hpp"
#include "engine/sphere_ground.hpp"
#include "engine/terrain.hpp"
#include "engine/world_settings.hpp"

namespace eros::engine {

/// One contact point between a body and the ground.
struct GroundContact {
  btVector3 position_world;  ///< on the body's surface (m)
  double normal_force_n;     ///< solver impulse / time step (N)
};

class World {
 public:
  /// Throws std::invalid_argument when validate(settings) is not empty. `terrain`: the
  /// ground, kept alive by the world; nullptr: the flat plane z = 0.
  explicit World(const WorldSettings& settings, std::shared_ptr<const Heightfield> terrain = nullptr);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  const WorldSettings& settings() const { return settings_; }
  btMultiBodyDynamicsWorld& dynamics() { return *dynamics_; }
  const btMultiBodyDynamicsWorld& dynamics() const { return *dynamics_; }

  /// Takes exactly one fixed step of settings().time_step_s.
  void step();
  double time_s() const { return static_cast<double>(steps_) * settings_.time_step_s; }
  long long steps() const { return steps_; }

  // Ownership: the world keeps what is added to it alive until it is destroyed.
  btCollisionShape* own(std::unique_ptr<btCollisionShape> shape);
  /// Adds the body (its colliders must already be added with add_collider).
  btMultiBody* add_multibody(std::unique_ptr<btMultiBody> body);
  btMultiBodyLinkCollider* add_collider(std::unique_ptr<btMultiBodyLinkCollider> collider, int group, int mask);
  btMultiBodyConstraint* add_constraint(std::unique_ptr<btMultiBodyConstraint> constraint);

  const btCollisionObject& ground() const { return *ground_; }
  /// The ground's height under (x, y) (m): 0 on the plane.
  double ground_height_m(double x_m, double y_m) const;
  const Heightfield* terrain() const { return terrain_.get(); }

  /// The joint-space solver's counters; nullptr under the sequential-impulse solver.
  const JointSpaceSolverStats* joint_space_stats() const;

  /// Contact points of `body` with the ground after the last step (none before the first).
  std::vector<GroundContact> ground_contacts(const btCollisionObject& body) const;
  /// Appends instead of allocating: for use in the per-step loop.
  void append_ground_contacts(const btCollisionObject& body, std::vector<GroundContact>& out) const;

 private:
  WorldSettings settings_;
  std::shared_ptr<const Heightfield> terrain_;
  long long steps_ = 0;
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config_;
  std::unique_ptr<btCollisionDispatcher> dispatcher_;
  std::unique_ptr<SphereGroundCreateFunc> sphere_ground_, ground_sphere_;  ///< registered on the dispatcher
  std::unique_ptr<btBroadphaseInterface> broadphase_;
  std::unique_ptr<btMultiBodyConstraintSolver> solver_;
  JointSpaceSolver* joint_space_solver_ = nullptr;  ///< solver_ when it is one
  std::unique_ptr<btMultiBodyDynamicsWorld> dynamics_;
  std::unique_ptr<btCollisionShape> ground_shape_;
  std::unique_ptr<btCollisionObject> ground_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders_;
  std::vector<std::unique_ptr<btMultiBody>> bodies_;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> constraints_;
};

}  // namespace eros::engine
