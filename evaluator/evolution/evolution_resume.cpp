// Resuming an evolution: from its verified checkpoint, or, killed before the first one, from
// its run events.
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "evaluator/evolution/evolution.hpp"

namespace eros::evaluator {

EvolutionSettings restart_settings(std::istream& events, const std::string& events_path) {
  const std::string checkpoint = checkpoint_path(events_path);
  auto refuse = [&](const std::string& why) {
    return std::runtime_error("no checkpoint '" + checkpoint + "' to resume from, and " + why + "; nothing was changed");
  };
  std::vector<nlohmann::json> run_events;
  bool finished_generations = false;
  try {
    read_events(events, events_path, [&](const nlohmann::json& event) {
      const std::string kind = string_field(event, "event");
      finished_generations = finished_generations || kind == "generation" || kind == "done";
      if (kind == "run") run_events.push_back(event);
    });
  } catch (const std::runtime_error& e) {
    throw refuse(e.what());
  }
  if (finished_generations)
    throw refuse("the events file '" + events_path + "' has finished generations (was the checkpoint removed?)");
  if (run_events.empty()) throw refuse("'" + events_path + "' holds no run event (not an eros events file?)");
  try {
    const EvolutionSettings settings = apply_config(EvolutionSettings{}, run_events.front().at("settings"));
    if (const std::string why = validate(settings); !why.empty()) throw refuse("its run event's settings: " + why);
    if (static_cast<int>(run_events.size()) > settings.runs) throw refuse("it has more run events than runs");
    for (std::size_t r = 0; r < run_events.size(); ++r)
      if (run_events[r].at("settings") != run_events.front().at("settings") ||
          run_events[r].at("seed").get<std::string>() != std::to_string(settings.seed + r))
        throw refuse("its run events disagree");
    return settings;
  } catch (const nlohmann::json::exception& e) {
    throw refuse(std::string("its run event is not usable: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw refuse(std::string("its run event is not usable: ") + e.what());
  }
}

Evolution Evolution::restart_from_run_events(const robot_model::RobotModel& model, EvaluationPool& pool,
                                             const std::string& events_path) {
  const EvolutionSettings settings = [&] {  // the file read and closed before the run takes it over
    std::ifstream events(events_path, std::ios::binary);
    if (!events)
      throw std::runtime_error("no checkpoint '" + checkpoint_path(events_path) + "' to resume from, and the events file '" +
                               events_path + "' cannot be read; nothing was changed");
    return restart_settings(events, events_path);
  }();
  // As the evolution is deterministic, the same settings started again finish as an unbroken run.
  Evolution evolution(model, pool, settings, events_path);
  evolution.restarted_ = true;
  return evolution;
}

Evolution Evolution::resume(const robot_model::RobotModel& model, EvaluationPool& pool, const std::string& events_path) {
  std::error_code exists_error;
  if (!std::filesystem::exists(checkpoint_path(events_path), exists_error) && std::filesystem::exists(events_path, exists_error))
    return restart_from_run_events(model, pool, events_path);
  Checkpoint checkpoint = read_checkpoint(events_path);
  // Verified: now the events file may be cut back to the checkpoint.
  Evolution evolution(model, pool, checkpoint.settings, events_path, checkpoint.events_bytes, checkpoint.events_hash);
  evolution.runs_ = std::move(checkpoint.runs);
  evolution.details_ = std::move(checkpoint.details);
  return evolution;
}

}  // namespace eros::evaluator
