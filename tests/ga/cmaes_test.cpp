// CMA-ES on the standard test functions, against known convergence behaviour, and its
// state: the same seed gives the same bits, and a run checkpointed and restored every
// generation equals an unbroken one.

#include "ga/cmaes.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include <catch2/catch.hpp>

using eros::ga::Bounds;
using eros::ga::Cmaes;
using eros::ga::CmaesSettings;

namespace {

using Function = std::function<double(const std::vector<double>&)>;
constexpr int kDimension = 10;

double sphere(const std::vector<double>& x) {
  double f = 0;
  for (double v : x) f += v * v;
  return f;
}

double rosenbrock(const std::vector<double>& x) {
  double f = 0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i)
    f += 100 * (x[i + 1] - x[i] * x[i]) * (x[i + 1] - x[i] * x[i]) + (1 - x[i]) * (1 - x[i]);
  return f;
}

// The ellipsoid Σ 10^(6 i/(n−1)) z_i² (condition 10⁶) of z = R x, R a fixed rotation: a
// product of Givens rotations by fixed angles in every plane (i, j), so no axis is special.
double rotated_ellipsoid(const std::vector<double>& x) {
  std::vector<double> z = x;
  for (std::size_t i = 0; i < z.size(); ++i)
    for (std::size_t j = i + 1; j < z.size(); ++j) {
      const double angle = 0.3 + 0.1 * static_cast<double>(i + 2 * j);
      const double a = z[i], b = z[j];
      z[i] = std::cos(angle) * a - std::sin(angle) * b;
      z[j] = std::sin(angle) * a + std::cos(angle) * b;
    }
  double f = 0;
  for (std::size_t i = 0; i < z.size(); ++i) f += std::pow(1e6, static_cast<double>(i) / (z.size() - 1.0)) * z[i] * z[i];
  return f;
}

Bounds box(double half_width) {
  return {std::vector<double>(kDimension, -half_width), std::vector<double>(kDimension, half_width)};
}

std::vector<double> evaluate(const Function& f, const std::vector<std::vector<double>>& genomes) {
  std::vector<double> values;
  for (const auto& g : genomes) values.push_back(f(g));
  return values;
}

// Evaluations until the best is below `target` (λ = 10, σ0 = 0.3 of the range), or -1.
long long evaluations_to(const Function& f, double target, std::uint64_t seed, long long budget) {
  CmaesSettings s;
  s.population = 10;
  s.generations = static_cast<int>(budget / 10);
  Cmaes es(s, box(5), seed);
  const auto first = es.initial_genomes();
  es.set_initial(first, evaluate(f, first));
  while (!es.finished()) {
    if (es.best().fitness < target) return es.evaluations();
    const auto batch = es.make_offspring();
    es.insert(batch, evaluate(f, batch));
  }
  return es.best().fitness < target ? es.evaluations() : -1;
}

long long median_over_seeds(const Function& f, double target, long long budget) {
  std::vector<long long> counts;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const long long n = evaluations_to(f, target, seed, budget);
    counts.push_back(n < 0 ? budget * 10 : n);  // a failure counts as far beyond the budget
  }
  std::sort(counts.begin(), counts.end());
  return counts[2];
}

}  // namespace

TEST_CASE("cmaes: the default parameters are the tutorial's") {
  Cmaes es(CmaesSettings{}, box(1), 1);
  CHECK(es.lambda() == 4 + static_cast<int>(std::floor(3 * std::log(10.0))));  // 10 for n = 10
  CHECK(es.sigma() == 0.3);
}

TEST_CASE("cmaes: sphere, Rosenbrock and a rotated ellipsoid in 10-D converge in the known number of evaluations") {
  const long long sphere_n = median_over_seeds(sphere, 1e-8, 20000);
  const long long rosenbrock_n = median_over_seeds(rosenbrock, 1e-6, 60000);
  const long long ellipsoid_n = median_over_seeds(rotated_ellipsoid, 1e-8, 60000);
  INFO("evaluations (median of 5 seeds): sphere " << sphere_n << ", Rosenbrock " << rosenbrock_n << ", rotated ellipsoid "
                                                  << ellipsoid_n);
  // Measured: 1450, 6140, 6010; pagmo 2.18's cmaes with the same λ, σ0 and box (docs/evolution.md):
  // 1467, 5698, 5861. The bars leave 30 % for another compiler's rounding.
  CHECK(sphere_n <= 1900);
  CHECK(rosenbrock_n <= 8000);
  CHECK(ellipsoid_n <= 8000);
}

TEST_CASE("cmaes: a run checkpointed and restored every generation equals an unbroken one, bit for bit") {
  CmaesSettings s;
  s.generations = 60;
  auto unbroken = [&](std::uint64_t seed) {
    Cmaes es(s, box(5), seed);
    const auto first = es.initial_genomes();
    es.set_initial(first, evaluate(rosenbrock, first));
    while (!es.finished()) {
      const auto batch = es.make_offspring();
      es.insert(batch, evaluate(rosenbrock, batch));
    }
    return es.to_json();
  };
  const nlohmann::json reference = unbroken(7);
  CHECK(unbroken(7) == reference);
  CHECK(unbroken(8) != reference);
  Cmaes es(s, box(5), 7);
  const auto first = es.initial_genomes();
  const std::vector<double> first_values = evaluate(rosenbrock, first);
  es.set_initial(first, first_values);
  while (!es.finished()) {
    // Through text, as a checkpoint file holds it.
    Cmaes restored = Cmaes::from_json(nlohmann::json::parse(es.to_json().dump()));
    const auto batch = restored.make_offspring();
    restored.insert(batch, evaluate(rosenbrock, batch));
    es = restored;
  }
  CHECK(es.to_json() == reference);
  CHECK(es.evaluations() == 10 * 61);
  CHECK(es.best().fitness < *std::min_element(first_values.begin(), first_values.end()) / 100);
}

TEST_CASE("cmaes: a sample outside the box is mirrored into it, and every genome stays within the bounds") {
  CmaesSettings s;
  s.sigma0 = 1.0;  // wide: many samples leave the unit cube
  s.population = 50;
  Cmaes es(s, {{0, -1}, {1, 3}}, 3);
  const auto batch = es.initial_genomes();
  for (const auto& g : batch) {
    CHECK(g[0] >= 0);
    CHECK(g[0] <= 1);
    CHECK(g[1] >= -1);
    CHECK(g[1] <= 3);
  }
}

TEST_CASE("cmaes: a corrupt state is refused, naming what is wrong") {
  CmaesSettings s;
  s.generations = 5;
  Cmaes es(s, box(5), 2);
  const auto first = es.initial_genomes();
  es.set_initial(first, evaluate(sphere, first));
  const nlohmann::json good = es.to_json();
  CHECK_NOTHROW(Cmaes::from_json(good));
  auto edited = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json j = good;
    edit(j);
    return j;
  };
  const std::vector<std::pair<nlohmann::json, std::string>> cases = {
      {edited([](nlohmann::json& j) { j["sigma"] = -1; }), "sigma must be in (0, 10]"},
      {edited([](nlohmann::json& j) { j["c"][1] = 5.0; }), "c is not symmetric"},
      {edited([](nlohmann::json& j) { j["c"][0] = -3.0; }), "not positive definite"},
      {edited([](nlohmann::json& j) { j["mean"].erase(0); }), "mean has the wrong size"},
      {edited([](nlohmann::json& j) { j["evaluations"] = 11; }), "evaluations 11 do not match generation 0"},
      {edited([](nlohmann::json& j) { j["generation"] = 6; }), "generation 6 is outside [0, 5]"},
      {edited([](nlohmann::json& j) { j["last"].erase(0); }), "the last batch holds 9 individuals"},
      {edited([](nlohmann::json& j) { j["best"]["genome"][0] = 9.0; }), "outside its bounds"},
      {edited([](nlohmann::json& j) { j["random_state"] = {"0", "0", "0", "0"}; }), "all zero"},
      {edited([](nlohmann::json& j) { j["settings"]["sigma0"] = 2; }), "sigma0 must be in (0, 1]"},
      {edited([](nlohmann::json& j) { j.erase("p_c"); }), "CMA-ES state"},
  };
  for (const auto& [state, says] : cases) {
    INFO(says);
    CHECK_THROWS_WITH(Cmaes::from_json(state), Catch::Contains(says));
  }
}
