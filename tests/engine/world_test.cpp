#include "engine/world.hpp"

#include <catch2/catch.hpp>

#include "tests/engine/box.hpp"

using eros::engine::World;
using eros::test::add_box;
using eros::engine::WorldSettings;

TEST_CASE("world settings are validated with the bad value named") {
  WorldSettings s;
  CHECK(eros::engine::validate(s).empty());
  s.time_step_s = 0;
  CHECK(eros::engine::validate(s).find("time_step_s") != std::string::npos);
  s = {};
  s.solver_iterations = 0;
  CHECK(eros::engine::validate(s).find("solver_iterations") != std::string::npos);
  s = {};
  s.ground_friction = std::nan("");
  CHECK(eros::engine::validate(s).find("ground_friction") != std::string::npos);
  CHECK_THROWS_AS(World(s), std::invalid_argument);
}

TEST_CASE("a fixed step advances time by exactly one step") {
  WorldSettings s;
  s.time_step_s = 0.004;
  World world(s);
  for (int i = 0; i < 250; ++i) world.step();
  CHECK(world.steps() == 250);
  CHECK(world.time_s() == Approx(1.0).epsilon(1e-12));
}

TEST_CASE("a box resting on the ground: contact normal forces carry its weight") {
  World world(WorldSettings{});
  btMultiBody* box = add_box(world, 0.0505);
  for (int i = 0; i < 1000; ++i) world.step();  // 1 s to settle
  double force = 0;
  int steps = 0;
  for (int i = 0; i < 500; ++i, ++steps) {
    world.step();
    for (const auto& c : world.ground_contacts(*box->getBaseCollider())) force += c.normal_force_n;
  }
  CHECK(force / steps == Approx(9.81).epsilon(0.01));
  CHECK(box->getBasePos().z() == Approx(0.05).margin(0.002));
  const auto contacts = world.ground_contacts(*box->getBaseCollider());
  REQUIRE_FALSE(contacts.empty());
  for (const auto& c : contacts) CHECK(c.position_world.z() == Approx(0.0).margin(0.002));  // on the bottom face
}

TEST_CASE("a box falls freely under the set gravity") {
  WorldSettings s;
  s.gravity_mps2 = 2.0;
  World world(s);
  btMultiBody* box = add_box(world, 10.0);
  for (int i = 0; i < 1000; ++i) world.step();
  // Semi-implicit Euler: v = g t exactly, z drops by g t^2/2 + g dt t/2.
  CHECK(box->getBaseVel().z() == Approx(-2.0).epsilon(1e-6));
  CHECK(box->getBasePos().z() == Approx(10.0 - 1.0 - 0.001).epsilon(1e-5));
}
