// The analysis of a study: from learning curves and similarity matrices to the scratch table,
// the transfer measures per (source, target) pair with confidence intervals over seeds, the
// correlation of similarity with transfer, and source selection. Pure computation: the input
// comes from the runs (or from a folder's curves.csv, report.h), the output goes to the writers.
// Formulas: docs/analysis.md.
#ifndef LITHE_STUDY_ANALYSIS_H_
#define LITHE_STUDY_ANALYSIS_H_

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "lithe/study/kinds.h"
#include "lithe/study/stats.h"

namespace lithe::study {

// One run's learning curve, one value per finished episode.
struct Curve {
  Phase study = Phase::scratch;  // the scratch study, or a transfer study (baseline or learner)
  std::string source;            // transfer: the source activity; "" for a scratch learner
  std::string target;            // the activity trained on
  std::string variant;  // transfer: the variant's name; kScratchVariant for scratch learners
  uint64_t run = 0;     // run (scratch study) or seed index (transfer study)
  std::vector<double> reward;
  std::vector<uint64_t> steps;  // cumulative environment steps at the end of each episode
};

constexpr const char* kScratchVariant = "scratch";

// Cosine similarities of the activities' descriptions under one encoder (square, symmetric).
struct SimilarityMatrix {
  std::string encoder;
  std::vector<std::string> activities;
  std::vector<std::vector<double>> values;
  // values[row][col] by name; NaN when either name is absent.
  double at(const std::string& row, const std::string& col) const;
};

// A run that did not finish, and why (reported, never silently dropped).
struct Failure {
  Phase study = Phase::scratch;
  std::string source, target, variant;
  uint64_t run = 0;
  std::string reason;
};

struct StudyData {
  std::vector<Curve> curves;
  std::vector<SimilarityMatrix> similarity;  // the first is the headline encoder
  std::vector<Failure> failures;
};

struct AnalysisOptions {
  std::vector<uint64_t> windows{80, 160};  // transfer windows W, in episodes
  double reward_floor = -64;               // lowest possible episode reward (paper: -64)
  uint64_t head_episodes = 10;             // jump-start and final-window length
  double final_fraction = 0.1;             // scratch: "final" = the last 10% of episodes
  stats::BootstrapOptions bootstrap;
};

// Scratch study, per activity.
struct ScratchResult {
  std::string activity;
  std::vector<uint64_t> runs;              // run indices present
  std::vector<double> finals;              // per run: mean reward over its last 10% of episodes
  uint64_t chosen_run = 0;                 // the highest final: the activity's source policy
  double final_mean_reward = stats::kNaN;  // the chosen run's final
  stats::Estimate final_over_runs;         // mean over runs with its bootstrap CI
};

// rows = sources, columns = targets; NaN estimates where the pair was not measured.
using EstimateMatrix = std::vector<std::vector<stats::Estimate>>;

struct VariantMeasures {
  std::string variant;
  EstimateMatrix jump_start;                                         // independent of the window
  std::map<uint64_t, EstimateMatrix> ratio, final_gain, forgetting;  // by window
  std::map<uint64_t, stats::Estimate> ratio_iqm;  // IQM of the ratio over measured pairs
};

// P(a run of `better` beats a run of `worse` on a pair), averaged over pairs, at a window.
struct Improvement {
  std::string better, worse;
  uint64_t window = 0;
  size_t pairs = 0;
  stats::Estimate probability;
};

struct Correlation {
  std::string encoder, variant;
  uint64_t window = 0;
  std::string target;  // "" = pooled over every measured pair
  size_t points = 0;
  stats::Estimate spearman, pearson;
  double slope = stats::kNaN, intercept = stats::kNaN;  // least squares ratio = a * sim + b
};

struct SelectionRow {
  std::string target;
  std::vector<std::string> most_similar;  // ties share the choice
  std::vector<std::string> best;          // highest measured ratio (ties)
  double hit = 0;                         // probability that the similarity choice is a best source
  double regret = 0;      // best ratio minus the expected ratio of the similarity choice
  double random_hit = 0;  // the same for a uniformly random source (exact expectations)
  double random_regret = 0;
};

struct Selection {
  std::string encoder, variant;
  uint64_t window = 0;
  std::vector<SelectionRow> rows;                   // targets with at least two measured sources
  double top1 = stats::kNaN, regret = stats::kNaN;  // means over rows
  double random_top1 = stats::kNaN, random_regret = stats::kNaN;
};

struct Analysis {
  AnalysisOptions options;
  std::vector<ScratchResult> scratch;
  std::vector<std::string> sources, targets, variants;  // transfer design, first-seen order
  std::vector<VariantMeasures> transfer;                // one per variant
  std::vector<Improvement> improvement;
  std::vector<Correlation> correlation;
  std::vector<Selection> selection;
  std::vector<std::string> missing;  // what could not be computed, and why
};

// The scratch choice alone: index into `finals` of the highest (the first on ties).
size_t best_run(const std::vector<double>& finals);
// Mean reward over the last `fraction` of the episodes (at least one).
double final_reward(const std::vector<double>& reward, double fraction);

// Throws InvalidArgument on inconsistent input (duplicate curves, a window of 0, ...).
Analysis analyze(const StudyData& data, const AnalysisOptions& options);

}  // namespace lithe::study

#endif  // LITHE_STUDY_ANALYSIS_H_
