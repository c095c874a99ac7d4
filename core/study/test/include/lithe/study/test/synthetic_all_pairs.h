// A synthetic all-pairs study of any size (every ordered pair of `activities` made-up activities
// as transfer, a scratch baseline per target, `seeds` seeds): curves whose early advantage grows
// with the similarity by `coupling` (0: independent of it). Input for the analysis' tests and
// for bench/analysis_bench (the 91 x 91 study of docs/benchmarks.md).
#ifndef LITHE_TESTS_STUDY_SYNTHETIC_ALL_PAIRS_H_
#define LITHE_TESTS_STUDY_SYNTHETIC_ALL_PAIRS_H_

#include <cmath>
#include <string>

#include "lithe/study/analysis.h"

namespace lithe::test {

struct AllPairsShape {
  size_t activities = 8;
  uint64_t seeds = 3;
  size_t episodes = 160;  // transfer and baseline runs
  double coupling = 40;   // reward boost per unit of similarity
  uint64_t seed = 1;
};

inline study::StudyData synthetic_all_pairs(const AllPairsShape& shape) {
  using study::Curve;
  study::StudyData d;
  study::stats::Rng rng(shape.seed);
  auto uniform = [&] { return static_cast<double>(rng.below(1000000)) / 1e6; };
  std::vector<std::string> acts;
  for (size_t i = 0; i < shape.activities; ++i) acts.push_back("activity_" + std::to_string(i));
  // Similarity: points on a circle, so nearby activities are similar (symmetric, unit diagonal).
  std::vector<double> angle;
  for (size_t i = 0; i < shape.activities; ++i) angle.push_back(6.283185307 * uniform());
  study::SimilarityMatrix sim{"synthetic", acts, {}};
  for (size_t i = 0; i < shape.activities; ++i) {
    sim.values.emplace_back();
    for (size_t j = 0; j < shape.activities; ++j)
      sim.values[i].push_back(i == j ? 1.0 : 0.5 + 0.5 * std::cos(angle[i] - angle[j]));
  }
  d.similarity = {sim};
  auto make = [&](study::Phase phase, const std::string& src, const std::string& tgt,
                  const std::string& variant, uint64_t run, size_t n, double boost) {
    Curve c{phase, src, tgt, variant, run, {}, {}};
    uint64_t steps = 0;
    for (size_t e = 0; e < n; ++e) {
      const double x = static_cast<double>(e);
      const double reward = -50.0 + 0.8 * x + boost * std::exp(-0.05 * x) + 10 * (uniform() - 0.5);
      c.reward.push_back(reward);
      const uint64_t length = reward > 40 ? 10 + rng.below(10) : 64;
      steps += length;
      c.steps.push_back(steps);
      c.success.push_back(length < 64 ? 1 : 0);
    }
    return c;
  };
  for (size_t t = 0; t < shape.activities; ++t)
    for (uint64_t k = 0; k < shape.seeds; ++k) {
      d.curves.push_back(
          make(study::Phase::scratch, "", acts[t], study::kScratchVariant, k, shape.episodes, 0));
      d.curves.push_back(
          make(study::Phase::transfer, "", acts[t], study::kScratchVariant, k, shape.episodes, 0));
      for (size_t s = 0; s < shape.activities; ++s)
        if (s != t)
          d.curves.push_back(make(study::Phase::transfer, acts[s], acts[t], "default", k,
                                  shape.episodes, shape.coupling * sim.values[s][t]));
    }
  return d;
}

}  // namespace lithe::test

#endif  // LITHE_TESTS_STUDY_SYNTHETIC_ALL_PAIRS_H_
