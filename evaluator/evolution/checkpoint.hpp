#pragma once
// The checkpoint of an evolution: written whole after every generation beside its events
// file, and read back only after verifying all of it (docs/evolution.md).

#include <cstdint>
#include <iosfwd>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "evaluator/evolution/events.hpp"
#include "evaluator/evolution/evolution_settings.hpp"
#include "ga/optimiser.hpp"

namespace eros::evaluator {

/// The checkpoint that belongs to an events file.
/// 2: with the checksum and the events file's fingerprint (schema 1 checkpoints cannot be
/// verified and are refused).
constexpr int kCheckpointSchema = 2;

std::string checkpoint_path(const std::string& events_path);

/// Result fields (fitness, distance_m, fell) of a run's current members, by individual id.
using MemberDetails = std::map<long long, nlohmann::json>;

/// What a checkpoint holds.
struct Checkpoint {
  EvolutionSettings settings;
  std::vector<std::unique_ptr<ga::Optimiser>> runs;
  std::vector<MemberDetails> details;      ///< one per run
  std::uint64_t events_bytes = 0;          ///< how much of the events file it covers
  std::uint64_t events_hash = kFnvOffset;  ///< the fingerprint (fnv1a) of those bytes
};

/// The checkpoint as written: its fields and their checksum.
nlohmann::json checkpoint_json(const EvolutionSettings& settings, const std::vector<std::unique_ptr<ga::Optimiser>>& runs,
                               const std::vector<MemberDetails>& details, std::uint64_t events_bytes,
                               std::uint64_t events_hash);
/// Writes `checkpoint` to `path` whole or not at all (a temp file, then a rename): a reader,
/// or a resume after SIGKILL, sees the old one or the new one. Returns why it failed, empty
/// when it was written.
std::string write_checkpoint(const std::string& path, const nlohmann::json& checkpoint);
/// A checkpoint's content that cannot be used: the message says why.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
/// The checkpoint's content verified apart from the events file: its schema and checksum,
/// the settings, every optimiser state against them, the details. Throws CheckpointError,
/// or nlohmann::json::exception, std::invalid_argument or std::out_of_range from a field
/// of the wrong shape; events_hash is left for read_checkpoint to fill from the events file.
Checkpoint checkpoint_from_json(const nlohmann::json& checkpoint);
/// Reads the checkpoint of `events_path` and verifies it whole: its schema and checksum,
/// every optimiser state against the settings, and that the events file begins with the
/// bytes it recorded. Throws std::runtime_error naming what is wrong; reads only.
Checkpoint read_checkpoint(const std::string& events_path);

/// Killed in generation 0, before the first checkpoint: the settings the events file's run
/// events restart it with, read from `events` (the file `events_path`) and verified (the run
/// events agree, no generation finished). Throws std::runtime_error saying why not; reads only.
EvolutionSettings restart_settings(std::istream& events, const std::string& events_path);

}  // namespace eros::evaluator
