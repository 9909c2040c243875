#include "evaluator/episode/problem.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace eros::evaluator {

std::string validate(const GeneRange& r) {
  if (!(std::isfinite(r.min) && std::isfinite(r.max) && 0 <= r.min && r.min < r.max))
    return "gene range must satisfy 0 <= h_min < h_max";
  return {};
}

WalkingProblem::WalkingProblem(const GeneRange& range) {
  if (const std::string why = validate(range); !why.empty()) throw std::invalid_argument(why);
  for (int g = 1; g <= cpg::kWeightGroups; ++g) {
    std::string name(1, 'S');  // built in two steps: GCC 12 warns falsely (-Wrestrict) on "S" + to_string
    name += std::to_string(g);
    names_.push_back(std::move(name));
  }
  bounds_.lower.assign(names_.size(), range.min);
  bounds_.upper.assign(names_.size(), range.max);
}

std::string WalkingProblem::check(const Genome& genome) const {
  std::ostringstream why;
  if (genome.size() != dimension()) {
    why << "genome must have " << dimension() << " genes (" << names_.front() << ".." << names_.back() << "), got "
        << genome.size();
    return why.str();
  }
  for (std::size_t i = 0; i < genome.size(); ++i) {
    if (!std::isfinite(genome[i])) {
      why << "gene " << names_[i] << " is not a finite number";
      return why.str();
    }
    if (genome[i] < bounds_.lower[i] || genome[i] > bounds_.upper[i]) {
      why << "gene " << names_[i] << " = " << genome[i] << " is outside [h_min, h_max] = [" << bounds_.lower[i] << ", "
          << bounds_.upper[i] << "]";
      return why.str();
    }
  }
  return {};
}

cpg::SynapseWeights WalkingProblem::synapse_weights(const Genome& genome) const {
  if (const std::string why = check(genome); !why.empty()) throw std::invalid_argument(why);
  cpg::SynapseWeights weights{};
  for (std::size_t g = 0; g < weights.size(); ++g) weights[g] = genome[g];
  return weights;
}

Genome WalkingProblem::default_genome() { return {cpg::kPaperBestWeights.begin(), cpg::kPaperBestWeights.end()}; }

}  // namespace eros::evaluator
