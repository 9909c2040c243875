#include "evaluator/evolution/evolution.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "evaluator/episode/result_json.hpp"
#include "generated/eros_version.hpp"
#include "evaluator/episode/settings_json.hpp"

namespace eros::evaluator {
namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}


// The genome's genes, named, with their bounds: what every genome array of the events holds.
nlohmann::json genes_json(const WalkingProblem& problem) {
  nlohmann::json genes = nlohmann::json::array();
  for (std::size_t i = 0; i < problem.dimension(); ++i)
    genes.push_back({{"name", problem.names()[i]}, {"min", problem.bounds().lower[i]}, {"max", problem.bounds().upper[i]}});
  return genes;
}

// Settings checked before anything is opened or written.
const EvolutionSettings& checked(const EvolutionSettings& s) {
  if (const std::string why = validate(s); !why.empty()) throw std::invalid_argument("evolution settings: " + why);
  return s;
}

// The optimiser of run r, and the settings its state must carry.
ga::CmaesSettings cmaes_of(const EvolutionSettings& s) {
  ga::CmaesSettings c = s.cmaes;
  c.generations = s.ga.generations;
  return c;
}

nlohmann::json optimiser_settings(const EvolutionSettings& s) {
  return s.algorithm == Algorithm::cmaes ? ga::to_json(cmaes_of(s)) : ga::to_json(s.ga);
}

std::unique_ptr<ga::Optimiser> make_optimiser(const EvolutionSettings& s, const ga::Bounds& bounds, std::uint64_t seed) {
  if (s.algorithm == Algorithm::cmaes) return std::make_unique<ga::Cmaes>(cmaes_of(s), bounds, seed);
  return std::make_unique<ga::SteadyStateGa>(s.ga, bounds, seed);
}

}  // namespace

const char* to_string(Algorithm a) { return a == Algorithm::cmaes ? "cmaes" : "ssga"; }

std::optional<Algorithm> algorithm_from(const std::string& name) {
  if (name == "ssga") return Algorithm::ssga;
  if (name == "cmaes") return Algorithm::cmaes;
  return std::nullopt;
}

std::string validate(const EvolutionSettings& s) {
  if (std::string why = ga::validate(s.ga); !why.empty()) return why;
  if (std::string why = ga::validate(cmaes_of(s)); !why.empty()) return why;
  if (std::string why = validate(s.episode); !why.empty()) return why;
  if (s.runs < 1 || s.runs > 1000) return "runs must be in [1, 1000], got " + std::to_string(s.runs);
  if (std::string why = validate(s.trials); !why.empty()) return why;
  for (const std::string& drawn : drawn_settings(s.trials))
    for (const ExtraGene& gene : s.episode.genes.extra)
      if (gene.path == drawn) return "gene '" + drawn + "' is also drawn by the trials: choose one";
  if (!s.start_genome.empty()) {
    const std::size_t genes = 7 + s.episode.genes.extra.size();
    if (s.start_genome.size() != genes)
      return "start_genome has " + std::to_string(s.start_genome.size()) + " genes, the genome " + std::to_string(genes) +
             " (S1..S7 and the extra genes)";
    for (std::size_t i = 0; i < genes; ++i) {
      const double lo = i < 7 ? s.episode.genes.min : s.episode.genes.extra[i - 7].min;
      const double hi = i < 7 ? s.episode.genes.max : s.episode.genes.extra[i - 7].max;
      if (!(std::isfinite(s.start_genome[i]) && s.start_genome[i] >= lo && s.start_genome[i] <= hi))
        return "start_genome gene " + std::to_string(i + 1) + " must be in [" + std::to_string(lo) + ", " +
               std::to_string(hi) + "]";
    }
  }
  return {};
}

nlohmann::json to_json(const EvolutionSettings& s) {
  nlohmann::json cmaes = ga::to_json(s.cmaes);
  cmaes.erase("generations");  // the run length is ga.generations
  nlohmann::json out = {{"seed", std::to_string(s.seed)}, {"runs", s.runs},           {"ga", ga::to_json(s.ga)},
                        {"episode", to_json(s.episode)},    {"trials", to_json(s.trials)}};
  if (!s.start_genome.empty()) out["start_genome"] = s.start_genome;  // absent: as before it existed
  if (s.algorithm != Algorithm::ssga) {  // the SSGA's settings stay as they were before CMA-ES
    out["algorithm"] = to_string(s.algorithm);
    out["cmaes"] = cmaes;
  }
  return out;
}

std::uint64_t parse_seed(const std::string& text, const std::string& what) {
  // Digits only: no sign (std::stoull reads "-1" as 2^64 − 1), no spaces, no overflow.
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || text[0] == '+' || text[0] == '-' || error != std::errc() || end != text.data() + text.size())
    throw std::invalid_argument(what + " must be a non-negative integer below 2^64, got '" + text + "'");
  return value;
}

EvolutionSettings apply_config(EvolutionSettings base, const nlohmann::json& config) {
  if (!config.is_object()) throw std::invalid_argument("the config must be a JSON object");
  for (const auto& [key, value] : config.items()) {
    if (key == "seed") {
      if (value.is_number_unsigned()) base.seed = value.get<std::uint64_t>();
      else if (value.is_string()) base.seed = parse_seed(value.get<std::string>(), "config field 'seed'");
      else throw std::invalid_argument("config field 'seed' must be a non-negative integer, got " + value.dump());
    } else if (key == "runs") {
      const bool in_range = value.is_number_unsigned()
                                ? value.get<std::uint64_t>() >= 1 && value.get<std::uint64_t>() <= 1000
                                : value.is_number_integer() && value.get<long long>() >= 1 && value.get<long long>() <= 1000;
      if (!in_range)
        throw std::invalid_argument("config field 'runs' must be an integer in [1, 1000], got " + value.dump());
      base.runs = static_cast<int>(value.get<long long>());
    } else if (key == "ga") {
      nlohmann::json merged = ga::to_json(base.ga);
      if (!value.is_object()) throw std::invalid_argument("config field 'ga' must be an object");
      for (const auto& [k, v] : value.items()) merged[k] = v;
      base.ga = ga::ga_settings_from_json(merged);
    } else if (key == "algorithm") {
      const auto algorithm = value.is_string() ? algorithm_from(value.get<std::string>()) : std::nullopt;
      if (!algorithm) throw std::invalid_argument("config field 'algorithm' must be \"ssga\" or \"cmaes\", got " + value.dump());
      base.algorithm = *algorithm;
    } else if (key == "cmaes") {
      if (!value.is_object()) throw std::invalid_argument("config field 'cmaes' must be an object");
      if (value.contains("generations"))
        throw std::invalid_argument("config field 'cmaes.generations' is not a setting: the run length is ga.generations");
      nlohmann::json merged = ga::to_json(base.cmaes);
      for (const auto& [k, v] : value.items()) merged[k] = v;
      base.cmaes = ga::cmaes_settings_from_json(merged);
    } else if (key == "episode") {
      apply_overrides(base.episode, value);
    } else if (key == "trials") {
      base.trials = apply_trials(base.trials, value);
    } else if (key == "start_genome") {
      if (!value.is_array() || value.empty() ||
          !std::all_of(value.begin(), value.end(), [](const nlohmann::json& v) { return v.is_number(); }))
        throw std::invalid_argument("config field 'start_genome' must be an array of numbers, got " + value.dump());
      base.start_genome = value.get<std::vector<double>>();
    } else {
      throw std::invalid_argument("unknown config field '" + key + "'");
    }
  }
  return base;
}

std::string checkpoint_path(const std::string& events_path) { return events_path + ".checkpoint.json"; }

Evolution::Evolution(const robot_model::RobotModel& model, EvaluationPool& pool, const EvolutionSettings& settings,
                     const std::string& events_path, std::uint64_t keep_bytes, std::uint64_t kept_hash)
    : model_(model),
      pool_(pool),
      settings_(checked(settings)),
      problem_(settings_.episode.genes),
      // A new file: the old checkpoint goes first, so no resume can pair it with the new events.
      events_(events_path, keep_bytes, kept_hash, keep_bytes == 0 ? checkpoint_path(events_path) : std::string()),
      checkpointed_bytes_(keep_bytes),
      checkpointed_hash_(kept_hash),
      start_s_(now_s()) {}

Evolution::Evolution(const robot_model::RobotModel& model, EvaluationPool& pool, const EvolutionSettings& settings,
                     const std::string& events_path)
    : Evolution(model, pool, settings, events_path, 0, kFnvOffset) {
  for (int r = 0; r < settings_.runs; ++r) {
    runs_.push_back(make_optimiser(settings_, problem_.bounds(), settings_.seed + static_cast<std::uint64_t>(r)));
    details_.emplace_back();
    events_.write({{"event", "run"},
                   {"run_id", r},
                   {"seed", std::to_string(settings_.seed + r)},
                   {"version", EROS_VERSION},
                   {"commit", EROS_GIT_COMMIT},
                   {"bullet", engine::bullet_version()},
                   {"bullet_precision", engine::bullet_precision()},
                   {"threads", pool.threads()},
                   {"host_threads", std::thread::hardware_concurrency()},
                   {"started_utc", utc_now()},
                   {"genes", genes_json(problem_)},
                   {"settings", to_json(settings_)}});
  }
  checkpointed_bytes_ = events_.bytes();
  checkpointed_hash_ = events_.hash();
}

namespace {

// The checkpoint's checksum: the fingerprint of its JSON without the checksum itself.
std::string checkpoint_checksum(nlohmann::json checkpoint) {
  checkpoint.erase("checksum");
  return hex(fnv1a(checkpoint.dump()));
}

// The fingerprint of the first `bytes` of a file, read in blocks.
std::uint64_t prefix_hash(const std::string& path, std::uint64_t bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read the events file '" + path + "'");
  std::uint64_t hash = kFnvOffset;
  std::string block(1 << 16, '\0');
  while (bytes > 0) {
    const auto want = static_cast<std::streamsize>(std::min<std::uint64_t>(bytes, block.size()));
    in.read(block.data(), want);
    if (in.gcount() != want) throw std::runtime_error("the events file '" + path + "' is shorter than its checkpoint says");
    hash = fnv1a(std::string_view(block.data(), static_cast<std::size_t>(want)), hash);
    bytes -= static_cast<std::uint64_t>(want);
  }
  return hash;
}

}  // namespace

Evolution Evolution::restart_from_run_events(const robot_model::RobotModel& model, EvaluationPool& pool,
                                             const std::string& events_path) {
  const std::string checkpoint = checkpoint_path(events_path);
  auto refuse = [&](const std::string& why) {
    return std::runtime_error("no checkpoint '" + checkpoint + "' to resume from, and " + why + "; nothing was changed");
  };
  std::vector<nlohmann::json> run_events;
  bool finished_generations = false;
  try {
    read_events(events_path, [&](const nlohmann::json& event) {
      const std::string kind = event.is_object() ? event.value("event", std::string()) : std::string();
      finished_generations = finished_generations || kind == "generation" || kind == "done";
      if (kind == "run") run_events.push_back(event);
    });
  } catch (const std::runtime_error& e) {
    throw refuse(e.what());
  }
  if (finished_generations)
    throw refuse("the events file '" + events_path + "' has finished generations (was the checkpoint removed?)");
  if (run_events.empty()) throw refuse("'" + events_path + "' holds no run event (not an eros events file?)");
  try {
    const EvolutionSettings settings = apply_config(EvolutionSettings{}, run_events.front().at("settings"));
    if (const std::string why = validate(settings); !why.empty()) throw refuse("its run event's settings: " + why);
    if (static_cast<int>(run_events.size()) > settings.runs) throw refuse("it has more run events than runs");
    for (std::size_t r = 0; r < run_events.size(); ++r)
      if (run_events[r].at("settings") != run_events.front().at("settings") ||
          run_events[r].at("seed").get<std::string>() != std::to_string(settings.seed + r))
        throw refuse("its run events disagree");
    // Killed in generation 0, before the first checkpoint: the same settings start it again,
    // and as the evolution is deterministic the finished file is an unbroken run's.
    Evolution evolution(model, pool, settings, events_path);
    evolution.restarted_ = true;
    return evolution;
  } catch (const nlohmann::json::exception& e) {
    throw refuse(std::string("its run event is not usable: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw refuse(std::string("its run event is not usable: ") + e.what());
  }
}

Evolution Evolution::resume(const robot_model::RobotModel& model, EvaluationPool& pool, const std::string& events_path) {
  const std::string path = checkpoint_path(events_path);
  std::error_code exists_error;
  if (!std::filesystem::exists(path, exists_error) && std::filesystem::exists(events_path, exists_error))
    return restart_from_run_events(model, pool, events_path);
  std::ifstream file(path);
  if (!file) throw std::runtime_error("no checkpoint '" + path + "' to resume from");
  auto refuse = [&](const std::string& why) {
    return std::runtime_error("checkpoint '" + path + "' is not usable, nothing was changed: " + why);
  };
  try {
    const nlohmann::json checkpoint = nlohmann::json::parse(file);
    if (!checkpoint.is_object()) throw refuse("it is not a JSON object");
    if (checkpoint.value("schema", -1) != kCheckpointSchema)
      throw refuse("schema " + checkpoint.value("schema", nlohmann::json(nullptr)).dump() + ", this eros reads schema " +
                   std::to_string(kCheckpointSchema));
    if (checkpoint.value("checksum", std::string()) != checkpoint_checksum(checkpoint))
      throw refuse("its checksum does not match its content (cut or edited)");
    const EvolutionSettings settings = apply_config(EvolutionSettings{}, checkpoint.at("settings"));
    if (const std::string why = validate(settings); !why.empty()) throw refuse("its settings: " + why);
    const WalkingProblem problem(settings.episode.genes);
    std::vector<std::unique_ptr<ga::Optimiser>> runs;
    for (const auto& state : checkpoint.at("runs")) runs.push_back(ga::optimiser_from_json(state));
    if (static_cast<int>(runs.size()) != settings.runs) throw refuse("its runs do not match its settings");
    for (std::size_t r = 0; r < runs.size(); ++r) {
      if (runs[r]->seed() != settings.seed + r) throw refuse("run " + std::to_string(r) + " has another seed");
      if (std::string(runs[r]->algorithm()) != to_string(settings.algorithm))
        throw refuse("run " + std::to_string(r) + " is of algorithm " + runs[r]->algorithm() + ", the evolution's is " +
                     to_string(settings.algorithm));
      if (runs[r]->to_json().at("settings") != optimiser_settings(settings) ||
          runs[r]->bounds().lower != problem.bounds().lower || runs[r]->bounds().upper != problem.bounds().upper)
        throw refuse("run " + std::to_string(r) + " has other GA settings or gene bounds than the evolution's");
    }
    std::vector<std::map<long long, nlohmann::json>> details;
    for (const auto& run : checkpoint.at("details")) {
      std::map<long long, nlohmann::json> d;
      for (const auto& [id, value] : run.items()) d[std::stoll(id)] = value;
      details.push_back(std::move(d));
    }
    if (details.size() != runs.size()) throw refuse("its details do not match its runs");
    // The events file must begin with exactly the bytes the checkpoint saw.
    if (!checkpoint.at("events_bytes").is_number_unsigned()) throw refuse("events_bytes is not a byte count");
    const auto events_bytes = checkpoint.at("events_bytes").get<std::uint64_t>();
    std::error_code error;
    const auto size = std::filesystem::file_size(events_path, error);
    if (error) throw refuse("cannot read the events file '" + events_path + "': " + error.message());
    if (events_bytes == 0 || events_bytes > size)
      throw refuse("it records " + std::to_string(events_bytes) + " bytes of events, the file '" + events_path + "' has " +
                   std::to_string(size));
    const std::uint64_t kept_hash = prefix_hash(events_path, events_bytes);
    if (hex(kept_hash) != checkpoint.at("events_fnv1a").get<std::string>())
      throw refuse("the events file '" + events_path + "' does not begin with the events it recorded (another run's "
                   "checkpoint, or an edited file)");
    // Verified: now the events file may be cut back to the checkpoint.
    Evolution evolution(model, pool, settings, events_path, events_bytes, kept_hash);
    evolution.runs_ = std::move(runs);
    evolution.details_ = std::move(details);
    return evolution;
  } catch (const nlohmann::json::exception& e) {
    throw refuse(e.what());
  } catch (const std::invalid_argument& e) {
    throw refuse(e.what());
  } catch (const std::out_of_range& e) {
    throw refuse(e.what());
  }
}

double Evolution::elapsed_s() const { return now_s() - start_s_; }

void Evolution::save_checkpoint() {
  nlohmann::json runs = nlohmann::json::array(), details = nlohmann::json::array();
  for (const auto& r : runs_) runs.push_back(r->to_json());
  for (const auto& d : details_) {
    nlohmann::json run = nlohmann::json::object();
    for (const auto& [id, value] : d) run[std::to_string(id)] = value;
    details.push_back(run);
  }
  nlohmann::json checkpoint = {{"schema", kCheckpointSchema},
                               {"events_bytes", events_.bytes()},
                               {"events_fnv1a", hex(events_.hash())},
                               {"settings", to_json(settings_)},
                               {"runs", runs},
                               {"details", details}};
  checkpoint["checksum"] = checkpoint_checksum(checkpoint);
  // Temp file + rename: a reader (or a resume after SIGKILL) sees the old or the new one, whole.
  const std::string path = checkpoint_path(events_.path());
  const std::string temp = path + ".tmp";
  std::error_code error;
  std::string why;
  {
    std::ofstream out(temp, std::ios::trunc);
    out << checkpoint.dump() << '\n';
    out.close();
    if (!out) why = std::strerror(errno);
  }
  if (why.empty()) {
    std::filesystem::rename(temp, path, error);
    if (error) why = error.message();
  }
  if (why.empty()) {
    checkpointed_bytes_ = events_.bytes();
    checkpointed_hash_ = events_.hash();
    return;
  }
  // A full disk, say. The previous checkpoint stays as it was, and the events it does not
  // cover go, so that --resume finds the two agreeing.
  std::filesystem::remove(temp, error);
  events_.cut_to(checkpointed_bytes_, checkpointed_hash_);
  throw std::runtime_error("cannot write the checkpoint '" + path + "' (" + why + "); the events file now ends where " +
                           "the last checkpoint (before the first one: the run events) ends, and --resume continues " +
                           "from there once the cause is fixed");
}

void Evolution::evaluate_and_record(const std::vector<int>& run_ids,
                                    const std::vector<std::vector<std::vector<double>>>& genomes,
                                    std::vector<std::vector<double>>& fitness) {
  struct Slot {
    std::size_t r;  ///< position in run_ids
    std::size_t k;  ///< offspring number
    long long index;
    std::uint64_t seed;  ///< the individual's seed, derived from (run seed, index), logged for replay
    std::size_t first_job = 0;  ///< its trials are jobs [first_job, first_job + trials.size())
    std::vector<Trial> trials;  ///< empty: the paper's single evaluation on the episode settings
  };
  const bool single = is_single(settings_.trials);
  std::vector<EvaluationJob> jobs;
  std::vector<Slot> slots;
  for (std::size_t r = 0; r < run_ids.size(); ++r) {
    const ga::Optimiser& run = *runs_[run_ids[r]];
    for (std::size_t k = 0; k < genomes[r].size(); ++k) {
      const long long index = run.evaluations() + static_cast<long long>(k);
      Slot slot{r, k, index, ga::derive_seed(run.seed(), static_cast<std::uint64_t>(index)), 0, {}};
      if (!single) {
        const int generation = run.initialised() ? run.generation() + 1 : 0;
        slot.trials = make_trials(settings_.episode, settings_.trials,
                                  trial_base_seed(settings_.trials, run.seed(), slot.seed, generation), generation);
      }
      slots.push_back(std::move(slot));
    }
  }
  // The jobs point at the trials' settings: fill them once the slots no longer move.
  for (Slot& slot : slots) {
    slot.first_job = jobs.size();
    if (single) {
      jobs.push_back({genomes[slot.r][slot.k], &settings_.episode});
    } else {
      for (const Trial& trial : slot.trials) jobs.push_back({genomes[slot.r][slot.k], &trial.episode});
    }
  }
  const std::vector<EvaluationOutcome> outcomes = pool_.evaluate(jobs);
  evaluations_this_process_ += static_cast<long long>(jobs.size());
  fitness.assign(run_ids.size(), {});
  for (std::size_t r = 0; r < run_ids.size(); ++r) fitness[r].resize(genomes[r].size());
  // Written in run and offspring order, whatever order the threads finished in.
  for (const Slot& slot : slots) {
    const int run_id = run_ids[slot.r];
    EpisodeResult result;
    double wall_ms = 0;
    nlohmann::json trial_events = nlohmann::json::array();
    if (single) {
      result = outcomes[slot.first_job].result;
      wall_ms = outcomes[slot.first_job].wall_ms;
    } else {
      std::vector<EpisodeResult> results;
      for (std::size_t t = 0; t < slot.trials.size(); ++t) {
        const EvaluationOutcome& o = outcomes[slot.first_job + t];
        results.push_back(o.result);
        wall_ms += o.wall_ms;
        nlohmann::json trial = {{"trial", t}, {"seed", std::to_string(slot.trials[t].seed)},
                                {"conditions", slot.trials[t].conditions}};
        trial.update(result_fields(o.result));
        trial.erase("genome");
        trial["wall_ms"] = o.wall_ms;
        trial_events.push_back(std::move(trial));
      }
      result = aggregate(results, settings_.trials.aggregate);
    }
    fitness[slot.r][slot.k] = result.fitness.total;
    nlohmann::json event = {{"event", "evaluation"},
                            {"run_id", run_id},
                            {"generation", runs_[run_id]->initialised() ? runs_[run_id]->generation() + 1 : 0},
                            {"index", slot.index},
                            {"seed", std::to_string(slot.seed)}};
    event.update(result_fields(result));
    event["genome"] = genomes[slot.r][slot.k];
    if (!single) {
      event["aggregate"] = to_string(settings_.trials.aggregate);
      event["trials"] = std::move(trial_events);
    }
    event["wall_ms"] = wall_ms;
    details_[run_id][slot.index] = {{"fitness", event["fitness"]},
                                    {"distance_m", result.distance_m},
                                    {"fell", result.fell}};
    events_.write(event);
  }
}

void Evolution::reevaluate_survivors(const std::vector<int>& run_ids) {
  struct Entry {
    int run_id;
    ga::Individual who;
    std::vector<Trial> trials;
    std::size_t first_job = 0;
  };
  std::vector<Entry> entries;
  for (const int r : run_ids) {
    const ga::Optimiser& run = *runs_[r];
    const int generation = run.generation() + 1;  // the generation its offspring are about to meet
    const std::uint64_t base = trial_base_seed(settings_.trials, run.seed(), 0, generation);
    for (const ga::Individual& who : run.survivors())
      entries.push_back({r, who, make_trials(settings_.episode, settings_.trials, base, generation)});
  }
  std::vector<EvaluationJob> jobs;  // pointing at the trials' settings once `entries` no longer moves
  for (Entry& e : entries) {
    e.first_job = jobs.size();
    for (const Trial& trial : e.trials) jobs.push_back({e.who.genome, &trial.episode});
  }
  if (jobs.empty()) return;
  const std::vector<EvaluationOutcome> outcomes = pool_.evaluate(jobs);
  evaluations_this_process_ += static_cast<long long>(jobs.size());
  std::map<int, std::vector<double>> fitness;
  for (const Entry& e : entries) {
    std::vector<EpisodeResult> results;
    for (std::size_t t = 0; t < e.trials.size(); ++t) results.push_back(outcomes[e.first_job + t].result);
    const EpisodeResult result = aggregate(results, settings_.trials.aggregate);
    fitness[e.run_id].push_back(result.fitness.total);
    nlohmann::json event = {{"event", "reevaluation"},
                            {"run_id", e.run_id},
                            {"generation", runs_[e.run_id]->generation() + 1},
                            {"id", e.who.id}};
    event.update(result_fields(result));
    event["aggregate"] = to_string(settings_.trials.aggregate);
    details_[e.run_id][e.who.id] = {{"fitness", event["fitness"]}, {"distance_m", result.distance_m}, {"fell", result.fell}};
    events_.write(event);
  }
  for (auto& [run_id, values] : fitness) runs_[run_id]->reassess(values);
}

void Evolution::write_generation(int run_id, int replaced) {
  const ga::Optimiser& run = *runs_[run_id];
  // Keep details only for the individuals the optimiser holds.
  std::map<long long, nlohmann::json> kept;
  for (const ga::Individual& i : run.members()) kept[i.id] = details_[run_id].at(i.id);
  details_[run_id] = std::move(kept);
  const ga::Individual& best = run.best();
  const nlohmann::json& d = details_[run_id].at(best.id);
  events_.write({{"event", "generation"},
                 {"run_id", run_id},
                 {"generation", run.generation()},
                 {"evaluations", run.evaluations()},
                 {"replaced", replaced},
                 {"best_fitness", d.at("fitness")},
                 {"best_genome", best.genome},
                 {"best_id", best.id},
                 {"best_distance_m", d.at("distance_m")},
                 {"best_fell", d.at("fell")},
                 {"mean_fitness", run.mean_fitness()},
                 {"wall_s", elapsed_s()},
                 {"evaluations_per_s", static_cast<double>(evaluations_this_process_) / std::max(1e-9, elapsed_s())}});
}

void Evolution::write_done(int run_id, EvolutionStatus status) {
  const ga::Optimiser& run = *runs_[run_id];
  nlohmann::json event = {{"event", "done"},
                          {"run_id", run_id},
                          {"status", status == EvolutionStatus::finished ? "finished" : "interrupted"},
                          {"generations", run.generation()},
                          {"evaluations", run.evaluations()},
                          {"wall_s", elapsed_s()}};
  if (run.initialised()) {
    event["best_genome"] = run.best().genome;
    event["best_fitness"] = details_[run_id].at(run.best().id).at("fitness");
  }
  events_.write(event);
}

EvolutionStatus Evolution::run(const std::atomic<bool>* stop,
                               const std::function<void(const EvolutionProgress&)>& progress) {
  auto stopped = [&] { return stop != nullptr && stop->load(); };
  auto report = [&] {
    if (!progress) return;
    EvolutionProgress p;
    p.generation = settings_.ga.generations;
    p.best_fitness = 1e300;
    double mean_sum = 0;
    int initialised = 0;
    for (std::size_t r = 0; r < runs_.size(); ++r) {
      const ga::Optimiser& run = *runs_[r];
      if (!run.finished()) p.generation = std::min(p.generation, run.generation());
      if (!run.initialised()) continue;
      ++initialised;
      mean_sum += run.mean_fitness();
      if (run.best().fitness < p.best_fitness) {
        p.best_fitness = run.best().fitness;
        p.best_distance_m = details_[r].at(run.best().id).at("distance_m").get<double>();
      }
    }
    p.mean_fitness = initialised > 0 ? mean_sum / initialised : 0.0;
    p.generations = settings_.ga.generations;
    p.evaluations = evaluations_this_process_;
    p.elapsed_s = elapsed_s();
    progress(p);
  };

  std::vector<int> pending;
  for (int r = 0; r < static_cast<int>(runs_.size()); ++r)
    if (!runs_[r]->initialised()) pending.push_back(r);
  if (!pending.empty()) {
    std::vector<std::vector<std::vector<double>>> genomes;
    for (int r : pending)
      genomes.push_back(settings_.start_genome.empty() ? runs_[r]->initial_genomes()
                                                       : runs_[r]->initial_genomes_from(settings_.start_genome));
    std::vector<std::vector<double>> fitness;
    evaluate_and_record(pending, genomes, fitness);
    for (std::size_t i = 0; i < pending.size(); ++i) {
      runs_[pending[i]]->set_initial(genomes[i], fitness[i]);
      write_generation(pending[i], 0);
    }
    save_checkpoint();
    report();
  }

  for (;;) {
    std::vector<int> active;
    for (int r = 0; r < static_cast<int>(runs_.size()); ++r)
      if (!runs_[r]->finished()) active.push_back(r);
    if (active.empty()) break;
    if (stopped()) {
      for (int r : active) write_done(r, EvolutionStatus::interrupted);
      return EvolutionStatus::interrupted;
    }
    if (settings_.trials.reevaluate_survivors) reevaluate_survivors(active);
    std::vector<std::vector<std::vector<double>>> offspring;
    for (int r : active) offspring.push_back(runs_[r]->make_offspring());
    std::vector<std::vector<double>> fitness;
    evaluate_and_record(active, offspring, fitness);
    for (std::size_t i = 0; i < active.size(); ++i) {
      const int replaced = runs_[active[i]]->insert(offspring[i], fitness[i]);
      write_generation(active[i], replaced);
    }
    save_checkpoint();
    report();
  }
  for (int r = 0; r < static_cast<int>(runs_.size()); ++r) write_done(r, EvolutionStatus::finished);
  return EvolutionStatus::finished;
}

}  // namespace eros::evaluator
