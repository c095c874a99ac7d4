// Statistics of a study as rliable computes them (Agarwal et al., NeurIPS 2021): percentile
// bootstrap confidence intervals over independently resampled groups of seeds, the
// interquartile mean, the probability of improvement, and rank / linear correlation.
// Every formula is written out in docs/analysis.md. Everything here is deterministic: the
// bootstrap draws from its own generator seeded by the caller, with no library distribution
// whose output could differ between standard libraries.
#ifndef LITHE_STUDY_STATS_H_
#define LITHE_STUDY_STATS_H_

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "lithe/sdk/random.h"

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
  uint64_t next() { return splitmix64_next(state_); }
  // Uniform in [0, n), without modulo bias.
  size_t below(size_t n);

 private:
  uint64_t state_;
};

// Rng::below(n) for one n, its two divisions by n done once (Granlund and Montgomery's division
// by an invariant integer): the same numbers from the same generator, several times faster in
// the bootstrap's inner loop.
namespace detail {
__extension__ typedef unsigned __int128 Uint128;  // GCC's and clang's, for one multiplication
}  // namespace detail

class BelowN {
 public:
  explicit BelowN(size_t n);
  size_t operator()(Rng& rng) const {
    uint64_t r;
    do r = rng.next();
    while (r >= limit_);
    return static_cast<size_t>(r - quotient(r) * n_);
  }
  size_t n() const { return static_cast<size_t>(n_); }

 private:
  uint64_t quotient(uint64_t r) const {
    const auto t = static_cast<uint64_t>((detail::Uint128{magic_} * r) >> 64);
    return (t + ((r - t) >> shift1_)) >> shift2_;
  }
  uint64_t n_ = 0, limit_ = 0, magic_ = 0;
  int shift1_ = 0, shift2_ = 0;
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
// average_ranks of values drawn from a fixed list, in linear time: the list is sorted once,
// then each call counts how often each entry was drawn. The same ranks as average_ranks of
// the drawn values (a list holding a NaN is ranked by average_ranks itself).
class DrawnRanks {
 public:
  explicit DrawnRanks(std::vector<double> values);
  std::vector<double> operator()(const std::vector<size_t>& drawn) const;

 private:
  std::vector<double> values_;
  std::vector<size_t> order_;  // the entries by value; empty: a NaN among them
};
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
// The same interval, draw for draw, for a statistic that is a pure function of the resampled
// values (it may be called any number of times, in any order): when the groups can give at most
// `resamples` different resamples (3 seeds in 2 groups: 729), each one's statistic is computed
// once and the resamples only counted.
Estimate bootstrap_pure(const Groups& groups, const Statistic& statistic,
                        const BootstrapOptions& opt);

// Two-level version for statistics over tasks: each resample first draws the tasks with
// replacement, then resamples each drawn task's groups as above (rliable's task_bootstrap).
using Tasks = std::vector<Groups>;
using TaskStatistic = std::function<double(const Tasks&)>;
Estimate bootstrap_tasks(const Tasks& tasks, const TaskStatistic& statistic,
                         const BootstrapOptions& opt, bool resample_tasks);

// The same bootstrap for a statistic that sees each drawn task through one number: `per_task`
// of its resampled groups, then `combine` of every slot's task and number. Equal to
// bootstrap_tasks with statistic(ts) = combine(the slots' tasks, per_task(ts[i])), draw for draw,
// when per_task is pure (as bootstrap_pure's statistic); faster because a task with few
// possible resamples has its per_task values tabled once instead of computed in every resample.
struct DrawnTasks {
  std::vector<size_t> task;   // the task each slot drew
  std::vector<double> value;  // per_task of the slot's resampled groups
};
struct PerTaskStatistic {
  Statistic per_task;
  std::function<double(const DrawnTasks&)> combine;
};
Estimate bootstrap_per_task(const Tasks& tasks, const PerTaskStatistic& statistic,
                            const BootstrapOptions& opt, bool resample_tasks);

}  // namespace lithe::study::stats

#endif  // LITHE_STUDY_STATS_H_
