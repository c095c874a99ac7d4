#include "transfer_measures.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace lithe::study::detail {

using stats::Estimate;
using stats::Groups;

// Each statistic gets its own bootstrap stream, so its interval does not depend on which other
// statistics were computed before it.
stats::BootstrapOptions stream(const stats::BootstrapOptions& base, const std::string& label) {
  uint64_t h = 1469598103934665603ULL;  // FNV-1a
  for (unsigned char c : label) h = (h ^ c) * 1099511628211ULL;
  stats::BootstrapOptions o = base;
  o.seed = stats::Rng(base.seed ^ h).next();
  return o;
}

// A statistic of one side's runs only; NaN when any run's figure is (not recorded).
Estimate mean_estimate(const std::vector<double>& v, const stats::BootstrapOptions& stream) {
  if (v.empty() || std::any_of(v.begin(), v.end(), [](double x) { return std::isnan(x); }))
    return {};
  return stats::bootstrap_pure(
      {v}, [](const Groups& g) { return stats::mean(g[0]); }, stream);
}

double mean_difference(const Groups& g) { return stats::mean(g[0]) - stats::mean(g[1]); }

double mean_ratio(const Groups& g) { return ratio_of_means(g[0], g[1]); }

double ratio_of_means(const std::vector<double>& x, const std::vector<double>& y) {
  const double denominator = stats::mean(y);
  return denominator > 0 ? stats::mean(x) / denominator : stats::kNaN;
}

uint64_t episodes_to_threshold(const std::vector<double>& reward, uint64_t window,
                               uint64_t smoothing, double threshold) {
  double sum = 0;
  const size_t n = std::min<size_t>(reward.size(), window);
  for (size_t e = 0; e < n; ++e) {
    sum += reward[e];
    if (e >= smoothing) sum -= reward[e - smoothing];
    const double count = static_cast<double>(std::min<size_t>(e + 1, smoothing));
    if (sum / count >= threshold) return e + 1;
  }
  return 0;
}

namespace {

// The saturation figures of one run that reaches the window.
void add_saturation(const Curve& c, uint64_t window, const AnalysisOptions& opt, double threshold,
                    RunFigures& f) {
  const bool has_steps = c.steps.size() >= window;
  const uint64_t reached =
      std::isnan(threshold) ? 0
                            : episodes_to_threshold(c.reward, window, opt.head_episodes, threshold);
  const double nan = stats::kNaN;
  f.censored.push_back(std::isnan(threshold) ? nan : (reached == 0 ? 1.0 : 0.0));
  f.threshold_episodes.push_back(
      std::isnan(threshold) ? nan : static_cast<double>(reached == 0 ? window + 1 : reached));
  f.threshold_steps.push_back(
      std::isnan(threshold) || !has_steps
          ? nan
          : static_cast<double>(c.steps[(reached == 0 ? window : reached) - 1]));
  f.length_area.push_back(has_steps ? static_cast<double>(c.steps[window - 1]) : nan);
  double successes = 0;
  for (size_t e = 0; e < window && e < c.success.size(); ++e) successes += c.success[e];
  f.success_rate.push_back(c.success.size() >= window ? successes / static_cast<double>(window)
                                                      : nan);
}

}  // namespace

RunFigures figures_of(const std::vector<const Curve*>& runs, uint64_t window,
                      const AnalysisOptions& opt, double threshold) {
  RunFigures f;
  const size_t h = std::min<uint64_t>(opt.head_episodes, window);
  for (const Curve* c : runs) {
    if (c->reward.size() < window) {
      ++f.too_short;
      continue;
    }
    double area = 0;
    for (size_t e = 0; e < window; ++e) area += c->reward[e] - opt.reward_floor;
    const double head = stats::mean(
        std::vector<double>(c->reward.begin(), c->reward.begin() + static_cast<std::ptrdiff_t>(h)));
    const double tail =
        stats::mean(std::vector<double>(c->reward.begin() + static_cast<std::ptrdiff_t>(window - h),
                                        c->reward.begin() + static_cast<std::ptrdiff_t>(window)));
    f.runs.push_back(c);
    f.area.push_back(area);
    f.head.push_back(head);
    f.tail.push_back(tail);
    f.drop.push_back(head - tail);
    add_saturation(*c, window, opt, threshold, f);
  }
  return f;
}

namespace {

// The ratio of the areas under the learning curves over the window, transfer / scratch.
Estimate transfer_ratio(const PairRuns& p, const stats::BootstrapOptions& stream) {
  return stats::bootstrap_pure({p.transfer.area, p.scratch.area}, mean_ratio, stream);
}

// The mean reward over the window's last head_episodes, transfer minus scratch.
Estimate final_gain(const PairRuns& p, const stats::BootstrapOptions& stream) {
  return stats::bootstrap_pure({p.transfer.tail, p.scratch.tail}, mean_difference, stream);
}

// The drop from the window's first to its last head_episodes, transfer minus scratch.
Estimate forgetting(const PairRuns& p, const stats::BootstrapOptions& stream) {
  return stats::bootstrap_pure({p.transfer.drop, p.scratch.drop}, mean_difference, stream);
}

// The mean reward over the first head_episodes, transfer minus scratch.
Estimate jump_start(const PairRuns& p, const stats::BootstrapOptions& stream) {
  return stats::bootstrap_pure({p.transfer.head, p.scratch.head}, mean_difference, stream);
}

bool defined(const std::vector<double>& v) {
  return !v.empty() && std::none_of(v.begin(), v.end(), [](double x) { return std::isnan(x); });
}

// The transfer learner's episodes to the threshold (censored runs count as W + 1).
Estimate threshold_episodes(const PairRuns& p, const stats::BootstrapOptions& stream) {
  return mean_estimate(p.transfer.threshold_episodes, stream);
}

// The transfer learner's environment steps to the threshold (censored: the window's steps).
Estimate threshold_steps(const PairRuns& p, const stats::BootstrapOptions& stream) {
  return mean_estimate(p.transfer.threshold_steps, stream);
}

// Episodes to the threshold, scratch minus transfer: > 0, transfer got there sooner.
Estimate threshold_gain(const PairRuns& p, const stats::BootstrapOptions& stream) {
  if (!defined(p.transfer.threshold_episodes) || !defined(p.scratch.threshold_episodes)) return {};
  return stats::bootstrap_pure({p.scratch.threshold_episodes, p.transfer.threshold_episodes},
                               mean_difference, stream);
}

// The fraction of the transfer learner's episodes in the window that reached the goal.
Estimate success_area(const PairRuns& p, const stats::BootstrapOptions& stream) {
  return mean_estimate(p.transfer.success_rate, stream);
}

// The ratio of the areas under the episode-length curves, transfer / scratch (< 1: shorter
// episodes: the goal reached in fewer steps).
Estimate length_ratio(const PairRuns& p, const stats::BootstrapOptions& stream) {
  if (!defined(p.transfer.length_area) || !defined(p.scratch.length_area)) return {};
  return stats::bootstrap_pure({p.transfer.length_area, p.scratch.length_area}, mean_ratio, stream);
}

// The fraction of transfer runs that never reach the threshold (no interval).
Estimate censored(const PairRuns& p, const stats::BootstrapOptions&) {
  if (!defined(p.transfer.censored)) return {};
  return {stats::mean(p.transfer.censored), stats::kNaN, stats::kNaN};
}

}  // namespace

const std::vector<TransferMeasure>& transfer_measures() {
  static const std::vector<TransferMeasure> measures{
      {"ratio", transfer_ratio, &VariantMeasures::ratio, nullptr},
      {"gain", final_gain, &VariantMeasures::final_gain, nullptr},
      {"forget", forgetting, &VariantMeasures::forgetting, nullptr},
      {"jump", jump_start, nullptr, &VariantMeasures::jump_start},
      {"threshold_episodes", threshold_episodes, &VariantMeasures::threshold_episodes, nullptr},
      {"threshold_steps", threshold_steps, &VariantMeasures::threshold_steps, nullptr},
      {"threshold_gain", threshold_gain, &VariantMeasures::threshold_gain, nullptr},
      {"success_area", success_area, &VariantMeasures::success_area, nullptr},
      {"length_ratio", length_ratio, &VariantMeasures::length_ratio, nullptr},
      {"censored", censored, &VariantMeasures::censored, nullptr},
  };
  return measures;
}

}  // namespace lithe::study::detail
