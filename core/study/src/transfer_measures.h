// The transfer measures of one (source, target, variant) pair at one window (docs/analysis.md):
// each a function with the same signature, in one list that analyze() runs over every measured
// pair. Adding a measure: docs/analysis.md, "Adding a transfer measure".
#ifndef LITHE_STUDY_SRC_TRANSFER_MEASURES_H_
#define LITHE_STUDY_SRC_TRANSFER_MEASURES_H_

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "lithe/study/analysis.h"

namespace lithe::study::detail {

// Per-run figures of a set of runs at one window W (runs shorter than W are left out): the area
// above the reward floor over the first W episodes, the mean of the first and of the last
// head_episodes of the window, and their difference (head - tail); and the saturation figures
// (docs/analysis.md): episodes and steps to `threshold` (censored at W + 1 episodes and the
// window's steps), the fraction of successful episodes and the steps over the window (NaN where
// the curves did not record them).
struct RunFigures {
  std::vector<const Curve*> runs;  // the runs that reach the window, by run index
  std::vector<double> area, head, tail, drop;
  std::vector<double> threshold_episodes, threshold_steps, censored, success_rate, length_area;
  size_t too_short = 0;
};
RunFigures figures_of(const std::vector<const Curve*>& runs, uint64_t window,
                      const AnalysisOptions& opt, double threshold);

// The first episode (1-based) at which the trailing mean of up to `smoothing` rewards reaches
// `threshold`, among the first `window`; 0 when none does (censored).
uint64_t episodes_to_threshold(const std::vector<double>& reward, uint64_t window,
                               uint64_t smoothing, double threshold);

// What a measure sees of one pair at one window: the transfer learners' and the target's scratch
// baseline's runs and figures (both have at least one run reaching the window).
struct PairRuns {
  RunFigures transfer, scratch;
  uint64_t window = 0;
  const AnalysisOptions* options = nullptr;
};

// The bootstrap options of the statistic named `label`: its own stream, so an interval does not
// depend on which other statistics were computed before it (docs/analysis.md, "Seeds").
stats::BootstrapOptions stream(const stats::BootstrapOptions& base, const std::string& label);

// The mean of one side's per-run figures with its interval; NaN when any run's figure is (not
// recorded).
stats::Estimate mean_estimate(const std::vector<double>& v, const stats::BootstrapOptions& stream);

// The mean of group 0 minus the mean of group 1; the ratio of their means (NaN when group 1's
// mean is not positive).
double mean_difference(const stats::Groups& g);
double mean_ratio(const stats::Groups& g);
double ratio_of_means(const std::vector<double>& x, const std::vector<double>& y);

// A transfer measure: an estimate with its bootstrap interval over seeds, drawn from `stream`.
using MeasureFn = stats::Estimate (*)(const PairRuns& pair, const stats::BootstrapOptions& stream);

struct TransferMeasure {
  const char* tag;    // its bootstrap stream's name (a new one changes no other interval)
  MeasureFn measure;  // the computation
  // Where its estimates go: per window, or (once) at the first window the pair reaches.
  std::map<uint64_t, EstimateMatrix> VariantMeasures::*by_window = nullptr;
  EstimateMatrix VariantMeasures::*once = nullptr;
};

// Every transfer measure, in the order they are computed.
const std::vector<TransferMeasure>& transfer_measures();

}  // namespace lithe::study::detail

#endif  // LITHE_STUDY_SRC_TRANSFER_MEASURES_H_
