#pragma once
// An evolution: R independent SSGA runs (seeds S..S+R−1) sharing one evaluation pool,
// writing the JSON-lines events of docs/events.md and a checkpoint after every
// generation, so that a run killed at any moment resumes to the same events.

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "evaluator/episode/episode.hpp"
#include "evaluator/evolution/events.hpp"
#include "evaluator/evolution/trials.hpp"
#include "evaluator/pool/pool.hpp"
#include "ga/cmaes.hpp"
#include "ga/ssga.hpp"

namespace eros::evaluator {

/// Which optimiser a run uses: the paper's steady-state GA, or CMA-ES (ga/cmaes.hpp).
enum class Algorithm { ssga, cmaes };
const char* to_string(Algorithm algorithm);
std::optional<Algorithm> algorithm_from(const std::string& name);

struct EvolutionSettings {
  Algorithm algorithm = Algorithm::ssga;
  ga::GaSettings ga;           ///< the paper's defaults: population 16, 500 generations, λ = 1; its
                               ///< `generations` is the run length for either algorithm
  ga::CmaesSettings cmaes;     ///< λ (0: 4 + 3 ln n) and σ0; its generations are ga.generations
  EpisodeSettings episode;     ///< 9 s episodes, ε = 0.3, 0.3, 0.7; its `genes` make the walking problem
  std::uint64_t seed = 1;      ///< run r uses seed + r
  int runs = 1;
  TrialSettings trials;        ///< episodes per evaluation and what they draw (trials.hpp); 1, none: the paper's
  /// A genome the first batch starts from (S1..S7 and the extra genes, within their ranges);
  /// empty: a random first batch, the paper's.
  std::vector<double> start_genome;
};

std::string validate(const EvolutionSettings& settings);
nlohmann::json to_json(const EvolutionSettings& settings);
/// A config file: {"seed": .., "runs": .., "algorithm": "ssga"|"cmaes", "ga": {...}, "cmaes": {...},
/// "episode": {...}, "trials": {...}}; unknown fields are rejected. Applied on top of `base`.
EvolutionSettings apply_config(EvolutionSettings base, const nlohmann::json& config);

/// A seed written as decimal digits (events and configs carry seeds as text): throws
/// std::invalid_argument, naming `what`, for a sign, another character or overflow.
std::uint64_t parse_seed(const std::string& text, const std::string& what);

struct EvolutionProgress {
  int generation = 0;           ///< of the slowest unfinished run
  int generations = 0;
  double best_fitness = 0;      ///< best over all runs
  double best_distance_m = 0;   ///< that individual's distance
  double mean_fitness = 0;      ///< the populations' mean fitness, averaged over the runs
  long long evaluations = 0;    ///< this process
  double elapsed_s = 0;
};

enum class EvolutionStatus { finished, interrupted };

/// The checkpoint that belongs to an events file.
/// 2: with the checksum and the events file's fingerprint (schema 1 checkpoints cannot be
/// verified and are refused).
constexpr int kCheckpointSchema = 2;

std::string checkpoint_path(const std::string& events_path);

class Evolution {
 public:
  /// A new evolution writing `events_path` (replaced if it exists).
  Evolution(const robot_model::RobotModel& model, EvaluationPool& pool, const EvolutionSettings& settings,
            const std::string& events_path);
  /// Continues from the checkpoint of `events_path`, after verifying it whole: its schema
  /// and checksum, every GA state's ranges, and that the events file's first bytes are the
  /// ones it recorded (so a checkpoint of another run, or an edited events file, is
  /// refused). Throws std::runtime_error naming what is wrong, and then nothing was
  /// written: the events file is cut back to the checkpoint only after all of that.
  /// An events file without a checkpoint (a run killed in generation 0, before the first
  /// checkpoint) is started again from its run events' settings, cleanly; with finished
  /// generations and no checkpoint it is refused.
  static Evolution resume(const robot_model::RobotModel& model, EvaluationPool& pool, const std::string& events_path);
  /// True when resume() started the run again from its run events (see there).
  bool restarted() const { return restarted_; }

  const EvolutionSettings& settings() const { return settings_; }
  /// Runs until every run has all its generations, or `stop` becomes true (then the
  /// generation in flight is finished, checkpointed, and the runs end "interrupted").
  EvolutionStatus run(const std::atomic<bool>* stop = nullptr,
                      const std::function<void(const EvolutionProgress&)>& progress = {});
  const std::vector<std::unique_ptr<ga::Optimiser>>& runs() const { return runs_; }
  /// Genomes one generation of one run evaluates (SSGA: offspring; CMA-ES: λ).
  int batch_size() const { return runs_.front()->batch_size(); }

 private:
  Evolution(const robot_model::RobotModel& model, EvaluationPool& pool, const EvolutionSettings& settings,
            const std::string& events_path, std::uint64_t keep_bytes, std::uint64_t kept_hash);
  static Evolution restart_from_run_events(const robot_model::RobotModel& model, EvaluationPool& pool,
                                           const std::string& events_path);
  void evaluate_and_record(const std::vector<int>& run_ids, const std::vector<std::vector<std::vector<double>>>& genomes,
                           std::vector<std::vector<double>>& fitness);
  /// Evaluates the runs' survivors again under the coming generation's trials and gives the
  /// optimisers their new fitness (trials.reevaluate_survivors).
  void reevaluate_survivors(const std::vector<int>& run_ids);
  void write_generation(int run_id, int replaced);
  void write_done(int run_id, EvolutionStatus status);
  void save_checkpoint();
  double elapsed_s() const;

  const robot_model::RobotModel& model_;
  EvaluationPool& pool_;
  EvolutionSettings settings_;  ///< checked before events_ opens its file
  WalkingProblem problem_;
  EventWriter events_;
  std::vector<std::unique_ptr<ga::Optimiser>> runs_;
  /// Result fields of the current population members, per run, by individual id.
  std::vector<std::map<long long, nlohmann::json>> details_;
  /// What the last checkpoint covers of the events file (at first: the run events, which
  /// resume() starts again from): a checkpoint that cannot be written cuts the file back to it.
  std::uint64_t checkpointed_bytes_ = 0, checkpointed_hash_ = kFnvOffset;
  long long evaluations_this_process_ = 0;
  bool restarted_ = false;
  double start_s_ = 0;
};

}  // namespace eros::evaluator
