// The language similarity of activities, as the paper measures it: the cosine similarity of
// their descriptions (initial state text + goal text) under one encoder.
#ifndef LITHE_STUDY_SIMILARITY_H_
#define LITHE_STUDY_SIMILARITY_H_

#include <string>
#include <vector>

#include "lithe/sdk/encoder.h"

namespace lithe::study {

// The square matrix of cosine similarities of `texts` under `encoder` (0 where a vector is
// zero). An encoder that learns from a corpus (IDF weights) is fitted on the texts compared.
std::vector<std::vector<double>> cosine_similarity(Encoder& encoder,
                                                   const std::vector<std::string>& texts);

}  // namespace lithe::study

#endif  // LITHE_STUDY_SIMILARITY_H_
