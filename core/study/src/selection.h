// Source selection by similarity (docs/analysis.md, "Similarity and transfer"): per target, the
// most similar measured source against the best and against a random one.
#ifndef LITHE_STUDY_SRC_SELECTION_H_
#define LITHE_STUDY_SRC_SELECTION_H_

#include "lithe/study/analysis.h"

namespace lithe::study::detail {

// The selection of one encoder, variant and window over every target with at least two
// measured sources; the means over targets get bootstrap intervals over targets drawn from
// streams of `bootstrap`.
Selection selection_of(const SimilarityMatrix& sim, const std::string& variant, uint64_t window,
                       const VariantMeasures& measures, const Analysis& a,
                       const stats::BootstrapOptions& bootstrap);

}  // namespace lithe::study::detail

#endif  // LITHE_STUDY_SRC_SELECTION_H_
