// libFuzzer target: any bytes as the two files `eros eval` takes a genome from: a genome file
// (`--genome @FILE`) and an events file (`--from`, its best of run 0, and of generation 1).
// Each must be refused with a message (UsageError) or read, never crash.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "cli/common.hpp"
#include "cli/genome_source.hpp"
#include "tests/fuzz/fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = eros::fuzz::write_input("input.json", data, size);
  try {
    eros::evaluator::EpisodeSettings settings;
    (void)eros::cli::read_genome_file(path, settings);
  } catch (const eros::cli::UsageError& e) {
    if (std::string(e.what()).empty()) std::abort();
  }
  for (const std::optional<int> generation : {std::optional<int>(), std::optional<int>(1)}) {
    try {
      eros::evaluator::EpisodeSettings settings;
      (void)eros::cli::read_best_of_run(path, 0, generation, settings);
    } catch (const eros::cli::UsageError& e) {
      if (std::string(e.what()).empty()) std::abort();
    }
  }
  return 0;
}
