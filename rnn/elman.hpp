#pragma once
// The stability learning system's recurrent network (Sect. 4.2, Eqs. 12–18): an Elman
// network whose sigmoid hidden units also see their own previous values (U), with sigmoid
// outputs, learning online at every step from the error between a desired sensor state
// and the sensor state read after the outputs acted.
//   s_j(t) = f(ns_j) = f(Σ_i x_i V_ij + Σ_h s_h(t−1) U_hj + b_j)     (12)
//   y_k(t) = g(O_k)  = g(Σ_j s_j(t) W_kj + b_k)                         (13)
//   δ_k = (d_k − S_k) g′(O_k)                                           (14)
//   δ_j = Σ_k δ_k W_kj f′(ns_j)                                         (15)
//   W += η_w s δ_k;  V += η_v x δ_j;  U += η_u s(t−1) δ_j               (16)–(18)
// Biases learn with the same rule as their layer's weights (an input fixed at 1).
// Eigen only.

#include <cstdint>
#include <string>

#include <Eigen/Core>

namespace eros::rnn {

struct ElmanSettings {
  int inputs = 12;    ///< Table 2: St_1, St_2, Sa_1, Sa_2, Sp_1..Sp_8
  int hidden = 4;
  int outputs = 12;   ///< q_2,1, q_2,2, q_3,1, q_3,2, q_1,1..q_1,8
  double eta_w = 0.01, eta_v = 0.02, eta_u = 0.02;  ///< the paper's rates
  double initial_weight_range = 0.5;  ///< initial weights uniform in ±this
  std::uint64_t seed = 1;             ///< of the initial weights
};

std::string validate(const ElmanSettings& settings);

class ElmanNetwork {
 public:
  /// Throws std::invalid_argument on bad settings.
  explicit ElmanNetwork(const ElmanSettings& settings);

  /// Eqs. (12), (13): the outputs for input x; the hidden state moves one step on.
  const Eigen::VectorXd& forward(const Eigen::VectorXd& x);
  /// Eqs. (14)–(18) for the last forward(): `sensed` is S(k, y_k) read after the outputs acted.
  void learn(const Eigen::VectorXd& desired, const Eigen::VectorXd& sensed);
  /// ½ Σ (d − S)², the instantaneous error.
  static double error(const Eigen::VectorXd& desired, const Eigen::VectorXd& sensed);

  const ElmanSettings& settings() const { return settings_; }
  const Eigen::MatrixXd& V() const { return V_; }  ///< hidden × inputs
  const Eigen::MatrixXd& U() const { return U_; }  ///< hidden × hidden (row: to, column: from)
  const Eigen::MatrixXd& W() const { return W_; }  ///< outputs × hidden
  const Eigen::VectorXd& hidden_bias() const { return b_hidden_; }
  const Eigen::VectorXd& output_bias() const { return b_output_; }
  const Eigen::VectorXd& hidden_state() const { return s_; }
  const Eigen::VectorXd& output() const { return y_; }
  /// Sets all weights (tests, restoring a logged network). Sizes must match.
  void set_weights(const Eigen::MatrixXd& V, const Eigen::MatrixXd& U, const Eigen::MatrixXd& W,
                   const Eigen::VectorXd& hidden_bias, const Eigen::VectorXd& output_bias);
  void set_hidden_state(const Eigen::VectorXd& s);

 private:
  ElmanSettings settings_;
  Eigen::MatrixXd V_, U_, W_;
  Eigen::VectorXd b_hidden_, b_output_;
  Eigen::VectorXd x_, s_previous_, s_, ns_, o_, y_;  ///< what the last forward() saw and made
};

}  // namespace eros::rnn
