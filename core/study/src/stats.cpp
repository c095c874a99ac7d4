#include "lithe/study/stats.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <numeric>
#include <utility>

#include "lithe/sdk/random.h"

namespace lithe::study::stats {

size_t Rng::below(size_t n) {
  // Reject the top sliver of the range that does not divide evenly by n.
  const uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  uint64_t r;
  do r = next();
  while (r >= limit);
  return static_cast<size_t>(r % n);
}

BelowN::BelowN(size_t n) : n_(n) {
  if (n_ == 0) return;
  limit_ = UINT64_MAX - UINT64_MAX % n_;
  int l = 0;  // ceil(log2 n)
  while (l < 64 && (uint64_t{1} << l) < n_) ++l;
  // m = floor(2^64 (2^l - n) / n) + 1 < 2^64; then floor(r / n) = (t + (r - t) / 2) / 2^(l-1)
  // with t = floor(m r / 2^64) (Granlund and Montgomery 1994, figure 4.1).
  magic_ = static_cast<uint64_t>((((detail::Uint128{1} << l) - n_) << 64) / n_ + 1);
  shift1_ = std::min(l, 1);
  shift2_ = std::max(l - 1, 0);
}

double mean(const std::vector<double>& x) {
  if (x.empty()) return kNaN;
  return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

double sample_sd(const std::vector<double>& x) {
  if (x.size() < 2) return 0;
  const double m = mean(x);
  double v = 0;
  for (double e : x) v += (e - m) * (e - m);
  return std::sqrt(v / static_cast<double>(x.size() - 1));
}

namespace {

// Above this many values a sort goes by radix: the analysis sorts thousands of values in every
// resample of the all-pairs statistics.
constexpr size_t kRadixFrom = 256;

bool any_nan(const std::vector<double>& x) {
  return std::any_of(x.begin(), x.end(), [](double v) { return std::isnan(v); });
}

// The double's bits as an unsigned number in the same order (-0 just below +0).
uint64_t sort_key(double v) {
  uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return (b >> 63) != 0 ? ~b : b | (uint64_t{1} << 63);
}

// The indices of x by ascending value (equal values next to each other), by a least significant
// digit first radix sort of the values' bits, in linear time; a digit every value shares is
// skipped. x holds no NaN.
std::vector<size_t> radix_order(const std::vector<double>& x) {
  const size_t n = x.size();
  std::vector<uint64_t> key(n), key_out(n);
  std::vector<size_t> index(n), index_out(n);
  for (size_t i = 0; i < n; ++i) {
    key[i] = sort_key(x[i]);
    index[i] = i;
  }
  for (int shift = 0; shift < 64 && n > 0; shift += 8) {
    std::array<size_t, 257> start{};
    for (uint64_t k : key) ++start[((k >> shift) & 0xFF) + 1];
    if (start[((key[0] >> shift) & 0xFF) + 1] == n) continue;
    for (size_t d = 0; d < 256; ++d) start[d + 1] += start[d];
    for (size_t i = 0; i < n; ++i) {
      const size_t at = start[(key[i] >> shift) & 0xFF]++;
      key_out[at] = key[i];
      index_out[at] = index[i];
    }
    key.swap(key_out);
    index.swap(index_out);
  }
  return index;
}

}  // namespace

double interquartile_mean(std::vector<double> x) {
  if (x.empty()) return kNaN;
  if (x.size() >= kRadixFrom && !any_nan(x)) {
    // The same sorted values (a -0 and a +0 may swap places, which no sum sees).
    const std::vector<size_t> order = radix_order(x);
    std::vector<double> sorted(x.size());
    for (size_t i = 0; i < x.size(); ++i) sorted[i] = x[order[i]];
    x.swap(sorted);
  } else {
    std::sort(x.begin(), x.end());
  }
  const size_t cut = x.size() / 4;
  return mean(std::vector<double>(x.begin() + static_cast<std::ptrdiff_t>(cut),
                                  x.end() - static_cast<std::ptrdiff_t>(cut)));
}

double quantile(std::vector<double> x, double q) {
  std::sort(x.begin(), x.end());
  return quantile_of_sorted(x, q);
}

double quantile_of_sorted(const std::vector<double>& x, double q) {
  if (x.empty()) return kNaN;
  const double pos = q * static_cast<double>(x.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, x.size() - 1);
  return x[lo] + (pos - static_cast<double>(lo)) * (x[hi] - x[lo]);
}

double quantile_by_selection(std::vector<double>& x, double q) {
  if (x.empty()) return kNaN;
  const double pos = q * static_cast<double>(x.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const auto at = x.begin() + static_cast<std::ptrdiff_t>(lo);
  std::nth_element(x.begin(), at, x.end());
  const double low = *at;
  // The next order statistic is the smallest of what nth_element put after position lo.
  const double high = lo + 1 < x.size() ? *std::min_element(at + 1, x.end()) : low;
  return low + (pos - static_cast<double>(lo)) * (high - low);
}

std::vector<double> average_ranks(const std::vector<double>& x) {
  // Sorted by value (the order among equal values does not change their shared rank). A NaN,
  // which no order places, goes where std::sort leaves it, as it always has.
  std::vector<size_t> order(x.size());
  if (x.size() >= kRadixFrom && !any_nan(x)) {
    order = radix_order(x);
  } else {
    std::vector<std::pair<double, size_t>> pairs(x.size());
    for (size_t i = 0; i < x.size(); ++i) pairs[i] = {x[i], i};
    std::sort(pairs.begin(), pairs.end());
    for (size_t i = 0; i < x.size(); ++i) order[i] = pairs[i].second;
  }
  std::vector<double> rank(x.size());
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j + 1 < order.size() && x[order[j + 1]] == x[order[i]]) ++j;
    const double r = (static_cast<double>(i + j) / 2.0) + 1.0;  // mean of ranks i+1 .. j+1
    for (size_t k = i; k <= j; ++k) rank[order[k]] = r;
    i = j + 1;
  }
  return rank;
}

DrawnRanks::DrawnRanks(std::vector<double> values) : values_(std::move(values)) {
  if (any_nan(values_)) return;
  order_.resize(values_.size());
  std::iota(order_.begin(), order_.end(), 0);
  std::stable_sort(order_.begin(), order_.end(),
                   [&](size_t a, size_t b) { return values_[a] < values_[b]; });
}

std::vector<double> DrawnRanks::operator()(const std::vector<size_t>& drawn) const {
  if (order_.empty() && !values_.empty()) {
    std::vector<double> x(drawn.size());
    for (size_t i = 0; i < drawn.size(); ++i) x[i] = values_[drawn[i]];
    return average_ranks(x);
  }
  std::vector<size_t> count(values_.size(), 0);
  for (size_t e : drawn) ++count[e];
  std::vector<double> rank_of(values_.size());
  size_t before = 0;  // drawn values below the tie group
  for (size_t k = 0; k < order_.size();) {
    size_t end = k, c = 0;
    for (; end < order_.size() && values_[order_[end]] == values_[order_[k]]; ++end)
      c += count[order_[end]];
    if (c > 0) {
      // average_ranks' expression, for positions before .. before + c - 1.
      const double r = (static_cast<double>(before + (before + c - 1)) / 2.0) + 1.0;
      for (size_t i = k; i < end; ++i) rank_of[order_[i]] = r;
    }
    before += c;
    k = end;
  }
  std::vector<double> rank(drawn.size());
  for (size_t i = 0; i < drawn.size(); ++i) rank[i] = rank_of[drawn[i]];
  return rank;
}

double pearson(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 2) return kNaN;
  const double mx = mean(x), my = mean(y);
  double sxy = 0, sxx = 0, syy = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
    syy += (y[i] - my) * (y[i] - my);
  }
  if (sxx <= 0 || syy <= 0) return kNaN;
  return sxy / std::sqrt(sxx * syy);
}

double spearman(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size()) return kNaN;
  return pearson(average_ranks(x), average_ranks(y));
}

double probability_of_improvement(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.empty() || y.empty()) return kNaN;
  double wins = 0;
  for (double a : x)
    for (double b : y) wins += a > b ? 1.0 : (a == b ? 0.5 : 0.0);
  return wins / static_cast<double>(x.size() * y.size());
}

namespace {

std::vector<BelowN> divisors(const Groups& groups) {
  std::vector<BelowN> below;
  below.reserve(groups.size());
  for (const auto& g : groups) below.emplace_back(g.size());
  return below;
}

// One resample of `groups` into `drawn` (shaped like it): each value drawn in turn, group by
// group.
void draw_groups(const Groups& groups, const std::vector<BelowN>& below, Rng& rng, Groups& drawn) {
  for (size_t k = 0; k < groups.size(); ++k)
    for (double& v : drawn[k]) v = groups[k][below[k](rng)];
}

// How many ordered resamples `groups` can give (the product of size^size over its groups), or 0
// when more than `limit`.
uint64_t resample_count(const Groups& groups, uint64_t limit) {
  uint64_t count = 1;
  for (const auto& g : groups)
    for (size_t v = 0; v < g.size(); ++v) {
      if (count > limit / g.size()) return 0;
      count *= g.size();
    }
  return count;
}

// The same resample as draw_groups, as a number: one digit (base the group's size) per drawn
// value, in the order they are drawn, the first most significant.
uint64_t draw_code(const Groups& groups, const std::vector<BelowN>& below, Rng& rng) {
  uint64_t code = 0;
  for (size_t k = 0; k < groups.size(); ++k)
    for (size_t v = 0; v < groups[k].size(); ++v) code = code * groups[k].size() + below[k](rng);
  return code;
}

// The statistic of the resample each code stands for.
std::vector<double> replicate_table(const Groups& groups, const Statistic& statistic,
                                    uint64_t count) {
  std::vector<double> table(count);
  Groups drawn = groups;
  for (uint64_t code = 0; code < count; ++code) {
    uint64_t rest = code;
    for (size_t k = groups.size(); k-- > 0;)
      for (size_t v = groups[k].size(); v-- > 0;) {
        drawn[k][v] = groups[k][rest % groups[k].size()];
        rest /= groups[k].size();
      }
    table[code] = statistic(drawn);
  }
  return table;
}

// The k-th smallest (from 0) of values with counts, sorted by value.
double order_statistic(const std::vector<std::pair<double, uint64_t>>& sorted, uint64_t k) {
  for (const auto& [value, count] : sorted) {
    if (k < count) return value;
    k -= count;
  }
  return kNaN;  // k beyond the sample: not asked for
}

// quantile_by_selection of the replicates the counted values stand for.
double quantile_of_counted(const std::vector<std::pair<double, uint64_t>>& sorted, uint64_t total,
                           double q) {
  const double pos = q * static_cast<double>(total - 1);
  const auto lo = static_cast<uint64_t>(std::floor(pos));
  const double low = order_statistic(sorted, lo);
  const double high = lo + 1 < total ? order_statistic(sorted, lo + 1) : low;
  return low + (pos - static_cast<double>(lo)) * (high - low);
}

// The percentile interval of replicates given as a table of values and how often each was drawn,
// as bootstrap_tasks takes it from the replicates themselves.
void interval_of_counts(const std::vector<double>& table, const std::vector<uint64_t>& counts,
                        const BootstrapOptions& opt, Estimate& e) {
  std::vector<std::pair<double, uint64_t>> drawn;
  uint64_t total = 0;
  for (size_t c = 0; c < table.size(); ++c)
    if (counts[c] > 0 && !std::isnan(table[c])) {
      drawn.emplace_back(table[c], counts[c]);
      total += counts[c];
    }
  if (total * 2 < opt.resamples) return;
  std::sort(drawn.begin(), drawn.end());
  const double tail = (1.0 - opt.confidence) / 2.0;
  e.low = quantile_of_counted(drawn, total, tail);
  e.high = quantile_of_counted(drawn, total, 1.0 - tail);
}

// The percentile interval of the defined replicates (reorders them).
void interval_of(std::vector<double>& replicates, const BootstrapOptions& opt, Estimate& e) {
  if (replicates.size() * 2 < opt.resamples) return;
  const double tail = (1.0 - opt.confidence) / 2.0;
  e.low = quantile_by_selection(replicates, tail);
  e.high = quantile_by_selection(replicates, 1.0 - tail);
}

}  // namespace

Estimate bootstrap(const Groups& groups, const Statistic& statistic, const BootstrapOptions& opt) {
  return bootstrap_tasks(
      Tasks{groups}, [&](const Tasks& t) { return statistic(t[0]); }, opt, false);
}

Estimate bootstrap_pure(const Groups& groups, const Statistic& statistic,
                        const BootstrapOptions& opt) {
  const uint64_t count = resample_count(groups, opt.resamples);
  if (count == 0 || opt.resamples == 0) return bootstrap(groups, statistic, opt);
  Estimate e;
  e.value = statistic(groups);
  const std::vector<double> table = replicate_table(groups, statistic, count);
  const std::vector<BelowN> below = divisors(groups);
  std::vector<uint64_t> counts(count, 0);
  Rng rng(opt.seed);
  for (uint64_t r = 0; r < opt.resamples; ++r) ++counts[draw_code(groups, below, rng)];
  interval_of_counts(table, counts, opt, e);
  return e;
}

Estimate bootstrap_tasks(const Tasks& tasks, const TaskStatistic& statistic,
                         const BootstrapOptions& opt, bool resample_tasks) {
  Estimate e;
  e.value = statistic(tasks);
  if (tasks.empty() || opt.resamples == 0) return e;
  Rng rng(opt.seed);
  const BelowN pick(tasks.size());
  std::vector<std::vector<BelowN>> below;
  for (const auto& t : tasks) below.push_back(divisors(t));
  std::vector<double> replicates;
  replicates.reserve(opt.resamples);
  Tasks drawn(tasks.size());
  for (uint64_t r = 0; r < opt.resamples; ++r) {
    for (size_t t = 0; t < tasks.size(); ++t) {
      const size_t source = resample_tasks ? pick(rng) : t;
      Groups& g = drawn[t];
      g.resize(tasks[source].size());
      for (size_t k = 0; k < g.size(); ++k) g[k].resize(tasks[source][k].size());
      draw_groups(tasks[source], below[source], rng, g);
    }
    const double s = statistic(drawn);
    if (!std::isnan(s)) replicates.push_back(s);
  }
  interval_of(replicates, opt, e);
  return e;
}

namespace {

// Tables of at most this many values in all (8 MB): they are read at random, and beyond the
// caches a lookup costs more than computing the value.
constexpr uint64_t kTableValues = uint64_t{1} << 20;

// The tasks of bootstrap_per_task laid out flat, in task order, so that what one draw touches
// sits in a few cache lines (a task's own vectors are scattered over the heap): every group's
// values and divisor, and each task's per_task value of every resample when they are few enough
// to table.
class FlatTasks {
 public:
  FlatTasks(const Tasks& tasks, const Statistic& per_task, uint64_t resamples)
      : first_group_{0}, first_entry_{0} {
    std::vector<uint64_t> counts;
    uint64_t total = 0;
    for (const auto& t : tasks) {
      for (const auto& g : t) {
        group_start_.push_back(values_.size());
        below_.emplace_back(g.size());
        values_.insert(values_.end(), g.begin(), g.end());
      }
      first_group_.push_back(below_.size());
      // Tabled when it costs fewer calls than the resamples would.
      counts.push_back(resample_count(t, resamples / 2));
      total += counts.back();
    }
    for (size_t t = 0; t < tasks.size(); ++t) {
      if (counts[t] > 0 && total <= kTableValues) {
        const std::vector<double> table = replicate_table(tasks[t], per_task, counts[t]);
        table_.insert(table_.end(), table.begin(), table.end());
      }
      first_entry_.push_back(table_.size());
    }
  }

  // Task t resampled: its per_task value, from the table or computed on `drawn`.
  double draw(size_t t, Rng& rng, const Statistic& per_task, Groups& drawn) const {
    const size_t g0 = first_group_[t], g1 = first_group_[t + 1];
    if (first_entry_[t + 1] > first_entry_[t]) {
      uint64_t code = 0;
      for (size_t g = g0; g < g1; ++g)
        for (size_t v = 0; v < below_[g].n(); ++v) code = code * below_[g].n() + below_[g](rng);
      return table_[first_entry_[t] + code];
    }
    drawn.resize(g1 - g0);
    for (size_t g = g0; g < g1; ++g) {
      std::vector<double>& d = drawn[g - g0];
      d.resize(below_[g].n());
      for (double& v : d) v = values_[group_start_[g] + below_[g](rng)];
    }
    return per_task(drawn);
  }

 private:
  std::vector<double> values_;       // every group's values, one group after another
  std::vector<BelowN> below_;        // per group
  std::vector<size_t> group_start_;  // per group, its first value
  std::vector<size_t> first_group_;  // per task and one past the last: its first group
  std::vector<double> table_;        // the tabled tasks' values, one task after another
  std::vector<size_t> first_entry_;  // per task and one past the last: its first table entry
};

}  // namespace

Estimate bootstrap_per_task(const Tasks& tasks, const PerTaskStatistic& statistic,
                            const BootstrapOptions& opt, bool resample_tasks) {
  DrawnTasks slots{std::vector<size_t>(tasks.size()), std::vector<double>(tasks.size())};
  for (size_t t = 0; t < tasks.size(); ++t) {
    slots.task[t] = t;
    slots.value[t] = statistic.per_task(tasks[t]);
  }
  Estimate e;
  e.value = statistic.combine(slots);
  if (tasks.empty() || opt.resamples == 0) return e;
  const FlatTasks flat(tasks, statistic.per_task, opt.resamples);
  Rng rng(opt.seed);
  const BelowN pick(tasks.size());
  Groups drawn;
  std::vector<double> replicates;
  replicates.reserve(opt.resamples);
  for (uint64_t r = 0; r < opt.resamples; ++r) {
    for (size_t i = 0; i < tasks.size(); ++i) {
      const size_t t = resample_tasks ? pick(rng) : i;
      slots.task[i] = t;
      slots.value[i] = flat.draw(t, rng, statistic.per_task, drawn);
    }
    const double s = statistic.combine(slots);
    if (!std::isnan(s)) replicates.push_back(s);
  }
  interval_of(replicates, opt, e);
  return e;
}

}  // namespace lithe::study::stats
