// libFuzzer target: any bytes as a request line. The parser must never crash, hang or
// throw, and must answer every line with exactly one request or one error whose response
// serialises.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "evaluator/server/protocol.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string line(reinterpret_cast<const char*>(data), size);
  eros::evaluator::RequestLimits limits;
  limits.max_batch = 64;
  static const eros::evaluator::WalkingProblem problem;  // immutable, built once
  const auto parsed = eros::evaluator::parse_request(line, limits, problem);
  if (const auto* error = std::get_if<eros::evaluator::ProtocolError>(&parsed)) {
    if (error->code.empty() || error->message.empty()) std::abort();
    // Messages quote the input; the response must still serialise (dump throws on invalid UTF-8).
    (void)eros::evaluator::error_response(*error).dump();
  } else {
    const auto& request = std::get<eros::evaluator::Request>(parsed);
    if (!(request.id.is_string() || request.id.is_number_integer())) std::abort();
    if (const auto* evaluate = std::get_if<eros::evaluator::EvaluateRequest>(&request.body))
      if (evaluate->genomes.empty() || evaluate->genomes.size() > limits.max_batch) std::abort();
  }
  return 0;
}
