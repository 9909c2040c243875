#include "robot_model/cpg/runge_kutta_gill.hpp"

#include <cmath>

#include <Eigen/Core>
#include <catch2/catch.hpp>

using eros::cpg::gill_step;

namespace {

// A damped linear oscillator z' = A z with a closed-form solution.
const Eigen::Matrix2d kA = (Eigen::Matrix2d() << 0, 1, -4, -0.4).finished();

Eigen::Vector2d exact(double t) {
  // x'' + 0.4 x' + 4 x = 0, x(0) = 1, x'(0) = 0: x = e^{-0.2t}(cos ωt + 0.2/ω sin ωt), ω = √3.96.
  const double w = std::sqrt(3.96), e = std::exp(-0.2 * t);
  const double x = e * (std::cos(w * t) + 0.2 / w * std::sin(w * t));
  const double v = e * (-(w + 0.04 / w) * std::sin(w * t));
  return {x, v};
}

double error_at_end(double h) {
  Eigen::Vector2d z(1, 0), k1, k2, k3, k4, probe;
  const int steps = static_cast<int>(std::lround(2.0 / h));
  for (int i = 0; i < steps; ++i)
    gill_step(z, h, [](const Eigen::Vector2d& s, Eigen::Vector2d& d) { d = kA * s; }, k1, k2, k3, k4, probe);
  return (z - exact(2.0)).norm();
}

}  // namespace

TEST_CASE("Gill's coefficients are those of a consistent fourth-order method") {
  using namespace eros::cpg::gill;
  CHECK(kB1 + kB2 + kB3 + kB4 == Approx(1.0).margin(1e-15));
  // Order conditions: Σ b c = 1/2, Σ b c² = 1/3, Σ b c³ = 1/4 with c = (0, 1/2, 1/2, 1).
  CHECK(kB2 * 0.5 + kB3 * 0.5 + kB4 == Approx(0.5).margin(1e-15));
  CHECK(kB2 * 0.25 + kB3 * 0.25 + kB4 == Approx(1.0 / 3).margin(1e-15));
  CHECK(kA31 + kA32 == Approx(0.5).margin(1e-15));  // rows sum to c
  CHECK(kA42 + kA43 == Approx(1.0).margin(1e-15));
}

TEST_CASE("Gill's method matches the closed-form solution of a linear ODE") {
  CHECK(error_at_end(0.01) < 1e-8);
}

TEST_CASE("Gill's method converges at fourth order: halving the step divides the error by about 16") {
  const double e1 = error_at_end(0.04), e2 = error_at_end(0.02), e3 = error_at_end(0.01);
  INFO("errors " << e1 << " " << e2 << " " << e3);
  CHECK(e1 / e2 == Approx(16).epsilon(0.1));
  CHECK(e2 / e3 == Approx(16).epsilon(0.1));
}
