#include "robot_model/cpg/sensor_feedback.hpp"

#include <stdexcept>

namespace eros::cpg {
namespace {

// Table 1, transcribed row by row (columns: joints 1..14).
constexpr int kAlpha[kFeedbackChannels][14] = {
    /* St_1 */ {1, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 0},
    /* St_2 */ {0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 1, 0, 0, 1},
    /* Sa_1 */ {1, 0, 1, 0, 0, 0, 1, 1, 0, 0, 0, 1, 1, 0},
    /* Sa_2 */ {0, 0, 0, 0, 1, 1, 0, 0, 1, 1, 1, 0, 0, 1},
    /* Sp_1 */ {0, 0, 1, -1, 0, 0, 0, 1, 0, -1, 0, 0, 0, 0},
    /* Sp_2 */ {0, 0, 1, -1, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0},
    /* Sp_3 */ {0, 0, 1, -1, 0, 0, 0, -1, 0, 1, 0, 0, 0, 0},
    /* Sp_4 */ {0, 0, 1, -1, 0, 0, 0, -1, 0, -1, 0, 0, 0, 0},
    /* Sp_5 */ {1, -1, 0, 0, 0, 0, 1, 0, -1, 0, 0, 0, 0, 0},
    /* Sp_6 */ {1, -1, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0, 0},
    /* Sp_7 */ {1, -1, 0, 0, 0, 0, -1, 0, 1, 0, 0, 0, 0, 0},
    /* Sp_8 */ {1, -1, 0, 0, 0, 0, -1, 0, -1, 0, 0, 0, 0, 0},
};

}  // namespace

int table1_alpha(int channel, int joint_n) {
  if (channel < 0 || channel >= kFeedbackChannels || joint_n < 1 || joint_n > 14)
    throw std::out_of_range("table1_alpha: channel 0..11, joint 1..14");
  return kAlpha[channel][joint_n - 1];
}

double eq11_correction(const std::array<double, kFeedbackChannels>& sensors,
                       const std::array<double, kFeedbackChannels>& q, int joint_n) {
  double sum = 0;
  for (int c = 0; c < kFeedbackChannels; ++c) sum += sensors[c] * q[c] * table1_alpha(c, joint_n);
  return sum;
}

}  // namespace eros::cpg
