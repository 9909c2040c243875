#include "robot_model/cpg/matsuoka_network.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "robot_model/cpg/runge_kutta_gill.hpp"

namespace eros::cpg {

std::string validate(const MatsuokaParameters& p) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!positive(p.tau_s)) return "tau_s must be positive";
  if (!positive(p.tau_adapt_s)) return "tau_adapt_s must be positive";
  if (!(std::isfinite(p.adaptation_gain) && p.adaptation_gain >= 0)) return "adaptation_gain must be >= 0";
  if (!positive(p.tonic_input)) return "tonic_input must be positive";
  return {};
}

MatsuokaNetwork::MatsuokaNetwork(int neurons, std::vector<Synapse> synapses, const MatsuokaParameters& parameters)
    : neurons_(neurons), synapses_(std::move(synapses)), parameters_(parameters) {
  if (neurons < 1) throw std::invalid_argument("network: needs at least one neuron");
  if (const std::string why = validate(parameters); !why.empty()) throw std::invalid_argument("network: " + why);
  for (const Synapse& s : synapses_)
    if (s.group < 0 || s.group >= kWeightGroups || s.source < 0 || s.source >= neurons || s.target < 0 ||
        s.target >= neurons || s.source == s.target)
      throw std::invalid_argument("network: bad synapse");
}

MatsuokaNetwork MatsuokaNetwork::eros(const MatsuokaParameters& parameters) {
  std::vector<Synapse> s;
  auto link = [&](int group_1_based, int source, int target) { s.push_back({group_1_based - 1, source, target}); };
  auto half_centre = [&](int group, int n) {
    link(group, extensor(n), flexor(n));
    link(group, flexor(n), extensor(n));
  };
  const auto E = extensor;
  const auto F = flexor;
  // S1: half-centre inside the four server pairs (hip-x R, knee R, hip-x L, knee L).
  for (int n = 1; n <= 4; ++n) half_centre(1, n);
  // S2: left/right hip-x, like to like: the hips run in anti-phase.
  link(2, E(1), E(3)), link(2, E(3), E(1)), link(2, F(1), F(3)), link(2, F(3), F(1));
  // S3: a directed inhibitory loop hip -> knee -> hip in each leg: the knee leads by a quarter cycle.
  for (const auto& [hip, knee] : {std::pair{1, 2}, std::pair{3, 4}}) {
    link(3, E(hip), E(knee)), link(3, F(hip), F(knee)), link(3, E(knee), F(hip)), link(3, F(knee), E(hip));
  }
  // S4: servers -> ankle-x clients (7 right, 8 left).
  link(4, E(1), E(7)), link(4, E(3), F(7)), link(4, E(4), F(7));
  link(4, E(3), E(8)), link(4, E(1), F(8)), link(4, E(2), F(8));
  // S5: servers -> frontal leg clients: hip-y 5, 6 and ankle-y 9, 10, all with the same drive.
  for (int n : {5, 6, 9, 10}) link(5, E(1), E(n)), link(5, E(3), F(n));
  // S6: servers -> arms: hand-x 12 (right) follows knee R, 13 (left) knee L; hand-y 11, 14 follow the sway.
  link(6, E(2), F(12)), link(6, E(4), E(12));
  link(6, E(4), F(13)), link(6, E(2), E(13));
  for (int n : {11, 14}) link(6, E(1), E(n)), link(6, E(3), F(n));
  // S7: half-centre inside the ten client pairs.
  for (int n = 5; n <= kCpgJoints; ++n) half_centre(7, n);
  return MatsuokaNetwork(kCpgNeurons, std::move(s), parameters);
}

MatsuokaState::MatsuokaState(const MatsuokaNetwork& network, const SynapseWeights& genome, double initial_kick)
    : network_(&network) {
  const int n = network.neurons();
  for (const Synapse& s : network.synapses()) {
    weights_.push_back(genome[s.group]);
    sources_.push_back(s.source);
    targets_.push_back(s.target);
  }
  outputs_.assign(n, 0.0);
  state_ = Eigen::VectorXd::Zero(2 * n);
  state_[0] = initial_kick;
  for (Eigen::VectorXd* v : {&k1_, &k2_, &k3_, &k4_, &probe_}) v->setZero(2 * n);
  inhibition_.setZero(n);
  external_.setZero(n);
}

// Eqs. (1)–(3): τ ẋ_i = −x_i + x0 − Σ_j w_ij y_j − b v_i + s_i;  τ′ v̇_i = −v_i + y_i;  y = max(x, 0).
void MatsuokaState::derivative(const Eigen::VectorXd& z, Eigen::VectorXd& dz) {
  const int n = network_->neurons();
  const MatsuokaParameters& p = network_->parameters();
  Eigen::VectorXd& inhibition = inhibition_;
  inhibition.setZero();
  for (int i = 0; i < n; ++i) outputs_[i] = std::max(z[i], 0.0);
  const std::size_t synapses = weights_.size();
  for (std::size_t k = 0; k < synapses; ++k) inhibition[targets_[k]] += weights_[k] * outputs_[sources_[k]];
  for (int i = 0; i < n; ++i) {
    const double x = z[i], v = z[n + i];
    dz[i] = (-x + p.tonic_input - inhibition[i] - p.adaptation_gain * v + external_[i]) / p.tau_s;
    dz[n + i] = (-v + std::max(x, 0.0)) / p.tau_adapt_s;
  }
}

void MatsuokaState::step(double h_s, const Eigen::VectorXd& external) {
  if (external.size() == external_.size())
    external_ = external;
  else
    external_.setZero();
  gill_step(state_, h_s, [this](const Eigen::VectorXd& z, Eigen::VectorXd& dz) { derivative(z, dz); }, k1_, k2_, k3_,
            k4_, probe_);
}

}  // namespace eros::cpg
