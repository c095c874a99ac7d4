// A small synthetic study (three activities, two targets, two variants, one failed run) with
// noisy curves whose early advantage grows with similarity and fades: input for the writers'
// and `lithe report`'s tests.
#ifndef LITHE_TESTS_STUDY_SYNTHETIC_STUDY_H_
#define LITHE_TESTS_STUDY_SYNTHETIC_STUDY_H_

#include <cmath>

#include "lithe/study/analysis.h"

namespace lithe::test {

inline study::StudyData synthetic_study() {
  using study::Curve;
  const std::vector<std::string> acts{"storing_food", "cleaning_kitchen_cupboard",
                                      "locking_every_window"};
  const std::vector<std::vector<double>> hashing{{1, 0.6, 0.2}, {0.6, 1, 0.3}, {0.2, 0.3, 1}};
  const std::vector<std::vector<double>> wordnet{{1, 0.4, 0.5}, {0.4, 1, 0.1}, {0.5, 0.1, 1}};
  study::StudyData d;
  d.similarity = {{"hashing", acts, hashing}, {"wordnet", acts, wordnet}};
  study::stats::Rng rng(7);
  auto noise = [&] { return static_cast<double>(rng.below(1000)) / 100.0 - 5.0; };
  auto make = [&](const std::string& st, const std::string& src, const std::string& tgt,
                  const std::string& variant, uint64_t run, size_t n, double boost) {
    Curve c{*study::phase(st), src, tgt, variant, run, {}, {}};
    uint64_t steps = 0;
    for (size_t e = 0; e < n; ++e) {
      c.reward.push_back(-40.0 + 0.3 * static_cast<double>(e) +
                         boost * std::exp(-0.08 * static_cast<double>(e)) + noise());
      steps += 20 + rng.below(20);
      c.steps.push_back(steps);
    }
    return c;
  };
  for (const auto& a : acts)
    for (uint64_t k = 0; k < 3; ++k)
      d.curves.push_back(make("scratch", "", a, "scratch", k, 50, 0));
  for (size_t t = 0; t < 2; ++t)
    for (uint64_t k = 0; k < 3; ++k) {
      d.curves.push_back(make("transfer", "", acts[t], "scratch", k, 40, 0));
      for (size_t s = 0; s < 3; ++s) {
        if (s == t) continue;
        d.curves.push_back(
            make("transfer", acts[s], acts[t], "default", k, 40, 25 * hashing[s][t]));
        if (s == 2 && t == 1 && k == 2) {
          d.failures.push_back({study::Phase::transfer, acts[s], acts[t], "freeze_trunk", k,
                                "NaN loss, at update 3"});
          continue;
        }
        d.curves.push_back(
            make("transfer", acts[s], acts[t], "freeze_trunk", k, 40, 30 * hashing[s][t]));
      }
    }
  return d;
}

}  // namespace lithe::test

#endif  // LITHE_TESTS_STUDY_SYNTHETIC_STUDY_H_
