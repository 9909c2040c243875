#pragma once
// Table 1 of the paper: which sensor feeds which joint in Eq. (11), with sign α ∈ {−1, 0, 1}.
//   θ_n = Θ_n + Σ_i Sa_i q_3,i α^n_3,i + Σ_i St_i q_2,i α^n_2,i + Σ_i Sp_i q_1,i α^n_1,i   (11)
// Rows are the 12 sensor channels in Table 2's order (St_1, St_2, Sa_1, Sa_2, Sp_1..Sp_8),
// columns the joints n = 1..14 (docs/paper.md §2). The gains q come from the SLS (the episode).

#include <array>

namespace eros::cpg {

constexpr int kFeedbackChannels = 12;

/// Channel index (0-based, Table 2 order) of the named sensors.
constexpr int kSt1 = 0, kSt2 = 1, kSa1 = 2, kSa2 = 3, kSp1 = 4;  // Sp_k is kSp1 + k − 1

/// α of channel c (0..11) for Table 1 joint n (1..14).
int table1_alpha(int channel, int joint_n);

/// The Eq. (11) correction of joint n: Σ_c sensor_c · q_c · α(c, n), with sensors and q in
/// Table 2's order.
double eq11_correction(const std::array<double, kFeedbackChannels>& sensors,
                       const std::array<double, kFeedbackChannels>& q, int joint_n);

}  // namespace eros::cpg
