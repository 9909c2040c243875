#pragma once
// The bytes of the pool's MPI messages. Doubles travel as their 8 bytes, so an outcome
// computed on a worker arrives bit for bit; settings travel as their JSON (every field,
// numbers printed so that they parse back to the same double).

#include <cstdint>
#include <string>

#include "evaluator/pool/pool.hpp"

namespace eros::evaluator::mpi {

/// A job as sent: its id (unique within the driver's life), genome, episode settings and
/// whether the CPG check runs with it.
struct WireJob {
  std::uint64_t id = 0;
  Genome genome;
  std::string settings_json;
  bool check_cpg = false;
};

std::string encode_job(std::uint64_t id, const EvaluationJob& job);
WireJob decode_job(const std::string& bytes);

std::string encode_outcome(std::uint64_t id, const EvaluationOutcome& outcome);
/// Throws std::runtime_error on bytes that are not an outcome (cut, or another message).
EvaluationOutcome decode_outcome(const std::string& bytes, std::uint64_t& id);

std::string encode_count(std::int64_t value);  ///< hello: a worker's thread count
std::int64_t decode_count(const std::string& bytes);

/// Episode settings from their JSON text (as `encode_job` wrote it); throws on bad text.
EpisodeSettings settings_from_json(const std::string& text);

}  // namespace eros::evaluator::mpi
