// How the report's figures lay out activities: the order of a matrix's rows and columns (the
// spec's, or a clustering of the similarity matrix for a large study), a short unique label per
// activity, one colour per activity shared by every figure, and the digits a similarity needs.
// Pure functions of their inputs, so two figures of one study always agree. docs/analysis.md,
// "Figures".
#ifndef LITHE_STUDY_FIGURE_LAYOUT_H_
#define LITHE_STUDY_FIGURE_LAYOUT_H_

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "lithe/study/analysis.h"

namespace lithe::study {

// Studies with more activities than this get their matrices ordered by clustering; smaller ones
// keep the spec's order, which is the paper's in its 7 x 5 study.
constexpr size_t kClusterAbove = 12;

// The leaf order of an average-linkage (UPGMA) hierarchical clustering of `similarity` (square;
// distance 1 - (s_ij + s_ji) / 2, NaN as the largest distance). Deterministic: the closest pair
// of clusters merges first, ties to the pair whose members come first in the input; a merged
// cluster lists the cluster holding the earlier input index first.
std::vector<size_t> cluster_order(const std::vector<std::vector<double>>& similarity);

// A short label from the name alone: the paper's short name ("food") when it has one, else the
// first four letters of each of the first three words that are not filler ("the", "of", ...),
// joined by spaces ("clea micr oven").
std::string abbreviate(const std::string& activity);

// The layout of one study's figures.
struct FigureLayout {
  std::vector<std::string> activities;       // the spec's order: every activity the study names
  std::vector<std::string> order;            // the matrices' order (the spec's, or clustered)
  bool clustered = false;                    // `order` is the clustering's
  std::map<std::string, std::string> label;  // activity -> short label, unique in the study
  std::map<std::string, std::string> color;  // activity -> "#rrggbb", by its spec position

  // `names` sorted into `order` (names not in it keep their relative order, at the end).
  std::vector<std::string> ordered(const std::vector<std::string>& names) const;
};

// The spec's order is the first similarity matrix's activities, then any other activity the
// analysis names in first-seen order (scratch, sources, targets). Clustered on the first
// (headline) encoder's similarity when there are more than kClusterAbove activities.
FigureLayout figure_layout(const Analysis& a, const StudyData& data);

// Labels for `activities`, unique: abbreviate(), and where two collide, more of each name's
// words, then longer prefixes (eight letters), then the whole name, then a number.
std::map<std::string, std::string> unique_labels(const std::vector<std::string>& activities);

// The colour of the activity at `index` of the spec's order: a ten-colour qualitative palette,
// then evenly spread hues.
std::string activity_color(size_t index);

// Digits after the point that tell the off-diagonal values of `m` apart: 2 when their spread is
// at least 0.1, one more per decade below, at most 5.
int similarity_digits(const SimilarityMatrix& m);

// Whether an interval lies wholly on one side of `value` (both ends known and both above, or both
// below): a ratio whose interval excludes 1 is coloured, the others are drawn muted.
bool interval_excludes(const stats::Estimate& e, double value);

}  // namespace lithe::study

#endif  // LITHE_STUDY_FIGURE_LAYOUT_H_
