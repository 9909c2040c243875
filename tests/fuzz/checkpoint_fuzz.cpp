// libFuzzer target: any bytes as a checkpoint's content (`eros evolve --resume`). When the
// bytes are a JSON object, its checksum is made right first, so that the fuzzer reaches the
// verification behind it (settings, optimiser states, details). It must refuse with a
// reason or take it, never crash. (The events file's part, read_checkpoint's, is
// tests/evaluator/evolution/checkpoint_test.cpp's.)

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "evaluator/evolution/checkpoint.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  nlohmann::json parsed = nlohmann::json::parse(data, data + size, nullptr, /*allow_exceptions=*/false);
  if (parsed.is_discarded()) return 0;
  if (parsed.is_object()) {
    parsed.erase("checksum");
    parsed["checksum"] = eros::evaluator::hex(eros::evaluator::fnv1a(parsed.dump()));
  }
  const auto said_why = [](const std::exception& e) {
    if (std::string(e.what()).empty()) std::abort();
  };
  try {
    (void)eros::evaluator::checkpoint_from_json(parsed);
  } catch (const eros::evaluator::CheckpointError& e) {
    said_why(e);
  } catch (const nlohmann::json::exception& e) {
    said_why(e);
  } catch (const std::invalid_argument& e) {
    said_why(e);
  } catch (const std::out_of_range& e) {
    said_why(e);
  }
  return 0;
}
