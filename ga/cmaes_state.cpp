// CMA-ES's state as JSON, for checkpoints: everything that changes (mean, paths, C, σ, the
// stream, the last batch, the best), each checked on the way back in. B and D are not
// stored: they are recomputed from C, which gives the same bits as the unbroken run.

#include <stdexcept>

#include "ga/cmaes.hpp"

namespace eros::ga {
namespace {

nlohmann::json vector_json(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

Eigen::VectorXd vector_from(const nlohmann::json& j, Eigen::Index n, const char* what) {
  const auto values = j.get<std::vector<double>>();
  if (static_cast<Eigen::Index>(values.size()) != n) throw std::invalid_argument(std::string(what) + " has the wrong size");
  Eigen::VectorXd v(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isfinite(values[static_cast<std::size_t>(i)])) throw std::invalid_argument(std::string(what) + " is not finite");
    v[i] = values[static_cast<std::size_t>(i)];
  }
  return v;
}

}  // namespace

nlohmann::json Cmaes::to_json() const {
  nlohmann::json last = nlohmann::json::array();
  for (const Individual& i : last_) last.push_back(ga::to_json(i));
  const auto n = mean_.size();
  std::vector<double> c(static_cast<std::size_t>(n * n));
  for (Eigen::Index r = 0; r < n; ++r)
    for (Eigen::Index k = 0; k < n; ++k) c[static_cast<std::size_t>(r * n + k)] = c_(r, k);
  nlohmann::json state = common_state(*this, ga::to_json(settings_), random_.state());
  state.update({{"algorithm", "cmaes"},
                {"mean", vector_json(mean_)},
                {"sigma", sigma_},
                {"p_sigma", vector_json(p_sigma_)},
                {"p_c", vector_json(p_c_)},
                {"c", c},
                {"last", last},
                {"best", ga::to_json(best_)}});
  return state;
}

Cmaes Cmaes::from_json(const nlohmann::json& j) {
  try {
    Cmaes es(cmaes_settings_from_json(j.at("settings")),
             {j.at("lower").get<std::vector<double>>(), j.at("upper").get<std::vector<double>>()},
             word_from_json(j.at("seed"), "seed"));
    es.random_ = random_from_json(j.at("random_state"));
    const Counters counters = counters_from_json(j, es.settings_.generations, es.lambda_, es.lambda_);
    es.generation_ = counters.generation;
    es.evaluations_ = counters.evaluations;
    const auto n = es.mean_.size();
    es.mean_ = vector_from(j.at("mean"), n, "mean");
    es.p_sigma_ = vector_from(j.at("p_sigma"), n, "p_sigma");
    es.p_c_ = vector_from(j.at("p_c"), n, "p_c");
    const Eigen::VectorXd c = vector_from(j.at("c"), n * n, "c");
    for (Eigen::Index r = 0; r < n; ++r)
      for (Eigen::Index k = 0; k < n; ++k) es.c_(r, k) = c[r * n + k];
    if (!(es.c_ == es.c_.transpose())) throw std::invalid_argument("c is not symmetric");
    es.sigma_ = j.at("sigma").get<double>();
    if (!(es.sigma_ > 0 && es.sigma_ <= 10)) throw std::invalid_argument("sigma must be in (0, 10]");
    es.decompose();
    if (!(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(es.c_).eigenvalues().minCoeff() > 0))
      throw std::invalid_argument("c is not positive definite");
    const auto& last = j.at("last");
    if (static_cast<int>(last.size()) != es.lambda_)
      throw std::invalid_argument("the last batch holds " + std::to_string(last.size()) + " individuals, not λ = " +
                                  std::to_string(es.lambda_));
    for (const auto& i : last) es.last_.push_back(individual_from_json(i, es.bounds_, es.evaluations_));
    es.best_ = individual_from_json(j.at("best"), es.bounds_, es.evaluations_);
    return es;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(std::string("CMA-ES state: ") + e.what());
  }
}

}  // namespace eros::ga
