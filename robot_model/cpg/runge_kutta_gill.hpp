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

/// One step of size h for dz/dt = f(z) (autonomous) on the first `size` elements of z.
/// `State` is anything indexable, e.g. Eigen::VectorXd or std::array; `f` maps a State to
/// its derivative. Element by element, each line is the vector expression beside it, in
/// that order of operations. The scratch states k1..k4 are passed in so that a per-tick
/// loop does not allocate.
template <typename State, typename Derivative>
void gill_step(State& z, int size, double h, const Derivative& f, State& k1, State& k2, State& k3, State& k4,
               State& probe) {
  using namespace gill;
  f(z, k1);
  const double a21 = 0.5 * h;
  for (int j = 0; j < size; ++j) probe[j] = z[j] + a21 * k1[j];  // z + (h/2)·k1
  f(probe, k2);
  const double a31 = kA31 * h, a32 = kA32 * h;
  for (int j = 0; j < size; ++j) probe[j] = z[j] + a31 * k1[j] + a32 * k2[j];
  f(probe, k3);
  const double a42 = kA42 * h, a43 = kA43 * h;
  for (int j = 0; j < size; ++j) probe[j] = z[j] + a42 * k2[j] + a43 * k3[j];
  f(probe, k4);
  for (int j = 0; j < size; ++j) z[j] += h * (kB1 * k1[j] + kB2 * k2[j] + kB3 * k3[j] + kB4 * k4[j]);
}

/// The same over the whole of z (an Eigen vector).
template <typename State, typename Derivative>
void gill_step(State& z, double h, const Derivative& f, State& k1, State& k2, State& k3, State& k4, State& probe) {
  gill_step(z, static_cast<int>(z.size()), h, f, k1, k2, k3, k4, probe);
}

}  // namespace eros::cpg
