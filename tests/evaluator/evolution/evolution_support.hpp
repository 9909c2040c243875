#pragma once
// What the evolution tests share: a run stopped after some generations and resumed.

#include <atomic>
#include <fstream>
#include <vector>
#include <string>

#include <catch2/catch.hpp>

#include "evaluator/evolution/evolution.hpp"
#include "tests/test_support.hpp"

namespace eros::test {

/// The events of a file, without their timing and execution fields.
inline std::vector<nlohmann::json> read_events_without_timing(const std::string& path) {
  std::ifstream in(path);
  std::vector<nlohmann::json> out;
  std::string line;
  while (std::getline(in, line)) out.push_back(evaluator::without_timing(nlohmann::json::parse(line)));
  return out;
}

/// Runs `settings` into `path`, stops it after `generations` generations, resumes it to its end.
inline void run_interrupted_then_resumed(const evaluator::EvolutionSettings& settings, const std::string& path,
                                         int generations) {
  evaluator::EvaluationPool pool(eros_model(), 2);
  std::atomic<bool> stop{false};
  {
    evaluator::Evolution evolution(eros_model(), pool, settings, path);
    int done = 0;
    CHECK(evolution.run(&stop, [&](const evaluator::EvolutionProgress&) { stop = ++done == generations; }) ==
          evaluator::EvolutionStatus::interrupted);
  }
  evaluator::Evolution resumed = evaluator::Evolution::resume(eros_model(), pool, path);
  CHECK(resumed.run() == evaluator::EvolutionStatus::finished);
}

}  // namespace eros::test
