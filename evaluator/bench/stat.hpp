#pragma once
// Median and range of repeated measurements: every benchmark figure is one of these.

#include <vector>

namespace eros::evaluator {

struct Stat {
  double median = 0, min = 0, max = 0;
};
Stat stat_of(std::vector<double> samples);  ///< throws std::invalid_argument when empty

}  // namespace eros::evaluator
