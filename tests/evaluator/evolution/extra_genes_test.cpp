// An evolution with extra genes: the genome grows by the settings the config names, each
// within its own range, the events name them, and runs stay reproducible and resumable.

#include <atomic>
#include <fstream>
#include <set>

#include <catch2/catch.hpp>

#include "evaluator/evolution/evolution.hpp"
#include "tests/evaluator/evolution/evolution_support.hpp"
#include "tests/test_support.hpp"

using namespace eros;

namespace {

using eros::test::read_events_without_timing;
const auto read_events = read_events_without_timing;

evaluator::EvolutionSettings extended() {
  return evaluator::apply_config(evaluator::EvolutionSettings{}, nlohmann::json::parse(R"({
    "seed": 4, "ga": {"population": 4, "generations": 3, "offspring": 2},
    "episode": {"seconds": 0.5, "genes": {"min": 0.5, "max": 3.0, "extra": [
      {"path": "walking.knee_gain", "min": 0.2, "max": 0.8},
      {"path": "walking.hip_pitch_posture_rad", "min": -0.3, "max": 0.0}]}}})"));
}

}  // namespace

TEST_CASE("extra genes: the genome grows by the named settings, within their ranges, named in the run event") {
  const eros::test::TempDir dir("eros_extra_genes_test");
  evaluator::EvaluationPool pool(eros::test::eros_model(), 2);
  const std::string path = dir.file("e.jsonl");
  evaluator::Evolution evolution(eros::test::eros_model(), pool, extended(), path);
  REQUIRE(evolution.run() == evaluator::EvolutionStatus::finished);
  const auto events = read_events(path);
  const auto& run = events.front();
  REQUIRE(run["genes"].size() == 9);
  CHECK(run["genes"][0] == nlohmann::json{{"name", "S1"}, {"min", 0.5}, {"max", 3.0}});
  CHECK(run["genes"][7] == nlohmann::json{{"name", "walking.knee_gain"}, {"min", 0.2}, {"max", 0.8}});
  CHECK(run["genes"][8]["name"] == "walking.hip_pitch_posture_rad");
  std::set<double> knee_gains;
  int evaluations = 0;
  for (const auto& e : events) {
    if (e["event"] != "evaluation") continue;
    ++evaluations;
    const auto genome = e["genome"].get<std::vector<double>>();
    REQUIRE(genome.size() == 9);
    CHECK(e["valid"] == true);
    for (std::size_t i = 0; i < 9; ++i) {
      CHECK(genome[i] >= run["genes"][i]["min"].get<double>());
      CHECK(genome[i] <= run["genes"][i]["max"].get<double>());
    }
    knee_gains.insert(genome[7]);
  }
  CHECK(evaluations == 4 + 3 * 2);
  CHECK(knee_gains.size() > 4);  // the extra genes evolve like the others
  // The recorded genome replays to the recorded result: its extra genes set the episode.
  const auto& some = events.at(3);
  REQUIRE(some["event"] == "evaluation");
  const evaluator::EpisodeResult again =
      evaluator::run_episode(eros::test::eros_model(), some["genome"].get<std::vector<double>>(), extended().episode);
  CHECK(again.fitness.total == some["fitness"]["total"].get<double>());
}

TEST_CASE("extra genes: one or two threads, and an interrupted run resumed, give the same events") {
  const eros::test::TempDir dir("eros_extra_genes_test");
  std::vector<nlohmann::json> reference;
  for (const int threads : {1, 2}) {
    evaluator::EvaluationPool pool(eros::test::eros_model(), threads);
    const std::string path = dir.file(threads == 1 ? "t1.jsonl" : "t2.jsonl");
    evaluator::Evolution evolution(eros::test::eros_model(), pool, extended(), path);
    REQUIRE(evolution.run() == evaluator::EvolutionStatus::finished);
    if (threads == 1) reference = read_events(path);
    else CHECK(read_events(path) == reference);
  }
  const std::string path = dir.file("broken.jsonl");
  eros::test::run_interrupted_then_resumed(extended(), path, 2);
  CHECK(read_events(path) == reference);
}

TEST_CASE("extra genes: a config naming a bad setting, or one the trials draw, is refused before anything runs") {
  auto refused = [](const char* config) {
    const evaluator::EvolutionSettings s = evaluator::apply_config(evaluator::EvolutionSettings{}, nlohmann::json::parse(config));
    return evaluator::validate(s);
  };
  CHECK_THAT(refused(R"({"episode": {"genes": {"extra": [{"path": "walking.knee", "min": 0, "max": 1}]}}})"),
             Catch::Contains("no such episode setting"));
  CHECK_THAT(refused(R"({"episode": {"genes": {"extra": [{"path": "world.ground_friction", "min": 0.5, "max": 1}]}},
                         "trials": {"count": 2, "ground_friction": [0.6, 1.0]}})"),
             Catch::Contains("gene 'world.ground_friction' is also drawn by the trials"));
  CHECK(refused(R"({"episode": {"genes": {"extra": [{"path": "world.ground_friction", "min": 0.5, "max": 1}]}}})").empty());
}
