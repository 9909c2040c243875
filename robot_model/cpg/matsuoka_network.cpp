#include "robot_model/cpg/matsuoka_network.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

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
    : neurons_(network.neurons()),
      fan_in_(1),
      tau_s_(network.parameters().tau_s),
      tau_adapt_s_(network.parameters().tau_adapt_s),
      adaptation_gain_(network.parameters().adaptation_gain),
      tonic_input_(network.parameters().tonic_input) {
  const int n = neurons_;
  if (n > kMaxNeurons)
    throw std::invalid_argument("MatsuokaState: at most " + std::to_string(kMaxNeurons) + " neurons");
  std::vector<int> fan_in(n, 0);
  for (const Synapse& s : network.synapses()) fan_in_ = std::max(fan_in_, ++fan_in[s.target]);
  weights_.assign(static_cast<std::size_t>(n) * fan_in_, 0.0);
  sources_.assign(static_cast<std::size_t>(n) * fan_in_, kMaxNeurons);  // padding: the zero output
  std::fill(fan_in.begin(), fan_in.end(), 0);
  for (const Synapse& s : network.synapses()) {  // in order: each neuron's links keep theirs
    const std::size_t slot = static_cast<std::size_t>(s.target) * fan_in_ + fan_in[s.target]++;
    weights_[slot] = genome[s.group];
    sources_[slot] = s.source;
  }
  state_[0] = initial_kick;
}

bool MatsuokaState::finite() const {
  return std::all_of(state_.begin(), state_.begin() + 2 * neurons_, [](double v) { return std::isfinite(v); });
}

// One Runge–Kutta–Gill step (gill_step) of Eqs. (1)–(3) over plain arrays.
// N, D: the neuron count and fan-in when known at compile time, else 0 (read from the state).
template <int N, int D>
void MatsuokaState::advance(double h) {
  const int n = N ? N : neurons_;
  const int d = D ? D : fan_in_;
  const int size = 2 * n;
  const double tau = tau_s_, tau_adapt = tau_adapt_s_, gain = adaptation_gain_, tonic = tonic_input_;
  const double* const w = weights_.data();
  const int* const source = sources_.data();
  // Locals, so that the compiler sees that no two of them overlap.
  Vector z = state_, k1, k2, k3, k4, probe;
  std::array<double, kMaxNeurons> external = external_, inhibition;
  std::array<double, kMaxNeurons + 1> y;
  y[kMaxNeurons] = 0.0;

  // Eqs. (1)–(3): τ ẋ_i = −x_i + x0 − Σ_j w_ij y_j − b v_i + s_i;  τ′ v̇_i = −v_i + y_i;  y = max(x, 0).
  const auto derivative = [&](const Vector& at, Vector& dz) {
    for (int i = 0; i < n; ++i) y[i] = std::max(at[i], 0.0);
    for (int i = 0; i < n; ++i) {
      double sum = 0.0;
      const int first = i * d;
#pragma GCC unroll 4
      for (int k = 0; k < d; ++k) sum += w[first + k] * y[source[first + k]];
      inhibition[i] = sum;
    }
    for (int i = 0; i < n; ++i) {
      const double x = at[i], v = at[n + i];
      dz[i] = (-x + tonic - inhibition[i] - gain * v + external[i]) / tau;
      dz[n + i] = (-v + y[i]) / tau_adapt;  // y[i] is max(x, 0)
    }
  };
  gill_step(z, size, h, derivative, k1, k2, k3, k4, probe);
  std::copy(z.begin(), z.begin() + size, state_.begin());
}

void MatsuokaState::step(double h_s) {
  external_.fill(0.0);
  advance(h_s);
}

void MatsuokaState::step(double h_s, const Eigen::VectorXd& external) {
  if (external.size() != neurons_) {
    step(h_s);
    return;
  }
  std::copy(external.data(), external.data() + neurons_, external_.begin());
  advance(h_s);
}

void MatsuokaState::advance(double h_s) {
  if (neurons_ == kCpgNeurons && fan_in_ == 3)  // the EROS network: its sizes known at compile time
    advance<kCpgNeurons, 3>(h_s);
  else
    advance<0, 0>(h_s);
}

}  // namespace eros::cpg
