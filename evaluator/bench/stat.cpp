#include "evaluator/bench/stat.hpp"

#include <algorithm>
#include <stdexcept>

namespace eros::evaluator {

Stat stat_of(std::vector<double> samples) {
  if (samples.empty()) throw std::invalid_argument("stat_of: no samples");
  std::sort(samples.begin(), samples.end());
  const std::size_t n = samples.size();
  const double median = n % 2 ? samples[n / 2] : (samples[n / 2 - 1] + samples[n / 2]) / 2;
  return {median, samples.front(), samples.back()};
}

}  // namespace eros::evaluator
