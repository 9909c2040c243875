#pragma once
// The paper's steady-state GA (Sect. 3.2, Table 4, Fig. 5): a population of real-coded
// genomes; each generation makes λ offspring by selection, crossover and mutation, and
// each offspring replaces the worst individual when it is better (λ = 1 is the paper).
// Operators (the paper's are in an unavailable earlier paper):
//   parent selection: binary tournament (two distinct random individuals, the fitter wins);
//   crossover: BLX-α (Eshelman & Schaffer 1993), α = 0.5, each gene uniform in the
//     parents' interval widened by α times its length on both sides;
//   mutation: per gene with probability 1/7, add N(0, σ²), σ = 0.1 (upper − lower) of that gene;
//   genes are clamped to their bounds.
// The GA knows genomes as plain vectors within bounds and fitness values (lower is better),
// not physics: what a genome means, and its bounds, come from the problem that uses it.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ga/optimiser.hpp"
#include "ga/random.hpp"

namespace eros::ga {

struct GaSettings {
  int population = 16;          ///< Table 4
  int generations = 500;        ///< Table 4
  int offspring = 1;            ///< λ per generation; 1 is the paper's SSGA
  double blx_alpha = 0.5;
  double mutation_rate = 1.0 / 7;        ///< per gene
  double mutation_sigma_fraction = 0.1;  ///< σ as a fraction of h_max − h_min
};

std::string validate(const GaSettings& settings);
nlohmann::json to_json(const GaSettings& settings);
GaSettings ga_settings_from_json(const nlohmann::json& j);  ///< throws std::invalid_argument naming a bad field

class SteadyStateGa final : public Optimiser {
 public:
  SteadyStateGa(const GaSettings& settings, const Bounds& bounds, std::uint64_t seed);

  const char* algorithm() const override { return "ssga"; }
  const GaSettings& settings() const { return settings_; }
  const Bounds& bounds() const override { return bounds_; }
  std::uint64_t seed() const override { return seed_; }
  int generation() const override { return generation_; }  ///< 0 until the initial population is in
  int generations() const override { return settings_.generations; }
  long long evaluations() const override { return evaluations_; }
  int batch_size() const override { return settings_.offspring; }
  const std::vector<Individual>& population() const { return population_; }
  const Individual& best() const override;
  std::vector<Individual> members() const override { return population_; }
  double mean_fitness() const override;
  bool initialised() const override { return !population_.empty(); }

  /// The random initial population, uniform within the bounds.
  std::vector<std::vector<double>> initial_genomes() override;
  std::vector<std::vector<double>> initial_genomes_from(const std::vector<double>& start) override;
  void set_initial(const std::vector<std::vector<double>>& genomes, const std::vector<double>& fitness) override;

  /// λ offspring from the run's own stream.
  std::vector<std::vector<double>> make_offspring() override;
  /// Inserts them in offspring order; counts one generation. Returns how many replaced.
  int insert(const std::vector<std::vector<double>>& offspring, const std::vector<double>& fitness) override;

  std::vector<Individual> survivors() const override { return population_; }
  void reassess(const std::vector<double>& fitness) override;

  /// The whole state (settings, bounds, population, generation, stream), for checkpoints.
  nlohmann::json to_json() const override;
  static SteadyStateGa from_json(const nlohmann::json& state);
  std::unique_ptr<Optimiser> clone() const override { return std::make_unique<SteadyStateGa>(*this); }

 private:
  int tournament();
  GaSettings settings_;
  Bounds bounds_;
  std::uint64_t seed_;
  Random random_;
  std::vector<Individual> population_;
  int generation_ = 0;
  long long evaluations_ = 0;
};

}  // namespace eros::ga
