#pragma once
// Episode settings to and from JSON objects: the fixed walking design, servos and
// physics as named fields, so that a user (or a sweep) can override any of them. Unknown
// fields are rejected with their name.

#include <nlohmann/json.hpp>

#include "evaluator/episode/episode.hpp"

namespace eros::evaluator {

nlohmann::json to_json(const EpisodeSettings& settings);
/// Applies the fields present in `overrides` on top of `settings`. Throws
/// std::invalid_argument naming an unknown field or a value of the wrong type.
void apply_overrides(EpisodeSettings& settings, const nlohmann::json& overrides);

}  // namespace eros::evaluator
