#pragma once
// Free-running analysis of a CPG (no body): does it oscillate, at what frequency, with
// what amplitude and phases. Used by `eros eval` and the landscape survey.

#include <array>
#include <vector>

#include "robot_model/cpg/matsuoka_network.hpp"

namespace eros::cpg {

struct CpgOscillation {
  bool oscillates = false;       ///< every joint signal swings (half peak-to-peak > threshold) at a steady period
  double frequency_hz = 0;       ///< of Θ_1 (right hip pitch), from its upward zero crossings
  double min_amplitude = 0;      ///< smallest half peak-to-peak Θ over the joints
  std::array<double, kCpgJoints> amplitude{};  ///< half peak-to-peak Θ_n, index n − 1
};

/// Runs the network alone for `seconds` with step h and analyses the last half.
CpgOscillation analyse_cpg(const MatsuokaNetwork& network, const SynapseWeights& genome, double seconds = 12.0,
                           double h_s = 0.001, double min_amplitude = 0.02);

/// Frequency (Hz) of a sampled signal from its upward crossings of its mean; 0 if fewer than 3.
double crossing_frequency(const std::vector<double>& samples, double sample_period_s);

/// How far b lags a (degrees, in [0, 360)) at frequency f, from the fundamentals of the
/// two signals with their means removed.
double phase_lag_deg(const std::vector<double>& a, const std::vector<double>& b, double f_hz, double sample_period_s);
/// The angular distance (degrees, 0..180) between two phases.
double phase_distance_deg(double a_deg, double b_deg);

}  // namespace eros::cpg
