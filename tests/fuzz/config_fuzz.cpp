// libFuzzer target: any bytes as an `eros evolve --config` file. Reading must refuse or
// take it, never crash; what it takes round-trips through the run event's JSON.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "evaluator/evolution/evolution_settings.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const nlohmann::json parsed = nlohmann::json::parse(data, data + size, nullptr, /*allow_exceptions=*/false);
  if (parsed.is_discarded()) return 0;
  using eros::evaluator::EvolutionSettings;
  EvolutionSettings settings;
  try {
    settings = eros::evaluator::apply_config(EvolutionSettings{}, parsed);
  } catch (const std::invalid_argument& e) {
    if (std::string(e.what()).empty()) std::abort();
    return 0;
  } catch (const nlohmann::json::exception& e) {  // a GA or CMA-ES section of the wrong shape
    if (std::string(e.what()).empty()) std::abort();
    return 0;
  }
  if (!eros::evaluator::validate(settings).empty()) return 0;
  const EvolutionSettings back = eros::evaluator::apply_config(EvolutionSettings{}, eros::evaluator::to_json(settings));
  if (eros::evaluator::to_json(back) != eros::evaluator::to_json(settings)) std::abort();
  return 0;
}
