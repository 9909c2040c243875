#pragma once
// An episode's result as JSON: the fields shared by `eros eval`, evaluation events and
// server results (docs/events.md defines each).

#include <nlohmann/json.hpp>

#include "evaluator/episode/episode.hpp"

namespace eros::evaluator {

nlohmann::json result_fields(const EpisodeResult& result);

/// The CPG alone, without the body (12 s of the network at the physics step): does this
/// genome make it oscillate? {"oscillates", "frequency_hz", "min_amplitude"}, as `eros eval`
/// and the server's results report it.
nlohmann::json cpg_fields(const EpisodeModel& model, const Genome& genome);

}  // namespace eros::evaluator
