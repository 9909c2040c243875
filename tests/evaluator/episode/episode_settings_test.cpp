// The settings layer stands apart from the physics: this file includes the settings headers
// only, and Bullet's version macro must not have come with them.
#include "evaluator/episode/episode_settings.hpp"
#include "evaluator/episode/genome_settings.hpp"
#include "evaluator/episode/settings_fields.hpp"
#include "evaluator/episode/settings_json.hpp"

#ifdef BT_BULLET_VERSION
#error "the episode's settings headers pull in Bullet"
#endif

#include <catch2/catch.hpp>

namespace eros::evaluator {

TEST_CASE("episode settings validate whole, with the parts' reasons", "[episode][settings]") {
  EpisodeSettings settings;
  CHECK(validate(settings).empty());
  settings.servos.mode = robot_model::ServoSettings::Mode::motor;  // the default solver is joint_space
  CHECK(validate(settings).find("joint_space solver needs servos.mode") != std::string::npos);
  settings.world.solver = engine::WorldSettings::Solver::sequential_impulse;
  CHECK(validate(settings).empty());
  settings.seconds = 0;
  CHECK(validate(settings) == "seconds must be in (0, 3600], got 0.0");
}

TEST_CASE("the settings JSON round-trips without an episode", "[episode][settings]") {
  EpisodeSettings changed;
  apply_overrides(changed, nlohmann::json::parse(R"({"world": {"solver": "sequential_impulse"}, "servos": {"mode": "pd"}})"));
  CHECK(changed.world.solver == engine::WorldSettings::Solver::sequential_impulse);
  CHECK(changed.servos.mode == robot_model::ServoSettings::Mode::pd);
  EpisodeSettings back;
  apply_overrides(back, to_json(changed));
  CHECK(to_json(back) == to_json(changed));
}

}  // namespace eros::evaluator
