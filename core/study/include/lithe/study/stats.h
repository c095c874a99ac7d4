// Statistics of a study as rliable computes them (Agarwal et al., NeurIPS 2021): percentile
// bootstrap confidence intervals over independently resampled groups of seeds, the
// interquartile mean, the probability of improvement, and rank / linear correlation.
// Every formula is written out in docs/analysis.md. Everything here is deterministic: the
// bootstrap draws from its own generator seeded by the caller, with no library distribution
// whose output could differ between standard libraries.
#ifndef LITHE_STUDY_STATS_H_
#define LITHE_STUDY_STATS_H_

#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

namespace lithe::study::stats {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A point estimate with its confidence interval; NaN where undefined.
struct Estimate {
  double value = kNaN, low = kNaN, high = kNaN;
};

struct BootstrapOptions {
  uint64_t resamples = 10000;
  uint64_t seed = 0;
  double confidence = 0.95;
};

// splitmix64 (lithe/sdk/random.h): a generator whose sequence its seed fixes on every platform.
class Rng {
 public:
  explicit Rng(uint64_t seed) : state_(seed) {}
  uint64_t next();
  // Uniform in [0, n), without modulo bias.
  size_t below(size_t n);

 private:
  uint64_t state_;
};

double mean(const std::vector<double>& x);
// Sample standard deviation (n - 1); 0 for fewer than two values.
double sample_sd(const std::vector<double>& x);
// scipy.stats.trim_mean(x, 0.25), which rliable's IQM is: drop floor(n/4) values at each end of
// the sorted sample and average the rest.
double interquartile_mean(std::vector<double> x);
// The q-quantile (0 <= q <= 1) with linear interpolation between order statistics (numpy's
// default); NaN for an empty sample.
double quantile(std::vector<double> x, double q);
// The same of a sample already sorted ascending; and by selection in linear time (the same
// value; reorders x).
double quantile_of_sorted(const std::vector<double>& x, double q);
double quantile_by_selection(std::vector<double>& x, double q);
// Ranks 1..n, ties sharing the average of the ranks they span.
std::vector<double> average_ranks(const std::vector<double>& x);
// NaN when either variable is constant or there are fewer than two points.
double pearson(const std::vector<double>& x, const std::vector<double>& y);
double spearman(const std::vector<double>& x, const std::vector<double>& y);
// P(X > Y) + P(X = Y) / 2 over all pairs of the two samples (the Mann-Whitney U statistic over
// m * n): the probability that a run of X beats a run of Y on this task.
double probability_of_improvement(const std::vector<double>& x, const std::vector<double>& y);

// Groups of per-seed values: each group is resampled with replacement, independently of the
// others and to its own size (rliable's stratified bootstrap over runs). A statistic maps the
// groups to a number.
using Groups = std::vector<std::vector<double>>;
using Statistic = std::function<double(const Groups&)>;

// The statistic on the data, and the percentile interval of its bootstrap distribution.
// Replicates where the statistic is NaN are left out; when more than half are, the interval is
// NaN.
Estimate bootstrap(const Groups& groups, const Statistic& statistic, const BootstrapOptions& opt);

// Two-level version for statistics over tasks: each resample first draws the tasks with
// replacement, then resamples each drawn task's groups as above (rliable's task_bootstrap).
using Tasks = std::vector<Groups>;
using TaskStatistic = std::function<double(const Tasks&)>;
Estimate bootstrap_tasks(const Tasks& tasks, const TaskStatistic& statistic,
                         const BootstrapOptions& opt, bool resample_tasks);

}  // namespace lithe::study::stats

#endif  // LITHE_STUDY_STATS_H_
