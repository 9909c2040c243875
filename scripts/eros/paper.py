"""The paper's best individual, S1..S7: the one place the Python side reads it from. It is
the C++ side's kPaperBestWeights (robot_model/cpg/matsuoka_network.hpp), the genome
`eros eval` walks when given none (a test checks that the two agree)."""

PAPER_BEST_GENOME = [1.546, 1.230, 1.901, 1.676, 2.158, 1.390, 1.120]
