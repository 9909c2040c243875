#pragma once
// The GA's random stream: xoshiro256** (Blackman & Vigna 2018) seeded through splitmix64,
// with its own uniform and normal draws, so a run gives the same numbers on every
// platform and standard library, and its state fits in a checkpoint.

#include <array>
#include <cstdint>

#include <nlohmann/json.hpp>

namespace eros::ga {

class Random {
 public:
  explicit Random(std::uint64_t seed = 0);
  using State = std::array<std::uint64_t, 4>;
  static Random from_state(const State& state);
  const State& state() const { return s_; }

  std::uint64_t next();
  double uniform();                          ///< in [0, 1), 53 random bits
  double uniform(double lo, double hi);      ///< in [lo, hi)
  int below(int n);                          ///< in [0, n), n > 0
  double normal();                           ///< standard normal (Box–Muller, no cached pair)

 private:
  State s_{};
};

/// A 64-bit word as decimal text (JSON numbers do not hold 64-bit words exactly everywhere),
/// and back: throws std::invalid_argument naming `what` unless it is all digits and fits.
nlohmann::json word_to_json(std::uint64_t word);
std::uint64_t word_from_json(const nlohmann::json& text, const char* what);
/// A stream's state as four words, and back (refusing the all-zero state, which never moves).
nlohmann::json state_to_json(const Random& random);
Random random_from_json(const nlohmann::json& words);

/// A seed derived from two numbers (e.g. run seed and evaluation index): splitmix64 mixing.
std::uint64_t derive_seed(std::uint64_t a, std::uint64_t b);

}  // namespace eros::ga
