#include "engine/sphere_ground.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <BulletCollision/CollisionDispatch/btActivatingCollisionAlgorithm.h>

namespace eros::engine {
namespace {

// The point of triangle (a, b, c) nearest p, by the triangle's Voronoi regions (Ericson,
// "Real-Time Collision Detection", §5.1.5).
btVector3 nearest_on_triangle(const btVector3& p, const btVector3& a, const btVector3& b, const btVector3& c) {
  const btVector3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const btVector3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const btVector3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denominator = 1 / (va + vb + vc);
  return a + ab * (vb * denominator) + ac * (vc * denominator);
}

struct Triangle {
  btVector3 corner[3];
};

struct Candidate {
  btVector3 point;
  double distance;
  Triangle triangle;
};

// A distance below this (m) is the same point: rounding, not geometry.
constexpr double kSamePoint_m = 1e-9;

bool on_triangle(const btVector3& p, const Triangle& t) {
  return (nearest_on_triangle(p, t.corner[0], t.corner[1], t.corner[2]) - p).length() < kSamePoint_m;
}

// Marks a manifold point that this step's collision has not found again.
constexpr double kNotFound = std::numeric_limits<double>::infinity();

class SphereGroundAlgorithm final : public btActivatingCollisionAlgorithm {
 public:
  SphereGroundAlgorithm(const btCollisionAlgorithmConstructionInfo& info, const btCollisionObjectWrapper* body0,
                        const btCollisionObjectWrapper* body1, const Heightfield* terrain, bool swapped)
      : btActivatingCollisionAlgorithm(info, body0, body1), terrain_(terrain), swapped_(swapped) {}
  ~SphereGroundAlgorithm() override {
    if (manifold_) m_dispatcher->releaseManifold(manifold_);
  }

  void processCollision(const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                        const btDispatcherInfo&, btManifoldResult* result) override {
    const btCollisionObjectWrapper* sphere_side = swapped_ ? body1 : body0;
    const btCollisionObjectWrapper* ground_side = swapped_ ? body0 : body1;
    if (!manifold_)
      manifold_ = m_dispatcher->getNewManifold(sphere_side->getCollisionObject(), ground_side->getCollisionObject());
    result->setPersistentManifold(manifold_);
    const auto* sphere = static_cast<const btSphereShape*>(sphere_side->getCollisionShape());
    const btVector3 centre = sphere_side->getWorldTransform().getOrigin();
    const double radius = sphere->getRadius();
    const double reach = radius + manifold_->getContactBreakingThreshold();
    found_.clear();
    if (terrain_) {
      nearest_surface_points(*terrain_, centre, reach, found_);
    } else {
      const auto* plane = static_cast<const btStaticPlaneShape*>(ground_side->getCollisionShape());
      const btTransform& place = ground_side->getWorldTransform();
      const btVector3 normal = place.getBasis() * plane->getPlaneNormal();
      const btVector3 on_plane = place * (plane->getPlaneNormal() * plane->getPlaneConstant());
      const double height = normal.dot(centre - on_plane);
      if (height < reach) found_.push_back({centre - normal * height, normal, height});
    }
    // Bullet's manifold keeps each point's impulses when a new point lands on it (the warm
    // start); a point not found again is no contact any more.
    for (int i = 0; i < manifold_->getNumContacts(); ++i) manifold_->getContactPoint(i).m_distance1 = kNotFound;
    for (const SurfacePoint& s : found_)
      result->addContactPoint(s.normal, s.point, static_cast<btScalar>(s.distance - radius));
    for (int i = manifold_->getNumContacts() - 1; i >= 0; --i)
      if (manifold_->getContactPoint(i).m_distance1 == kNotFound) manifold_->removeContactPoint(i);
  }

  btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&,
                                 btManifoldResult*) override {
    return 1;  // no continuous collision: the step is fixed and short
  }

  void getAllContactManifolds(btManifoldArray& out) override {
    if (manifold_) out.push_back(manifold_);
  }

 private:
  const Heightfield* terrain_;
  bool swapped_;
  btPersistentManifold* manifold_ = nullptr;
  std::vector<SurfacePoint> found_;
};

}  // namespace

void nearest_surface_points(const Heightfield& ground, const btVector3& centre, double reach,
                            std::vector<SurfacePoint>& out) {
  out.clear();
  const double x = (centre.x() - ground.origin_x_m) / ground.cell_m, y = (centre.y() - ground.origin_y_m) / ground.cell_m;
  const double r = reach / ground.cell_m;
  const int first_column = std::max(0, static_cast<int>(std::floor(x - r)));
  const int last_column = std::min(ground.columns - 2, static_cast<int>(std::floor(x + r)));
  const int first_row = std::max(0, static_cast<int>(std::floor(y - r)));
  const int last_row = std::min(ground.rows - 2, static_cast<int>(std::floor(y + r)));
  auto corner = [&](int column, int row) {
    return btVector3(ground.origin_x_m + column * ground.cell_m, ground.origin_y_m + row * ground.cell_m,
                     ground.heights_m[static_cast<std::size_t>(row) * ground.columns + column]);
  };
  Candidate candidates[32];
  int count = 0;
  for (int row = first_row; row <= last_row; ++row)
    for (int column = first_column; column <= last_column; ++column) {
      const btVector3 v00 = corner(column, row), v10 = corner(column + 1, row);
      const btVector3 v01 = corner(column, row + 1), v11 = corner(column + 1, row + 1);
      // Each cell split along the diagonal from (column + 1, row) to (column, row + 1).
      for (const Triangle& t : {Triangle{{v00, v10, v01}}, Triangle{{v10, v11, v01}}}) {
        const btVector3 p = nearest_on_triangle(centre, t.corner[0], t.corner[1], t.corner[2]);
        const double distance = (centre - p).length();
        if (distance < reach && count < 32) candidates[count++] = {p, distance, t};
      }
    }
  std::sort(candidates, candidates + count, [](const Candidate& a, const Candidate& b) { return a.distance < b.distance; });
  for (int i = 0; i < count; ++i) {
    const Candidate& c = candidates[i];
    // Not a minimum: a triangle through this point (across an edge or a corner) comes nearer.
    bool minimum = true;
    for (int j = 0; j < i && minimum; ++j)
      if (candidates[j].distance < c.distance - kSamePoint_m && on_triangle(c.point, candidates[j].triangle)) minimum = false;
    // The same minimum seen from another triangle through it.
    for (const SurfacePoint& kept : out)
      if ((kept.point - c.point).length() < kSamePoint_m) minimum = false;
    if (!minimum) continue;
    btVector3 normal = centre - c.point;
    if (c.distance > kSamePoint_m) {
      normal /= c.distance;
    } else {  // the centre on the surface: the face's normal
      normal = (c.triangle.corner[1] - c.triangle.corner[0]).cross(c.triangle.corner[2] - c.triangle.corner[0]);
      normal.normalize();
    }
    out.push_back({c.point, normal, c.distance});
  }
}

SphereGroundCreateFunc::SphereGroundCreateFunc(const Heightfield* terrain, bool swapped) : terrain_(terrain) {
  m_swapped = swapped;
}

btCollisionAlgorithm* SphereGroundCreateFunc::CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& info,
                                                                       const btCollisionObjectWrapper* body0,
                                                                       const btCollisionObjectWrapper* body1) {
  void* memory = info.m_dispatcher1->allocateCollisionAlgorithm(sizeof(SphereGroundAlgorithm));
  return new (memory) SphereGroundAlgorithm(info, body0, body1, terrain_, m_swapped);
}

std::size_t SphereGroundCreateFunc::algorithm_size() { return sizeof(SphereGroundAlgorithm); }

}  // namespace eros::engine
