#include "robot_model/cpg/matsuoka_network.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <numbers>

#include <catch2/catch.hpp>

#include "robot_model/cpg/cpg_analysis.hpp"
#include "robot_model/cpg/runge_kutta_gill.hpp"

using namespace eros::cpg;

namespace {
// The parameters of docs/paper.md §N2 (τ 0.24 s, τ′ 0.60 s); §N7–§N8 report the frequencies checked below.
MatsuokaParameters network_doc_parameters() { return {0.24, 0.60, 2.5, 1.0}; }

}  // namespace

TEST_CASE("one Matsuoka pair with textbook parameters oscillates at the frequency docs/paper.md §N7 states") {
  // Two neurons with mutual inhibition a = 1.546 (S1): docs/paper.md §N7 simulates 0.572 Hz.
  const MatsuokaNetwork pair(2, {{0, 0, 1}, {0, 1, 0}}, network_doc_parameters());
  MatsuokaState state(pair, SynapseWeights{1.546, 0, 0, 0, 0, 0, 0});
  std::vector<double> theta;
  const double h = 0.001;
  for (int i = 0; i < 40000; ++i) {
    state.step(h);
    if (i >= 20000) theta.push_back(state.output(0) - state.output(1));
  }
  CHECK(crossing_frequency(theta, h) == Approx(0.572).epsilon(0.05));
  // Below the oscillation threshold 1 + τ/τ′ = 1.4 the pair settles instead.
  MatsuokaState damped(pair, SynapseWeights{1.2, 0, 0, 0, 0, 0, 0});
  for (int i = 0; i < 40000; ++i) damped.step(h);
  CHECK(std::abs(damped.output(0) - damped.output(1)) < 1e-3);
}

TEST_CASE("the EROS network has the 62 links of docs/paper.md §N4 in seven groups") {
  const MatsuokaNetwork net = MatsuokaNetwork::eros(network_doc_parameters());
  CHECK(net.neurons() == 28);
  CHECK(net.synapses().size() == 62);
  int per_group[kWeightGroups] = {};
  for (const Synapse& s : net.synapses()) ++per_group[s.group];
  const int expected[kWeightGroups] = {8, 4, 8, 6, 8, 8, 20};
  for (int g = 0; g < kWeightGroups; ++g) CHECK(per_group[g] == expected[g]);
  // Only the server extensors E1..E4 drive clients (joints 5..14).
  for (const Synapse& s : net.synapses())
    if (s.target >= extensor(5) && s.group != 6) CHECK((s.source == extensor(1) || s.source == extensor(2) ||
                                                        s.source == extensor(3) || s.source == extensor(4)));
}

TEST_CASE("the EROS network with the paper's best genome oscillates as docs/paper.md §N8 reports") {
  const MatsuokaNetwork net = MatsuokaNetwork::eros(network_doc_parameters());
  const CpgOscillation osc = analyse_cpg(net, kPaperBestWeights, 20.0);
  CHECK(osc.oscillates);
  CHECK(osc.frequency_hz == Approx(0.948).epsilon(0.02));
  CHECK(osc.amplitude[0] == Approx(0.448).epsilon(0.05));  // hip-x R
  // Halving τ and τ′ doubles the frequency (the walking design's rhythm).
  const CpgOscillation fast = analyse_cpg(MatsuokaNetwork::eros({0.12, 0.30, 2.5, 1.0}), kPaperBestWeights, 12.0);
  CHECK(fast.frequency_hz == Approx(2 * 0.948).epsilon(0.02));
}

TEST_CASE("free-running phases: hips and knees anti-phase between legs, lateral joints in phase") {
  const MatsuokaNetwork net = MatsuokaNetwork::eros(network_doc_parameters());
  MatsuokaState state(net, kPaperBestWeights);
  const double h = 0.001;
  std::vector<std::vector<double>> theta(15);
  for (int i = 0; i < 20000; ++i) {
    state.step(h);
    if (i >= 10000)
      for (int n = 1; n <= 14; ++n) theta[n].push_back(state.joint_signal(n));
  }
  const double f = crossing_frequency(theta[1], h);
  CHECK(phase_lag_deg(theta[1], theta[3], f, h) == Approx(180).margin(5));  // hip-x R vs L
  CHECK(phase_lag_deg(theta[2], theta[4], f, h) == Approx(180).margin(5));  // knee R vs L
  CHECK(phase_lag_deg(theta[7], theta[8], f, h) == Approx(180).margin(5));  // ankle-x R vs L
  const double roll = phase_lag_deg(theta[5], theta[6], f, h);              // hip-y R vs L
  CHECK((roll < 5 || roll > 355));
}

TEST_CASE("phase lag of shifted sines, with offsets") {
  std::vector<double> a, b;
  for (int i = 0; i < 3333; ++i) {  // not a whole number of periods
    const double t = i * 0.001;
    a.push_back(0.5 + std::sin(2 * std::numbers::pi * 1.9 * t));
    b.push_back(-1.0 + 0.2 * std::sin(2 * std::numbers::pi * 1.9 * t - std::numbers::pi / 2));
  }
  CHECK(phase_lag_deg(a, b, 1.9, 0.001) == Approx(90).margin(2));
  CHECK(phase_distance_deg(350, 10) == Approx(20));
}

TEST_CASE("a genome sets each synapse to its group's weight") {
  const MatsuokaNetwork net = MatsuokaNetwork::eros(network_doc_parameters());
  // With S2..S7 = 0 the four server pairs are independent half-centres: E1 and E3 are then
  // unrelated, and the clients get no drive and stay at rest.
  MatsuokaState state(net, SynapseWeights{1.546, 0, 0, 0, 0, 0, 0});
  for (int i = 0; i < 20000; ++i) state.step(0.001);
  CHECK(std::abs(state.joint_signal(5)) < 1e-9);
  CHECK(std::abs(state.joint_signal(1)) > 0.01);
}

namespace {
// Eqs. (1)–(3) as Eigen vectors and gill_step: the form MatsuokaState had before its step
// was written out over arrays; that must give the same bits.
struct ReferenceState {
  const MatsuokaNetwork& network;
  SynapseWeights genome;
  Eigen::VectorXd z, k1, k2, k3, k4, probe;
  ReferenceState(const MatsuokaNetwork& net, const SynapseWeights& g) : network(net), genome(g) {
    const int n = net.neurons();
    z = Eigen::VectorXd::Zero(2 * n);
    z[0] = 0.1;
    for (Eigen::VectorXd* v : {&k1, &k2, &k3, &k4, &probe}) v->setZero(2 * n);
  }
  void step(double h) {
    const auto f = [this](const Eigen::VectorXd& s, Eigen::VectorXd& dz) {
      const int n = network.neurons();
      const MatsuokaParameters& p = network.parameters();
      Eigen::VectorXd inhibition = Eigen::VectorXd::Zero(n);
      for (const Synapse& syn : network.synapses())
        inhibition[syn.target] += genome[syn.group] * std::max(s[syn.source], 0.0);
      for (int i = 0; i < n; ++i) {
        const double x = s[i], v = s[n + i];
        dz[i] = (-x + p.tonic_input - inhibition[i] - p.adaptation_gain * v + 0.0) / p.tau_s;
        dz[n + i] = (-v + std::max(x, 0.0)) / p.tau_adapt_s;
      }
    };
    gill_step(z, h, f, k1, k2, k3, k4, probe);
  }
};
}  // namespace

TEST_CASE("the array step of MatsuokaState is bit-identical to gill_step on Eigen vectors") {
  const MatsuokaNetwork eros_net = MatsuokaNetwork::eros({0.12, 0.30, 2.5, 1.0});
  const MatsuokaNetwork pair(2, {{0, 0, 1}, {0, 1, 0}}, network_doc_parameters());
  for (const MatsuokaNetwork* net : {&eros_net, &pair}) {
    for (const SynapseWeights& genome : {kPaperBestWeights, SynapseWeights{1.0, 2.4, 1.1, 2.2, 1.3, 2.0, 1.5}}) {
      MatsuokaState state(*net, genome);
      ReferenceState reference(*net, genome);
      bool same = true;
      for (int step = 0; step < 3000 && same; ++step) {
        state.step(0.004);
        reference.step(0.004);
        for (int i = 0; i < net->neurons(); ++i)
          same = same && state.membrane(i) == reference.z[i] && state.adaptation(i) == reference.z[net->neurons() + i];
      }
      CHECK(same);
    }
  }
  CHECK_THROWS_AS(MatsuokaState(MatsuokaNetwork(kCpgNeurons + 1, {}, network_doc_parameters()), kPaperBestWeights),
                  std::invalid_argument);
}
