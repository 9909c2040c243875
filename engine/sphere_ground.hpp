#pragma once
// Contacts of spheres (the soles' contact spheres) with the world's ground: the plane z = 0
// or a heightfield (engine/terrain.hpp). Bullet's general algorithms (a convex shape against
// a plane, against each triangle of a heightfield) cost more and, on a heightfield, give a
// sphere near a triangle edge a contact on each triangle it is near: nearly the same point
// twice, rows that the contact solver then sweeps hundreds of times without converging.
// Here a sphere gets one contact at each local minimum of its distance to the surface: one
// on a plane, a face, a ridge or a peak, two in a crease; the contact law is Bullet's (its
// manifold, breaking threshold, combined friction and warm-started impulses).

#include <memory>
#include <vector>

#include <btBulletCollisionCommon.h>
#include <BulletCollision/CollisionDispatch/btCollisionCreateFunc.h>

#include "engine/terrain.hpp"

namespace eros::engine {

/// One point of the ground nearest a sphere's centre, a local minimum of the distance.
struct SurfacePoint {
  btVector3 point;   ///< on the surface (m)
  btVector3 normal;  ///< unit, from the surface towards the centre
  double distance;   ///< from the centre to the point (m); the gap is this less the radius
};

/// Every local minimum of the distance from `centre` to the heightfield's surface (its two
/// triangles per cell, as Bullet splits them) closer than `reach`, nearest first. `out` is
/// cleared first.
void nearest_surface_points(const Heightfield& ground, const btVector3& centre, double reach,
                            std::vector<SurfacePoint>& out);

/// Makes the algorithm for a sphere against the ground; registered by the world for spheres
/// against its plane or heightfield (both orders).
class SphereGroundCreateFunc final : public btCollisionAlgorithmCreateFunc {
 public:
  /// `terrain`: the heightfield the ground object carries; nullptr for the plane.
  SphereGroundCreateFunc(const Heightfield* terrain, bool swapped);
  btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& info,
                                                 const btCollisionObjectWrapper* body0,
                                                 const btCollisionObjectWrapper* body1) override;
  /// Bytes of the algorithm, which comes from the dispatcher's pool of algorithms.
  static std::size_t algorithm_size();

 private:
  const Heightfield* terrain_;
};

}  // namespace eros::engine
