#include "lithe/study/stats.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <utility>

#include "lithe/sdk/random.h"

namespace lithe::study::stats {

uint64_t Rng::next() { return splitmix64_next(state_); }

size_t Rng::below(size_t n) {
  // Reject the top sliver of the range that does not divide evenly by n.
  const uint64_t limit = UINT64_MAX - UINT64_MAX % n;
  uint64_t r;
  do r = next();
  while (r >= limit);
  return static_cast<size_t>(r % n);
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

double interquartile_mean(std::vector<double> x) {
  if (x.empty()) return kNaN;
  std::sort(x.begin(), x.end());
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
  // Sorted by value (the order among equal values does not change their shared rank).
  std::vector<std::pair<double, size_t>> order(x.size());
  for (size_t i = 0; i < x.size(); ++i) order[i] = {x[i], i};
  std::sort(order.begin(), order.end());
  std::vector<double> rank(x.size());
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j + 1 < order.size() && order[j + 1].first == order[i].first) ++j;
    const double r = (static_cast<double>(i + j) / 2.0) + 1.0;  // mean of ranks i+1 .. j+1
    for (size_t k = i; k <= j; ++k) rank[order[k].second] = r;
    i = j + 1;
  }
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

Estimate bootstrap(const Groups& groups, const Statistic& statistic, const BootstrapOptions& opt) {
  return bootstrap_tasks(
      Tasks{groups}, [&](const Tasks& t) { return statistic(t[0]); }, opt, false);
}

Estimate bootstrap_tasks(const Tasks& tasks, const TaskStatistic& statistic,
                         const BootstrapOptions& opt, bool resample_tasks) {
  Estimate e;
  e.value = statistic(tasks);
  if (tasks.empty() || opt.resamples == 0) return e;
  Rng rng(opt.seed);
  std::vector<double> replicates;
  replicates.reserve(opt.resamples);
  Tasks drawn(tasks.size());
  for (uint64_t r = 0; r < opt.resamples; ++r) {
    for (size_t t = 0; t < tasks.size(); ++t) {
      const Groups& source = tasks[resample_tasks ? rng.below(tasks.size()) : t];
      Groups& g = drawn[t];
      g.resize(source.size());
      for (size_t k = 0; k < source.size(); ++k) {
        g[k].resize(source[k].size());
        for (double& v : g[k]) v = source[k][rng.below(source[k].size())];
      }
    }
    const double s = statistic(drawn);
    if (!std::isnan(s)) replicates.push_back(s);
  }
  if (replicates.size() * 2 < opt.resamples) return e;
  const double tail = (1.0 - opt.confidence) / 2.0;
  e.low = quantile_by_selection(replicates, tail);
  e.high = quantile_by_selection(replicates, 1.0 - tail);
  return e;
}

}  // namespace lithe::study::stats
