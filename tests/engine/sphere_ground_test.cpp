#include "engine/sphere_ground.hpp"

#include <cmath>
#include <memory>
#include <vector>

#include <catch2/catch.hpp>

#include "engine/world.hpp"
#include "tests/engine/box.hpp"

using eros::engine::Heightfield;
using eros::engine::SurfacePoint;
using eros::engine::World;
using eros::engine::WorldSettings;

namespace {

// A 5 × 5 grid of 0.1 m cells at the origin, all at `height` but for the given corners.
Heightfield grid(double height = 0) {
  Heightfield h;
  h.columns = h.rows = 5;
  h.cell_m = 0.1;
  h.heights_m.assign(25, height);
  h.min_height_m = h.max_height_m = height;
  return h;
}

void set(Heightfield& h, int column, int row, double height) {
  h.heights_m[row * h.columns + column] = height;
  h.min_height_m = std::min(h.min_height_m, height);
  h.max_height_m = std::max(h.max_height_m, height);
}

}  // namespace

TEST_CASE("sphere-ground: over a flat patch, one point straight below, wherever the cell's diagonal is") {
  const Heightfield flat = grid(0.02);
  std::vector<SurfacePoint> found;
  // Inside a triangle, on the diagonal, on a cell edge and on a grid node: always one point.
  for (const auto& [x, y] : {std::pair{0.13, 0.12}, std::pair{0.15, 0.15}, std::pair{0.2, 0.13}, std::pair{0.2, 0.2}}) {
    nearest_surface_points(flat, btVector3(x, y, 0.03), 0.02, found);
    REQUIRE(found.size() == 1);
    CHECK(found[0].point.x() == Approx(x));
    CHECK(found[0].point.y() == Approx(y));
    CHECK(found[0].point.z() == Approx(0.02));
    CHECK(found[0].normal.z() == Approx(1.0));
    CHECK(found[0].distance == Approx(0.01));
  }
  nearest_surface_points(flat, btVector3(0.2, 0.2, 0.05), 0.02, found);  // out of reach
  CHECK(found.empty());
}

TEST_CASE("sphere-ground: a ridge gives one point, on the ridge; a crease two, one on each side") {
  // A ridge along y at column 2 (x = 0.2): 2 cm above its flat neighbours.
  Heightfield ridge = grid();
  for (int row = 0; row < 5; ++row) set(ridge, 2, row, 0.02);
  std::vector<SurfacePoint> found;
  nearest_surface_points(ridge, btVector3(0.2, 0.2, 0.03), 0.02, found);
  REQUIRE(found.size() == 1);
  CHECK(found[0].point.z() == Approx(0.02));
  CHECK(found[0].normal.z() == Approx(1.0));

  // A crease along y at column 2: 2 cm below. A sphere centred above it touches both slopes.
  Heightfield crease = grid();
  for (int row = 0; row < 5; ++row) set(crease, 2, row, -0.02);
  nearest_surface_points(crease, btVector3(0.2, 0.2, 0.0), 0.03, found);
  REQUIRE(found.size() == 2);
  CHECK(found[0].distance == Approx(found[1].distance));
  CHECK(found[0].normal.x() == Approx(-found[1].normal.x()));  // mirror images across the crease
  CHECK(std::abs(found[0].normal.x()) > 0.1);
  for (const SurfacePoint& p : found) CHECK(p.normal.z() > 0.9);
}

TEST_CASE("sphere-ground: a ball on the plane rests on one contact; on bumps its contacts carry its weight") {
  for (const double roughness : {0.0, 0.01}) {
    WorldSettings settings;
    settings.solver = WorldSettings::Solver::joint_space;
    settings.time_step_s = 0.004;
    settings.solver_iterations = 200;
    settings.solver_tolerance_ns = 1e-9;
    eros::engine::TerrainSettings terrain;
    terrain.roughness_m = roughness;
    terrain.seed = 4;
    auto ground = eros::engine::make_terrain(terrain);
    World world(settings, ground);
    // Off the flat start pad, where the bumps are full.
    const double x = 0.8, y = 0.3, radius = 0.01;
    btMultiBody* ball = eros::test::add_free_body(world, std::make_unique<btSphereShape>(radius), 0.2,
                                                  btVector3(1e-4, 1e-4, 1e-4),
                                                  btVector3(x, y, world.ground_height_m(x, y) + radius + 0.001));
    for (int i = 0; i < 250; ++i) world.step();  // 1 s: it may roll into a hollow, then rests
    double force = 0;
    const int steps = 250;
    for (int i = 0; i < steps; ++i) {
      world.step();
      for (const auto& c : world.ground_contacts(*ball->getBaseCollider())) force += c.normal_force_n;
    }
    const auto contacts = world.ground_contacts(*ball->getBaseCollider());
    REQUIRE_FALSE(contacts.empty());
    CHECK(contacts.size() <= 6);  // at most one per face around a hollow
    // The normal forces carry the weight (on a slope the friction carries some of it).
    CHECK(force / steps == Approx(0.2 * 9.81).epsilon(roughness > 0 ? 0.15 : 0.01));
    if (roughness == 0) {  // a hollow of the bumps, with no rolling resistance, keeps it rocking
      CHECK(contacts.size() == 1);
      CHECK(ball->getBasePos().z() == Approx(radius).margin(2e-4));
      CHECK(ball->getBaseVel().length() < 1e-3);
    }
  }
}
