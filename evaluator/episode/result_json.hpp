#pragma once
// An episode's result as JSON: the fields shared by `eros eval`, evaluation events and
// server results (docs/events.md defines each).

#include <nlohmann/json.hpp>

#include "evaluator/episode/episode.hpp"

namespace eros::evaluator {

nlohmann::json result_fields(const EpisodeResult& result);

/// The CPG check (check_cpg) as `eros eval` and the server's results report it:
/// {"oscillates", "frequency_hz", "min_amplitude"}.
nlohmann::json cpg_fields(const cpg::CpgOscillation& cpg);

}  // namespace eros::evaluator
