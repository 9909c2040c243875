#include "robot_model/cpg/cpg_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

namespace eros::cpg {

double crossing_frequency(const std::vector<double>& samples, double sample_period_s) {
  if (samples.size() < 3) return 0;
  const double mean = std::accumulate(samples.begin(), samples.end(), 0.0) / static_cast<double>(samples.size());
  std::vector<double> crossings;  // interpolated times of upward crossings
  for (std::size_t i = 1; i < samples.size(); ++i) {
    const double a = samples[i - 1] - mean, b = samples[i] - mean;
    if (a < 0 && b >= 0) crossings.push_back((static_cast<double>(i - 1) + a / (a - b)) * sample_period_s);
  }
  if (crossings.size() < 3) return 0;
  return static_cast<double>(crossings.size() - 1) / (crossings.back() - crossings.front());
}

double phase_lag_deg(const std::vector<double>& a, const std::vector<double>& b, double f_hz, double dt) {
  if (a.size() != b.size() || a.empty()) throw std::invalid_argument("phase_lag_deg: signals of unequal or zero length");
  const double n = static_cast<double>(a.size());
  const double mean_a = std::accumulate(a.begin(), a.end(), 0.0) / n;
  const double mean_b = std::accumulate(b.begin(), b.end(), 0.0) / n;
  double ca = 0, sa = 0, cb = 0, sb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double w = 2 * std::numbers::pi * f_hz * static_cast<double>(i) * dt;
    ca += (a[i] - mean_a) * std::cos(w), sa += (a[i] - mean_a) * std::sin(w);
    cb += (b[i] - mean_b) * std::cos(w), sb += (b[i] - mean_b) * std::sin(w);
  }
  // atan2(Σ x sin, Σ x cos) of sin(ωt + φ) is 90° − φ, so the lag φa − φb is their difference b − a.
  const double lag = (std::atan2(sb, cb) - std::atan2(sa, ca)) * 180 / std::numbers::pi;
  return std::fmod(std::fmod(lag, 360) + 360, 360);
}

double phase_distance_deg(double a_deg, double b_deg) {
  const double d = std::fmod(std::abs(a_deg - b_deg), 360);
  return std::min(d, 360 - d);
}

CpgOscillation analyse_cpg(const MatsuokaNetwork& network, const SynapseWeights& genome, double seconds, double h_s,
                           double min_amplitude) {
  MatsuokaState state(network, genome);
  const long long steps = std::llround(seconds / h_s);
  const int joints = network.neurons() / 2;
  std::vector<std::vector<double>> theta(joints);
  for (std::vector<double>& t : theta) t.reserve(static_cast<std::size_t>(std::max(0LL, steps - steps / 2)));
  for (long long s = 0; s < steps; ++s) {
    state.step(h_s);
    if (!state.finite()) return {};
    if (s >= steps / 2)
      for (int n = 1; n <= joints; ++n) theta[n - 1].push_back(state.joint_signal(n));
  }
  CpgOscillation out;
  out.min_amplitude = 1e9;
  for (int n = 0; n < joints && n < kCpgJoints; ++n) {
    const auto [lo, hi] = std::minmax_element(theta[n].begin(), theta[n].end());
    out.amplitude[n] = (*hi - *lo) / 2;
    out.min_amplitude = std::min(out.min_amplitude, out.amplitude[n]);
  }
  out.frequency_hz = crossing_frequency(theta[0], h_s);
  // Steady: the two halves of the analysed window have the same frequency (no drift, no 1:2 lock-in).
  const std::size_t half = theta[0].size() / 2;
  const double first = crossing_frequency({theta[0].begin(), theta[0].begin() + half}, h_s);
  const double second = crossing_frequency({theta[0].begin() + half, theta[0].end()}, h_s);
  out.oscillates = out.min_amplitude > min_amplitude && out.frequency_hz > 0 && first > 0 &&
                   std::abs(first - second) < 0.05 * out.frequency_hz;
  return out;
}

}  // namespace eros::cpg
