#pragma once
// The Runge–Kutta–Gill method (Gill 1951), the paper's integrator for the neural
// oscillators (Sect. 3.1). A fourth-order, four-stage explicit method; in Butcher form:
//
//   c = (0, 1/2, 1/2, 1)
//   a21 = 1/2
//   a31 = (√2 − 1)/2,  a32 = (2 − √2)/2
//   a41 = 0,           a42 = −√2/2,      a43 = (2 + √2)/2
//   b   = (1/6, (2 − √2)/6, (2 + √2)/6, 1/6)
//
// Gill chose these to save storage registers; here they are written out plainly.

#include <cmath>

namespace eros::cpg {

namespace gill {
inline const double kSqrt2 = std::sqrt(2.0);
inline const double kA31 = (kSqrt2 - 1) / 2, kA32 = (2 - kSqrt2) / 2;
inline const double kA42 = -kSqrt2 / 2, kA43 = (2 + kSqrt2) / 2;
inline const double kB1 = 1.0 / 6, kB2 = (2 - kSqrt2) / 6, kB3 = (2 + kSqrt2) / 6, kB4 = 1.0 / 6;
}  // namespace gill

/// One step of size h for dz/dt = f(z) (autonomous). `State` is any vector type with
/// + and scalar *, e.g. Eigen::VectorXd; `f` maps a State to its derivative. The scratch
/// states k1..k4 are passed in so that a per-tick loop does not allocate.
template <typename State, typename Derivative>
void gill_step(State& z, double h, const Derivative& f, State& k1, State& k2, State& k3, State& k4, State& probe) {
  using namespace gill;
  f(z, k1);
  probe = z + (0.5 * h) * k1;
  f(probe, k2);
  probe = z + (kA31 * h) * k1 + (kA32 * h) * k2;
  f(probe, k3);
  probe = z + (kA42 * h) * k2 + (kA43 * h) * k3;
  f(probe, k4);
  z += h * (kB1 * k1 + kB2 * k2 + kB3 * k3 + kB4 * k4);
}

}  // namespace eros::cpg
