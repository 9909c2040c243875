#include "rnn/elman.hpp"

#include <cmath>

#include <catch2/catch.hpp>

using eros::rnn::ElmanNetwork;
using eros::rnn::ElmanSettings;

namespace {
double sig(double v) { return 1 / (1 + std::exp(-v)); }

ElmanSettings small() {
  ElmanSettings s;
  s.inputs = 2, s.hidden = 2, s.outputs = 1;
  return s;
}
}  // namespace

TEST_CASE("a forward pass matches values computed by hand") {
  ElmanNetwork net(small());
  Eigen::MatrixXd V(2, 2), U(2, 2), W(1, 2);
  V << 0.5, -1.0, 0.25, 0.75;
  U << 0.1, 0.2, -0.3, 0.4;
  W << 1.5, -2.0;
  Eigen::VectorXd bh(2), bo(1), s0(2), x(2);
  bh << 0.1, -0.2;
  bo << 0.3;
  s0 << 0.6, 0.2;
  x << 1.0, 2.0;
  net.set_weights(V, U, W, bh, bo);
  net.set_hidden_state(s0);
  const double y = net.forward(x)[0];
  // ns = V x + U s(t−1) + b: (0.5 − 2 + 0.06 + 0.04 + 0.1, 0.25 + 1.5 − 0.18 + 0.08 − 0.2)
  const double s1 = sig(-1.3), s2 = sig(1.45);
  CHECK(net.hidden_state()[0] == Approx(s1).epsilon(1e-12));
  CHECK(net.hidden_state()[1] == Approx(s2).epsilon(1e-12));
  CHECK(y == Approx(sig(1.5 * s1 - 2.0 * s2 + 0.3)).epsilon(1e-12));
}

TEST_CASE("initial weights are seeded: same seed, same network, and another seed, another") {
  ElmanSettings s;
  const ElmanNetwork a(s), b(s);
  CHECK(a.V() == b.V());
  CHECK(a.W() == b.W());
  s.seed = 2;
  CHECK(ElmanNetwork(s).V() != a.V());
  CHECK(a.V().cwiseAbs().maxCoeff() <= 0.5);
}

TEST_CASE("each update is a gradient step on the instantaneous squared error") {
  // With the network's own output as the sensed state, E = ½ Σ (d − y)²; Eqs. (16)–(18)
  // must equal −η ∂E/∂(W, V, U) (s(t−1) held fixed), checked by central differences.
  ElmanSettings s;
  s.inputs = 3, s.hidden = 4, s.outputs = 2, s.seed = 7;
  s.eta_w = s.eta_v = s.eta_u = 1e-3;
  ElmanNetwork net(s);
  Eigen::VectorXd s_prev(4), x(3), d(2);
  s_prev << 0.2, 0.7, 0.4, 0.9;
  x << 0.3, -0.8, 0.5;
  d << 0.9, 0.1;
  const Eigen::VectorXd hidden_bias = net.hidden_bias(), output_bias = net.output_bias();  // before learning
  auto error_with = [&](const Eigen::MatrixXd& V, const Eigen::MatrixXd& U, const Eigen::MatrixXd& W) {
    ElmanNetwork probe(s);
    probe.set_weights(V, U, W, hidden_bias, output_bias);
    probe.set_hidden_state(s_prev);
    return ElmanNetwork::error(d, probe.forward(x));
  };
  const Eigen::MatrixXd V = net.V(), U = net.U(), W = net.W();
  net.set_hidden_state(s_prev);
  net.learn(d, net.forward(x));
  const double h = 1e-6;
  auto check = [&](const Eigen::MatrixXd& before, const Eigen::MatrixXd& after, double eta, int which) {
    for (int r = 0; r < before.rows(); ++r)
      for (int c = 0; c < before.cols(); ++c) {
        Eigen::MatrixXd plus = before, minus = before;
        plus(r, c) += h, minus(r, c) -= h;
        const double grad = which == 0   ? (error_with(plus, U, W) - error_with(minus, U, W)) / (2 * h)
                            : which == 1 ? (error_with(V, plus, W) - error_with(V, minus, W)) / (2 * h)
                                         : (error_with(V, U, plus) - error_with(V, U, minus)) / (2 * h);
        CHECK(after(r, c) - before(r, c) == Approx(-eta * grad).margin(1e-10));
      }
  };
  check(V, net.V(), s.eta_v, 0);
  check(U, net.U(), s.eta_u, 1);
  check(W, net.W(), s.eta_w, 2);
}

TEST_CASE("on a small synthetic task the error falls") {
  // Learn to map two input patterns to two target outputs, online.
  ElmanSettings s;
  s.inputs = 2, s.hidden = 4, s.outputs = 2, s.seed = 3;
  s.eta_w = s.eta_v = s.eta_u = 0.5;
  ElmanNetwork net(s);
  Eigen::VectorXd a(2), b(2), ta(2), tb(2);
  a << 1, 0;
  b << 0, 1;
  ta << 0.9, 0.1;
  tb << 0.1, 0.9;
  auto epoch_error = [&](bool learn) {
    double e = 0;
    for (int i = 0; i < 20; ++i) {
      const Eigen::VectorXd& in = i % 2 ? b : a;
      const Eigen::VectorXd& target = i % 2 ? tb : ta;
      const Eigen::VectorXd y = net.forward(in);
      e += ElmanNetwork::error(target, y);
      if (learn) net.learn(target, y);
    }
    return e;
  };
  const double before = epoch_error(false);
  for (int epoch = 0; epoch < 300; ++epoch) epoch_error(true);
  const double after = epoch_error(false);
  INFO("error before " << before << ", after " << after);
  CHECK(after < before / 10);
}

TEST_CASE("bad sizes and settings are rejected") {
  ElmanNetwork net(small());
  CHECK_THROWS(net.forward(Eigen::VectorXd::Zero(5)));
  CHECK_THROWS(net.learn(Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3)));
  ElmanSettings bad;
  bad.eta_w = -1;
  CHECK_THROWS_AS(ElmanNetwork(bad), std::invalid_argument);
}
