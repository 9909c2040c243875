#pragma once
// The walking problem: what a genome is. Its dimension, the names of its genes and their
// bounds are said here, once; the GA (as plain bounds), the episode's validation, the
// evolution and the server all take them from here. Today a genome is S1..S7, the seven
// synapse-weight groups of the CPG (Fig. 4), each in [h_min, h_max] (docs/paper.md §5).

#include <string>
#include <vector>

#include "ga/ssga.hpp"
#include "robot_model/cpg/matsuoka_network.hpp"

namespace eros::evaluator {

/// A genome: one value per gene of the problem, in the problem's order.
using Genome = std::vector<double>;

/// The settings of the problem: the range every synapse weight may take.
struct GeneRange {
  double min = 1.0, max = 2.5;  ///< [h_min, h_max] (docs/paper.md §5)
};

class WalkingProblem {
 public:
  /// Throws std::invalid_argument unless 0 <= min < max, both finite.
  explicit WalkingProblem(const GeneRange& range = {});

  std::size_t dimension() const { return names_.size(); }
  const std::vector<std::string>& names() const { return names_; }  ///< "S1".."S7"
  const ga::Bounds& bounds() const { return bounds_; }

  /// Empty when the genome is usable, else which gene is wrong and why.
  std::string check(const Genome& genome) const;
  /// The CPG's synapse weights a (checked) genome sets.
  cpg::SynapseWeights synapse_weights(const Genome& genome) const;

  /// The project's documented default walking genome (docs/controller.md): the paper's best.
  static Genome default_genome();

 private:
  std::vector<std::string> names_;
  ga::Bounds bounds_;
};

/// Empty when the range makes a problem, else why not.
std::string validate(const GeneRange& range);

}  // namespace eros::evaluator
