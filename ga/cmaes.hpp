#pragma once
// CMA-ES, the covariance matrix adaptation evolution strategy: (μ/μ_w, λ) with rank-one
// and rank-μ updates and cumulative step-size adaptation, with the default parameters of
// Hansen, "The CMA Evolution Strategy: A Tutorial" (arXiv:1604.00772, 2016), Table 1.
// It works in the unit cube: gene i is lower_i + (upper_i − lower_i)·y_i, so genes of very
// different ranges start equally scaled. A sample outside the cube is mirrored back in
// (reflection at the faces), and the update uses the mirrored point, so what is evaluated
// is what is learned from. Written on Eigen, not taken from pagmo (docs/evolution.md says why).

#include <Eigen/Dense>

#include "ga/optimiser.hpp"
#include "ga/random.hpp"

namespace eros::ga {

struct CmaesSettings {
  int population = 0;       ///< λ; 0: the default 4 + ⌊3 ln n⌋
  int generations = 500;    ///< after the first batch
  double sigma0 = 0.3;      ///< initial step size, as a fraction of every gene's range
};

std::string validate(const CmaesSettings& settings);
nlohmann::json to_json(const CmaesSettings& settings);
CmaesSettings cmaes_settings_from_json(const nlohmann::json& j);  ///< throws std::invalid_argument naming a bad field

class Cmaes final : public Optimiser {
 public:
  Cmaes(const CmaesSettings& settings, const Bounds& bounds, std::uint64_t seed);

  const char* algorithm() const override { return "cmaes"; }
  const CmaesSettings& settings() const { return settings_; }
  int lambda() const { return lambda_; }
  const Bounds& bounds() const override { return bounds_; }
  std::uint64_t seed() const override { return seed_; }
  int generation() const override { return generation_; }
  int generations() const override { return settings_.generations; }
  long long evaluations() const override { return evaluations_; }
  int batch_size() const override { return lambda_; }
  bool initialised() const override { return !last_.empty(); }
  const Individual& best() const override;
  std::vector<Individual> members() const override;
  double mean_fitness() const override;
  double sigma() const { return sigma_; }
  /// The distribution's mean, in gene units.
  std::vector<double> mean() const;

  /// The first batch: λ samples around a random mean (uniform in the bounds).
  std::vector<std::vector<double>> initial_genomes() override;
  std::vector<std::vector<double>> initial_genomes_from(const std::vector<double>& start) override;
  void set_initial(const std::vector<std::vector<double>>& genomes, const std::vector<double>& fitness) override;
  std::vector<std::vector<double>> make_offspring() override;
  int insert(const std::vector<std::vector<double>>& offspring, const std::vector<double>& fitness) override;

  nlohmann::json to_json() const override;
  static Cmaes from_json(const nlohmann::json& state);
  std::unique_ptr<Optimiser> clone() const override { return std::make_unique<Cmaes>(*this); }

 private:
  std::vector<std::vector<double>> sample();
  void update(const std::vector<std::vector<double>>& genomes, const std::vector<double>& fitness);
  void decompose();  ///< B and D from C

  CmaesSettings settings_;
  Bounds bounds_;
  std::uint64_t seed_;
  Random random_;
  int lambda_, mu_;
  Eigen::VectorXd weights_;
  double mu_eff_, c_sigma_, d_sigma_, c_c_, c_1_, c_mu_, chi_n_;
  // The state (unit-cube coordinates).
  Eigen::VectorXd mean_, p_sigma_, p_c_;
  Eigen::MatrixXd c_;
  double sigma_;
  Eigen::MatrixXd b_;    ///< eigenvectors of C
  Eigen::VectorXd d_;    ///< square roots of its eigenvalues
  std::vector<Individual> last_;  ///< the last batch, as evaluated
  Individual best_;
  int generation_ = 0;
  long long evaluations_ = 0;
};

}  // namespace eros::ga
