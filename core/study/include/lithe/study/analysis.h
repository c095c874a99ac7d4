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
  std::vector<uint64_t> steps;   // cumulative environment steps at the end of each episode
  std::vector<uint8_t> success;  // 1 where the episode reached the goal (empty: not recorded)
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

// The planner's solution of an activity (lithe::world::solve, as `lithe solve --json` names its
// fields): from the episode start of the study's seed, executed in the study's simulator.
struct PlannerOutcome {
  std::string result;  // solved, unsolved, unsolvable, unsupported; none: no world model
  bool plan_found = false, plan_optimal = false, goal_reached = false, full_reward = false;
  uint64_t plan_length = 0, steps = 0;  // the plan's actions; executed steps (repairs included)
  double reward = stats::kNaN;          // the executed plan's episode return
  std::string reason;  // no plan (or none computed): why; a plan without the full reward: why
};

// A scratch activity's references (docs/analysis.md, "References"), recorded by its reference
// run: a uniformly random policy in the paper's unmasked action space over the scratch budget,
// and the planner's solution.
struct Reference {
  std::string activity;
  int64_t seed = 0;                   // the random policy's and the planner's
  std::vector<double> random_reward;  // per episode
  std::vector<uint8_t> random_success;
  PlannerOutcome planner;
};

struct StudyData {
  std::vector<Curve> curves;
  std::vector<SimilarityMatrix> similarity;  // the first is the headline encoder
  std::vector<Failure> failures;
  std::vector<Reference> references;  // scratch activities, spec order (train.references)
};

struct AnalysisOptions {
  std::vector<uint64_t> windows{80, 160};  // transfer windows W, in episodes
  double reward_floor = -64;               // lowest possible episode reward (paper: -64)
  uint64_t head_episodes = 10;             // jump-start and final-window length
  double final_fraction = 0.1;             // scratch: "final" = the last 10% of episodes
  stats::BootstrapOptions bootstrap;
  uint64_t permutations = 9999;     // Mantel test of similarity against the ratio matrix
  double threshold_fraction = 0.9;  // episodes to threshold: this fraction of the way from the
                                    // reward floor to the target's best scratch final
  int threads = 0;  // worker threads for the per-pair work (0: default_threads()); any count
                    // gives the same numbers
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

// A reference's figures: the random policy's mean episode reward with its bootstrap interval
// over episodes, its success rate, and the planner's outcome.
struct ReferenceResult {
  std::string activity;
  int64_t seed = 0;
  uint64_t episodes = 0;
  stats::Estimate random_reward;
  double random_success = stats::kNaN;
  PlannerOutcome planner;
};

// rows = sources, columns = targets; NaN estimates where the pair was not measured.
using EstimateMatrix = std::vector<std::vector<stats::Estimate>>;

struct VariantMeasures {
  std::string variant;
  EstimateMatrix jump_start;                                         // independent of the window
  std::map<uint64_t, EstimateMatrix> ratio, final_gain, forgetting;  // by window
  // Measures that survive saturation (docs/analysis.md): the transfer learner's episodes and
  // environment steps to the target's threshold (censored runs count as W + 1 episodes and
  // their window's steps), the same minus the scratch baseline's, the area under the success
  // rate (successes in the window), and the transfer ratio of the episode-length area (< 1:
  // shorter episodes, i.e. faster solutions).
  std::map<uint64_t, EstimateMatrix> threshold_episodes, threshold_steps, threshold_gain;
  std::map<uint64_t, EstimateMatrix> success_area, length_ratio;
  std::map<uint64_t, EstimateMatrix> censored;    // fraction of transfer runs that never reach it
  std::map<uint64_t, stats::Estimate> ratio_iqm;  // IQM of the ratio over measured pairs
};

// The scratch baseline of a target in the transfer study, at one window: what the saturation
// measures compare against.
struct BaselineMeasures {
  std::string target;
  double threshold = stats::kNaN;  // the reward the threshold measures use
  std::map<uint64_t, stats::Estimate> threshold_episodes, threshold_steps, success_area,
      length_area;
  std::map<uint64_t, double> censored;  // fraction of baseline runs that never reach it
};

// P(a run of `better` beats a run of `worse` on a pair), averaged over pairs, at a window.
struct Improvement {
  std::string better, worse;
  uint64_t window = 0;
  size_t pairs = 0;
  stats::Estimate probability;
};

// A Mantel-style permutation test of Spearman's rho between similarity and the ratio matrix:
// the activity labels of the similarity matrix are permuted (rows and columns jointly, over
// every activity that is a source or a target), so pairs sharing a source or a target stay
// dependent as in the data.
struct MantelTest {
  uint64_t permutations = 0;
  uint64_t seed = 0;                 // the test's own stream
  size_t labels = 0;                 // activities permuted
  double p_greater = stats::kNaN;    // P(rho_perm >= rho) with the +1 correction
  double p_two_sided = stats::kNaN;  // P(|rho_perm| >= |rho|)
};

struct Correlation {
  std::string encoder, variant;
  uint64_t window = 0;
  std::string target;  // "" = pooled over every measured pair
  size_t points = 0;
  stats::Estimate spearman, pearson;
  double slope = stats::kNaN, intercept = stats::kNaN;  // least squares ratio = a * sim + b
  MantelTest mantel;                                    // pooled correlations only
};

struct SelectionRow {
  std::string target;
  std::vector<std::string> most_similar;  // ties share the choice
  std::vector<std::string> best;          // highest measured ratio (ties)
  double hit = 0;                         // probability that the similarity choice is a best source
  double top5 = 0;                        // probability that it is among the five highest ratios
  double regret = 0;      // best ratio minus the expected ratio of the similarity choice
  double random_hit = 0;  // the same for a uniformly random source (exact expectations)
  double random_top5 = 0;
  double random_regret = 0;
  stats::Estimate best_ratio;         // the best source's (the first of `best`) ratio
  stats::Estimate chosen_ratio;       // the most similar source's (the first of `most_similar`)
  double random_ratio = 0;            // the mean ratio over the measured sources
  bool chosen_overlaps_best = false;  // its interval overlaps the best's: one of the best
};

struct Selection {
  std::string encoder, variant;
  uint64_t window = 0;
  std::vector<SelectionRow> rows;                   // targets with at least two measured sources
  double top1 = stats::kNaN, regret = stats::kNaN;  // means over rows
  double random_top1 = stats::kNaN, random_regret = stats::kNaN;
  // The means over rows with a bootstrap interval over targets.
  stats::Estimate top1_ci, top5_ci, regret_ci;
  double random_top5 = stats::kNaN;
};

// How the transfer phase's episode rewards sit against `reward_floor`: below it an episode's area
// counts negative (a reward undoing subgoals the start state satisfied goes below -max_steps).
struct FloorCheck {
  size_t episodes = 0, below = 0;  // transfer-phase episodes, and those below the floor
  double lowest = stats::kNaN;     // their lowest reward
};

struct Analysis {
  AnalysisOptions options;
  FloorCheck floor_check;
  std::vector<ScratchResult> scratch;
  std::vector<ReferenceResult> references;              // one per Reference of the data
  std::vector<std::string> sources, targets, variants;  // transfer design, first-seen order
  std::vector<VariantMeasures> transfer;                // one per variant
  std::vector<BaselineMeasures> baseline;               // one per target
  std::vector<Improvement> improvement;
  std::vector<Correlation> correlation;
  std::vector<Selection> selection;
  std::vector<std::string> missing;  // what could not be computed, and why
};

// The scratch choice alone: index into `finals` of the highest (the first on ties).
size_t best_run(const std::vector<double>& finals);
// Mean reward over the last `fraction` of the episodes (at least one).
double final_reward(const std::vector<double>& reward, double fraction);

// The measured pairs of a matrix whose interval excludes 1 (both ends above, or both below),
// those above 1 first, each group by descending point estimate.
struct PairEstimate {
  std::string source, target;
  stats::Estimate estimate;
};
std::vector<PairEstimate> ratios_excluding_one(const Analysis& a, const EstimateMatrix& ratio);

// Throws InvalidArgument on inconsistent input (duplicate curves, a window of 0, ...).
Analysis analyze(const StudyData& data, const AnalysisOptions& options);

}  // namespace lithe::study

#endif  // LITHE_STUDY_ANALYSIS_H_
