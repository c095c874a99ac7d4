// The Mantel-style permutation test of similarity against a source x target matrix
// (docs/analysis.md, "Similarity and transfer").
#ifndef LITHE_STUDY_SRC_MANTEL_H_
#define LITHE_STUDY_SRC_MANTEL_H_

#include <cstdint>
#include <vector>

#include "lithe/study/analysis.h"

namespace lithe::study::detail {

// One measured cell: its source and target as indices into the labels of the similarity
// matrix, and its value (the transfer ratio). Cells are distinct (row, col) pairs.
struct MatrixCell {
  size_t row = 0, col = 0;
  double value = 0;
};

// Spearman's rho of similarity[row][col] against the cells' values, and its permutation
// p-values: each permutation relabels the activities of `similarity` (rows and columns by the
// same permutation) and recomputes rho over the same cells. `similarity` is square over every
// label the cells name, without NaN. Permutations are drawn in fixed chunks, each from its own
// stream of `seed`, so the result does not depend on `threads`.
struct MantelResult {
  double rho = stats::kNaN;
  MantelTest test;
};
MantelResult mantel_spearman(const std::vector<std::vector<double>>& similarity,
                             const std::vector<MatrixCell>& cells, uint64_t permutations,
                             uint64_t seed, int threads);

}  // namespace lithe::study::detail

#endif  // LITHE_STUDY_SRC_MANTEL_H_
