#include "ga/ssga.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include <catch2/catch.hpp>

using namespace eros::ga;

namespace {
// S1..S7 in [h_min, h_max] = [1, 2.5], as the walking problem gives them.
const Bounds kBounds{std::vector<double>(7, 1.0), std::vector<double>(7, 2.5)};

double sphere(const std::vector<double>& g) {
  double s = 0;
  for (double x : g) s += (x - 1.7) * (x - 1.7);
  return s;
}

// The initial population, evaluated on the sphere.
void start_on_sphere(SteadyStateGa& ga) {
  const auto initial = ga.initial_genomes();
  std::vector<double> fitness;
  for (const auto& g : initial) fitness.push_back(sphere(g));
  ga.set_initial(initial, fitness);
}
}  // namespace

TEST_CASE("the random stream is reproducible and restorable from its state") {
  Random a(42), b(42);
  for (int i = 0; i < 100; ++i) CHECK(a.next() == b.next());
  Random c = Random::from_state(a.state());
  for (int i = 0; i < 100; ++i) CHECK(a.uniform() == c.uniform());
  CHECK(Random(1).next() != Random(2).next());
  CHECK(derive_seed(1, 2) != derive_seed(1, 3));
  CHECK(derive_seed(1, 2) == derive_seed(1, 2));
}

TEST_CASE("uniform and normal draws have the right range and moments") {
  Random r(7);
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    REQUIRE(u >= 0);
    REQUIRE(u < 1);
    const double z = r.normal();
    sum += z, sum2 += z * z;
  }
  CHECK(sum / n == Approx(0).margin(0.01));
  CHECK(sum2 / n == Approx(1).epsilon(0.01));
  for (int i = 0; i < 1000; ++i) {
    const int k = r.below(5);
    REQUIRE(k >= 0);
    REQUIRE(k < 5);
  }
}

TEST_CASE("offspring stay in [h_min, h_max] and the initial population is uniform in it") {
  GaSettings s;
  SteadyStateGa ga(s, kBounds, 3);
  const auto initial = ga.initial_genomes();
  REQUIRE(initial.size() == 16);
  std::vector<double> fitness;
  for (const auto& g : initial) {
    REQUIRE(g.size() == 7);
    for (double x : g) CHECK((x >= 1.0 && x < 2.5));
    fitness.push_back(sphere(g));
  }
  ga.set_initial(initial, fitness);
  for (int i = 0; i < 200; ++i) {
    const auto children = ga.make_offspring();
    REQUIRE(children.size() == 1);
    for (double x : children[0]) CHECK((x >= 1.0 && x <= 2.5));
    ga.insert(children, {sphere(children[0])});
  }
  CHECK(ga.generation() == 200);
  CHECK(ga.evaluations() == 216);
}

TEST_CASE("an offspring replaces the worst only when it is better") {
  GaSettings s;
  s.population = 3;
  SteadyStateGa ga(s, {{1.0}, {2.5}}, 1);
  ga.set_initial({{1.0}, {2.0}, {1.5}}, {0.1, 0.9, 0.5});
  CHECK(ga.insert({{2.2}}, {0.95}) == 0);  // worse than the worst (0.9): dropped
  CHECK(ga.insert({{2.1}}, {0.3}) == 1);   // better: replaces the 0.9
  std::multiset<double> f;
  for (const auto& i : ga.population()) f.insert(i.fitness);
  CHECK(f == std::multiset<double>{0.1, 0.3, 0.5});
  CHECK(ga.best().fitness == 0.1);
}

TEST_CASE("the SSGA minimises a simple function") {
  GaSettings s;
  s.generations = 600;
  SteadyStateGa ga(s, kBounds, 11);
  start_on_sphere(ga);
  const double start = ga.best().fitness;
  while (!ga.finished()) {
    const auto children = ga.make_offspring();
    ga.insert(children, {sphere(children[0])});
  }
  CHECK(ga.best().fitness < start / 10);
  CHECK(ga.best().fitness < 0.01);
}

TEST_CASE("the GA state survives a JSON round trip and continues identically") {
  GaSettings s;
  s.offspring = 3;
  SteadyStateGa a(s, kBounds, 5);
  start_on_sphere(a);
  SteadyStateGa b = SteadyStateGa::from_json(nlohmann::json::parse(a.to_json().dump()));
  for (int i = 0; i < 20; ++i) {
    const auto ca = a.make_offspring(), cb = b.make_offspring();
    REQUIRE(ca == cb);
    std::vector<double> f;
    for (const auto& c : ca) f.push_back(sphere(c));
    a.insert(ca, f);
    b.insert(cb, f);
  }
  CHECK(a.to_json() == b.to_json());
}

TEST_CASE("GA settings are validated, with unknown fields rejected") {
  GaSettings s;
  s.population = 1;
  CHECK_THAT(validate(s), Catch::Contains("population"));
  CHECK_THROWS_WITH(ga_settings_from_json({{"popsize", 4}}), Catch::Contains("unknown ga field 'popsize'"));
  CHECK_THROWS_WITH(ga_settings_from_json({{"population", "many"}}), Catch::Contains("must be an integer"));
  CHECK(ga_settings_from_json({{"offspring", 4}}).offspring == 4);
}
