#include "rnn/elman.hpp"

#include <cmath>
#include <stdexcept>

namespace eros::rnn {
namespace {

Eigen::VectorXd sigmoid(const Eigen::VectorXd& v) { return (1.0 + (-v.array()).exp()).inverse().matrix(); }

// g′ = g (1 − g) for the sigmoid, from its value.
Eigen::VectorXd sigmoid_slope(const Eigen::VectorXd& value) {
  return (value.array() * (1.0 - value.array())).matrix();
}

// Initial weights from a seeded splitmix64 stream: the rnn folder stands alone.
class InitialWeights {
 public:
  explicit InitialWeights(std::uint64_t seed) : state_(seed) {}
  double uniform(double range) {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return range * (2.0 * static_cast<double>(z >> 11) * 0x1.0p-53 - 1.0);
  }
  Eigen::MatrixXd matrix(int rows, int cols, double range) {
    Eigen::MatrixXd m(rows, cols);
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < cols; ++c) m(r, c) = uniform(range);
    return m;
  }

 private:
  std::uint64_t state_;
};

}  // namespace

std::string validate(const ElmanSettings& s) {
  if (s.inputs < 1 || s.hidden < 1 || s.outputs < 1 || s.inputs > 10000 || s.hidden > 10000 || s.outputs > 10000)
    return "layer sizes must be in [1, 10000]";
  for (double eta : {s.eta_w, s.eta_v, s.eta_u})
    if (!(std::isfinite(eta) && eta >= 0 && eta <= 100)) return "learning rates must be in [0, 100]";
  if (!(std::isfinite(s.initial_weight_range) && s.initial_weight_range >= 0)) return "initial_weight_range must be >= 0";
  return {};
}

ElmanNetwork::ElmanNetwork(const ElmanSettings& settings) : settings_(settings) {
  if (const std::string why = validate(settings); !why.empty()) throw std::invalid_argument("elman network: " + why);
  InitialWeights init(settings.seed);
  const double r = settings.initial_weight_range;
  V_ = init.matrix(settings.hidden, settings.inputs, r);
  U_ = init.matrix(settings.hidden, settings.hidden, r);
  W_ = init.matrix(settings.outputs, settings.hidden, r);
  b_hidden_ = init.matrix(settings.hidden, 1, r);
  b_output_ = init.matrix(settings.outputs, 1, r);
  x_ = Eigen::VectorXd::Zero(settings.inputs);
  s_previous_ = s_ = ns_ = Eigen::VectorXd::Zero(settings.hidden);
  o_ = y_ = Eigen::VectorXd::Zero(settings.outputs);
}

const Eigen::VectorXd& ElmanNetwork::forward(const Eigen::VectorXd& x) {
  if (x.size() != settings_.inputs) throw std::invalid_argument("elman forward: wrong input size");
  x_ = x;
  s_previous_ = s_;
  ns_ = V_ * x_ + U_ * s_previous_ + b_hidden_;  // Eq. (12)
  s_ = sigmoid(ns_);
  o_ = W_ * s_ + b_output_;                      // Eq. (13)
  y_ = sigmoid(o_);
  return y_;
}

void ElmanNetwork::learn(const Eigen::VectorXd& desired, const Eigen::VectorXd& sensed) {
  if (desired.size() != settings_.outputs || sensed.size() != settings_.outputs)
    throw std::invalid_argument("elman learn: wrong target size");
  const Eigen::VectorXd delta_out = ((desired - sensed).array() * sigmoid_slope(y_).array()).matrix();   // Eq. (14)
  const Eigen::VectorXd delta_hidden = ((W_.transpose() * delta_out).array() * sigmoid_slope(s_).array()).matrix();  // (15)
  W_ += settings_.eta_w * delta_out * s_.transpose();             // Eq. (16)
  b_output_ += settings_.eta_w * delta_out;
  V_ += settings_.eta_v * delta_hidden * x_.transpose();          // Eq. (17)
  U_ += settings_.eta_u * delta_hidden * s_previous_.transpose(); // Eq. (18)
  b_hidden_ += settings_.eta_v * delta_hidden;
}

double ElmanNetwork::error(const Eigen::VectorXd& desired, const Eigen::VectorXd& sensed) {
  return 0.5 * (desired - sensed).squaredNorm();
}

void ElmanNetwork::set_weights(const Eigen::MatrixXd& V, const Eigen::MatrixXd& U, const Eigen::MatrixXd& W,
                               const Eigen::VectorXd& hidden_bias, const Eigen::VectorXd& output_bias) {
  if (V.rows() != V_.rows() || V.cols() != V_.cols() || U.rows() != U_.rows() || U.cols() != U_.cols() ||
      W.rows() != W_.rows() || W.cols() != W_.cols() || hidden_bias.size() != b_hidden_.size() ||
      output_bias.size() != b_output_.size())
    throw std::invalid_argument("elman set_weights: wrong sizes");
  V_ = V, U_ = U, W_ = W, b_hidden_ = hidden_bias, b_output_ = output_bias;
}

void ElmanNetwork::set_hidden_state(const Eigen::VectorXd& s) {
  if (s.size() != s_.size()) throw std::invalid_argument("elman set_hidden_state: wrong size");
  s_ = s;
}

}  // namespace eros::rnn
