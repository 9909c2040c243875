// A fuzz target's entry point without libFuzzer or sanitizers: every input of a corpus
// folder, pass after pass, with the process's resident memory after the first pass and every
// tenth. What a reader itself holds on to shows here (a fuzz run's own RSS also holds
// ASan's quarantine and bookkeeping; docs/failures.md).
//   build-fuzz/fuzz/replay_NAME CORPUS_DIR [PASSES, default 50]

#include <cstddef>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

long resident_kb() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: " << argv[0] << " CORPUS_DIR [PASSES]\n";
    return 2;
  }
  int passes = 50;
  if (argc == 3) {
    const char* end = argv[2] + std::strlen(argv[2]);
    const auto [at, error_code] = std::from_chars(argv[2], end, passes);
    if (error_code != std::errc() || at != end || passes < 1) {
      std::cerr << argv[0] << ": PASSES '" << argv[2] << "' is not a whole number above 0\n";
      return 2;
    }
  }
  std::vector<std::string> inputs;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(argv[1], error)) {
    std::ifstream file(entry.path(), std::ios::binary);
    inputs.emplace_back(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
  }
  if (error || inputs.empty()) {
    std::cerr << argv[0] << ": no inputs in '" << argv[1] << "'\n";
    return 2;
  }
  for (int pass = 1; pass <= passes; ++pass) {
    for (const std::string& input : inputs)
      LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
    if (pass == 1 || pass % 10 == 0)
      std::cout << "{\"pass\":" << pass << ",\"inputs\":" << inputs.size() << ",\"rss_kb\":" << resident_kb() << "}\n";
  }
  return 0;
}
