#include "ga/random.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <numbers>

namespace eros::ga {
namespace {

std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }

}  // namespace

Random::Random(std::uint64_t seed) {
  for (auto& word : s_) word = splitmix64(seed);
}

Random Random::from_state(const State& state) {
  Random r;
  r.s_ = state;
  return r;
}

std::uint64_t Random::next() {
  const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Random::uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

double Random::uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

int Random::below(int n) { return static_cast<int>(uniform() * n); }

double Random::normal() {
  const double u1 = 1.0 - uniform();  // in (0, 1]
  const double u2 = uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
}

std::uint64_t derive_seed(std::uint64_t a, std::uint64_t b) {
  std::uint64_t x = a ^ (0x632be59bd9b4e019ULL + (b << 6) + (b >> 2));
  splitmix64(x);
  return splitmix64(x);
}

nlohmann::json word_to_json(std::uint64_t word) { return std::to_string(word); }

std::uint64_t word_from_json(const nlohmann::json& text, const char* what) {
  if (!text.is_string()) throw std::invalid_argument(std::string(what) + " must be a 64-bit word as decimal text");
  const std::string& s = text.get_ref<const std::string&>();
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || error != std::errc() || end != s.data() + s.size())
    throw std::invalid_argument(std::string(what) + " is not a 64-bit word: '" + s + "'");
  return value;
}

nlohmann::json state_to_json(const Random& random) {
  nlohmann::json words = nlohmann::json::array();
  for (const std::uint64_t w : random.state()) words.push_back(word_to_json(w));
  return words;
}

Random random_from_json(const nlohmann::json& words) {
  if (!words.is_array() || words.size() != 4) throw std::invalid_argument("random_state must hold 4 words");
  Random::State s;
  for (std::size_t k = 0; k < 4; ++k) s[k] = word_from_json(words[k], "random_state");
  if (s[0] == 0 && s[1] == 0 && s[2] == 0 && s[3] == 0) throw std::invalid_argument("random_state is all zero");
  return Random::from_state(s);
}

}  // namespace eros::ga
