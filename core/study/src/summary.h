// The answer-first summary of a study (report.md's first section, docs/analysis.md "Summary"):
// per target the best source and the similarity pick, the ratios whose interval excludes 1, and
// one sentence per encoder on whether similarity predicted transfer. Text only; the report
// places it.
#ifndef LITHE_STUDY_SRC_SUMMARY_H_
#define LITHE_STUDY_SRC_SUMMARY_H_

#include <string>
#include <vector>

#include "lithe/study/analysis.h"

namespace lithe::study::detail {

struct Summary {
  std::string scope;  // which variant and window it reads, and why
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> targets;  // one row per target
  std::vector<std::string> excluding_one;         // "food <- window 1.31 [1.05, 1.60]"
  size_t excluding_more = 0;                      // left out of the list above
  size_t measured = 0;                            // pairs with a ratio at that window
  std::vector<std::string> encoders;              // one sentence each
};

// Empty (no targets) when the study has no transfer measures. Reads the first variant at the
// longest window (the paper's 160-episode matrices).
Summary summarize(const Analysis& a);

// "predicted" / "no evidence" / "mixed": the verdict rule of an encoder's sentence (a one-sided
// Mantel p below 0.05 and a Spearman interval above 0: predicted; neither: no evidence).
std::string similarity_verdict(const Correlation& c);

}  // namespace lithe::study::detail

#endif  // LITHE_STUDY_SRC_SUMMARY_H_
