// Uneven ground: drawn from its seed, flat where the body starts, and the surface Bullet
// collides with is the one height_at describes.

#include "engine/terrain.hpp"

#include <cmath>
#include <random>

#include <catch2/catch.hpp>

#include "engine/world.hpp"
#include "tests/engine/box.hpp"

using eros::engine::make_terrain;
using eros::engine::TerrainSettings;

namespace {
TerrainSettings rough(double roughness_m, int seed = 1) {
  TerrainSettings t;
  t.roughness_m = roughness_m;
  t.seed = seed;
  return t;
}

// Where a vertical ray from above (x, y) meets the world's ground.
double ray_height(const eros::engine::World& world, double x, double y) {
  const btVector3 from(static_cast<btScalar>(x), static_cast<btScalar>(y), 1), to(static_cast<btScalar>(x), static_cast<btScalar>(y), -1);
  btCollisionWorld::ClosestRayResultCallback hit(from, to);
  world.dynamics().rayTest(from, to, hit);
  REQUIRE(hit.hasHit());
  REQUIRE(hit.m_collisionObject == &world.ground());
  return hit.m_hitPointWorld.z();
}
}  // namespace

TEST_CASE("terrain: flat settings give the plane; bad ones are refused, naming the field") {
  CHECK(make_terrain(TerrainSettings{}) == nullptr);
  CHECK(eros::engine::validate(TerrainSettings{}).empty());
  TerrainSettings t;
  t.roughness_m = -0.01;
  CHECK_THAT(eros::engine::validate(t), Catch::Contains("terrain.roughness_m"));
  t = {};
  t.cell_m = 0.001;
  CHECK_THAT(eros::engine::validate(t), Catch::Contains("terrain.cell_m"));
  t = {};
  t.slope_deg = std::nan("");
  CHECK_THAT(eros::engine::validate(t), Catch::Contains("terrain.slope_deg"));
  t = rough(0.01);
  t.cell_m = 0.01;
  t.length_m = 200;
  t.width_m = 200;
  CHECK_THAT(eros::engine::validate(t), Catch::Contains("larger cells"));
  CHECK_THROWS_AS(make_terrain(t), std::invalid_argument);
}

TEST_CASE("terrain: the same seed draws the same ground, another seed another; bumps within ±roughness") {
  const auto a = make_terrain(rough(0.01, 7)), b = make_terrain(rough(0.01, 7)), c = make_terrain(rough(0.01, 8));
  REQUIRE(a);
  CHECK(a->heights_m == b->heights_m);
  CHECK(a->heights_m != c->heights_m);
  CHECK(a->columns == 201);  // 10 m in 5 cm cells
  CHECK(a->rows == 81);      // 4 m
  CHECK(a->origin_x_m == -1.0);
  CHECK(a->min_height_m >= -0.01);
  CHECK(a->max_height_m <= 0.01);
  CHECK(a->max_height_m - a->min_height_m > 0.019);  // the bumps do reach their peak
  // Flat where the body is placed, rough from 0.5 m out.
  for (double x : {-0.2, 0.0, 0.1, 0.25})
    for (double y : {-0.15, 0.0, 0.15}) CHECK(a->height_at(x, y) == 0.0);
  double spread = 0;
  for (double x = 0.6; x < 5; x += 0.013) spread = std::max(spread, std::abs(a->height_at(x, 0.1)));
  CHECK(spread > 0.008);
}

TEST_CASE("terrain: a slope rises along +x beyond the start pad") {
  TerrainSettings t;
  t.slope_deg = 5;
  const auto ground = make_terrain(t);
  REQUIRE(ground);
  CHECK(ground->height_at(0.2, 0) == 0.0);
  for (double x : {1.0, 2.5, 7.7})
    CHECK(ground->height_at(x, 0.3) == Approx(std::tan(5 * M_PI / 180) * (x - 0.3)).margin(1e-12));
  CHECK(ground->height_at(-0.9, 0) == 0.0);  // flat behind the start
}

TEST_CASE("terrain: Bullet's heightfield is the surface height_at describes") {
  const auto ground = make_terrain(rough(0.02, 3));
  const eros::engine::World world(eros::engine::WorldSettings{}, ground);
  CHECK(world.terrain() == ground.get());
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> x(-0.9, 8.9), y(-1.9, 1.9);
  for (int i = 0; i < 300; ++i) {
    const double px = x(rng), py = y(rng);
    INFO("at " << px << ", " << py);
    CHECK(ray_height(world, px, py) == Approx(world.ground_height_m(px, py)).margin(1e-5));
  }
}

TEST_CASE("terrain: a box resting on bumps carries its weight on contacts at the surface") {
  // Contacts push along the faces' normals: on 2 mm bumps of 5 cm the faces tilt at most
  // atan(4 mm / 5 cm) = 4.6°, so the normal forces carry the weight as on the plane (1 %);
  // on 1 cm bumps up to atan(2 cm / 5 cm) = 21.8°, so they sum to between 1 and 1 / cos 21.8°
  // = 1.077 times the weight.
  for (const double roughness_m : {0.002, 0.01}) {
    INFO("roughness " << roughness_m);
    eros::engine::World world(eros::engine::WorldSettings{}, make_terrain(rough(roughness_m, 2)));
    btMultiBody* box = eros::test::add_box(world, 0.08, 2.0, 0.3);
    for (int i = 0; i < 1000; ++i) world.step();
    double force = 0;
    int steps = 0;
    for (int i = 0; i < 500; ++i, ++steps) {
      world.step();
      for (const auto& c : world.ground_contacts(*box->getBaseCollider())) force += c.normal_force_n;
    }
    if (roughness_m == 0.002) {
      CHECK(force / steps == Approx(9.81).epsilon(0.01));
    } else {
      CHECK(force / steps > 9.81 * 0.999);
      CHECK(force / steps < 9.81 * 1.077);
    }
    const auto contacts = world.ground_contacts(*box->getBaseCollider());
    REQUIRE_FALSE(contacts.empty());
    for (const auto& c : contacts)
      CHECK(c.position_world.z() ==
            Approx(world.ground_height_m(c.position_world.x(), c.position_world.y())).margin(0.002));
    CHECK(box->getBaseVel().length() < 1e-3);  // at rest, not sliding off
  }
}
