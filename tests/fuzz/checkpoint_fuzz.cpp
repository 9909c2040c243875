// libFuzzer target: any bytes as the checkpoint beside an events file (`eros evolve
// --resume`). When the bytes are a JSON object, its checksum is made right first, so that the
// fuzzer reaches the verification behind it (settings, optimiser states, the events file's
// fingerprint). Reading must refuse with a reason or take it, never crash.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

#include "evaluator/evolution/checkpoint.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string events = [] {
    const std::string line = "{\"event\":\"run\",\"run_id\":0}\n";
    return eros::fuzz::write_input("events.jsonl", reinterpret_cast<const std::uint8_t*>(line.data()), line.size());
  }();
  nlohmann::json parsed = nlohmann::json::parse(data, data + size, nullptr, /*allow_exceptions=*/false);
  const std::string checkpoint = eros::evaluator::checkpoint_path(events);
  if (!parsed.is_discarded() && parsed.is_object()) {
    parsed.erase("checksum");
    parsed["checksum"] = eros::evaluator::hex(eros::evaluator::fnv1a(parsed.dump()));
    const std::string text = parsed.dump();
    std::ofstream(checkpoint, std::ios::binary | std::ios::trunc) << text;
  } else {
    std::ofstream(checkpoint, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  try {
    (void)eros::evaluator::read_checkpoint(events);
  } catch (const std::runtime_error& e) {
    if (std::string(e.what()).empty()) std::abort();
  }
  return 0;
}
