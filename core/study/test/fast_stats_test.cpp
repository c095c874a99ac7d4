// The analysis' fast paths against the reference paths they replace, on random inputs: the same
// numbers, bit for bit (the results of a study must not move when its analysis gets faster).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <numeric>

#include "lithe/study/stats.h"

using namespace lithe::study::stats;

namespace {

// Equal as stored numbers: the same bits, NaN equal to NaN.
bool same(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }

bool same(const Estimate& a, const Estimate& b) {
  return same(a.value, b.value) && same(a.low, b.low) && same(a.high, b.high);
}

// Values with ties (a few distinct levels), both zeros and the odd exact repeat.
double tied_value(Rng& rng) {
  const uint64_t r = rng.below(1000);
  if (r < 20) return r < 10 ? 0.0 : -0.0;
  if (r < 300) return static_cast<double>(rng.below(7)) - 3.0;
  return static_cast<double>(rng.below(1u << 20)) / 4096.0 - 100.0;
}

std::vector<double> group(Rng& rng, size_t size) {
  std::vector<double> g(size);
  for (double& v : g) v = tied_value(rng);
  return g;
}

double ratio(const Groups& g) {
  const double d = mean(g[1]);
  return d > 0 ? mean(g[0]) / d : kNaN;
}

}  // namespace

TEST_CASE("BelowN draws what Rng::below draws", "[stats][fast]") {
  std::vector<uint64_t> ns{1,
                           2,
                           3,
                           5,
                           7,
                           10,
                           91,
                           8190,
                           1 << 20,
                           4294967297,
                           1ULL << 63,
                           (1ULL << 63) + 1,
                           UINT64_MAX - 1,
                           UINT64_MAX};
  Rng pick(99);
  for (int i = 0; i < 200; ++i) ns.push_back(1 + pick.next() % (i % 2 ? 1000 : UINT64_MAX));
  for (uint64_t n : ns) {
    Rng a(n * 7 + 1), b(n * 7 + 1);
    const BelowN below(n);
    bool equal = true;
    for (int k = 0; k < 2000; ++k) equal = equal && a.below(n) == below(b);
    INFO("n = " << n);
    CHECK(equal);
  }
}

TEST_CASE("bootstrap_pure gives bootstrap's estimate, tabled or not", "[stats][fast]") {
  Rng rng(5);
  auto difference = [](const Groups& g) { return mean(g[0]) - mean(g[1]); };
  for (int trial = 0; trial < 60; ++trial) {
    // Up to 4 values per group: few enough resamples to table; 6 to 8: drawn one by one.
    const size_t most = trial % 3 == 0 ? 8 : 4;
    const Groups g{group(rng, 1 + rng.below(most)), group(rng, 1 + rng.below(most))};
    const BootstrapOptions opt{1 + rng.below(3000), rng.next(), trial % 2 ? 0.95 : 0.8};
    INFO("trial " << trial);
    CHECK(same(bootstrap_pure(g, ratio, opt), bootstrap(g, ratio, opt)));
    CHECK(same(bootstrap_pure(g, difference, opt), bootstrap(g, difference, opt)));
    CHECK(same(bootstrap_pure(
                   {g[0]}, [](const Groups& x) { return mean(x[0]); }, opt),
               bootstrap(
                   {g[0]}, [](const Groups& x) { return mean(x[0]); }, opt)));
  }
}

TEST_CASE("bootstrap_per_task gives bootstrap_tasks' estimate of the composed statistic",
          "[stats][fast]") {
  Rng rng(8);
  for (int trial = 0; trial < 40; ++trial) {
    Tasks tasks(1 + rng.below(trial % 4 == 0 ? 600 : 40));
    for (auto& t : tasks) {  // {x}, then two groups: 3 values (tabled) or 6 (drawn)
      const size_t size = rng.below(5) == 0 ? 6 : 3;
      t = {{tied_value(rng)}, group(rng, size), group(rng, size)};
    }
    // The per-task value: the ratio of the second group's mean to the third's.
    auto pair_ratio = [](const Groups& g) { return ratio({g[1], g[2]}); };
    auto spearman_of = [&](const DrawnTasks& d) {
      std::vector<double> x;
      for (size_t t : d.task) x.push_back(tasks[t][0][0]);
      return spearman(x, d.value);
    };
    auto iqm_of = [](const DrawnTasks& d) { return interquartile_mean(d.value); };
    // The same statistics as bootstrap_tasks sees them: of the resampled tasks themselves.
    auto spearman_ref = [&](const Tasks& ts) {
      std::vector<double> x, y;
      for (const auto& t : ts) {
        x.push_back(t[0][0]);
        y.push_back(pair_ratio(t));
      }
      return spearman(x, y);
    };
    auto iqm_ref = [&](const Tasks& ts) {
      std::vector<double> y;
      for (const auto& t : ts) y.push_back(pair_ratio(t));
      return interquartile_mean(y);
    };
    const BootstrapOptions opt{1 + rng.below(400), rng.next(), 0.95};
    const bool draw_tasks = trial % 2 == 0;
    INFO("trial " << trial << ", " << tasks.size() << " tasks");
    CHECK(same(bootstrap_per_task(tasks, {pair_ratio, spearman_of}, opt, draw_tasks),
               bootstrap_tasks(tasks, spearman_ref, opt, draw_tasks)));
    CHECK(same(bootstrap_per_task(tasks, {pair_ratio, iqm_of}, opt, draw_tasks),
               bootstrap_tasks(tasks, iqm_ref, opt, draw_tasks)));
  }
}

TEST_CASE("ranks and the interquartile mean of large samples are the comparison sort's",
          "[stats][fast]") {
  Rng rng(13);
  for (size_t n : {255, 256, 257, 1000, 8190}) {
    const std::vector<double> x = group(rng, n);
    // Reference: the definition (1 + how many are smaller + half the other equal ones).
    std::vector<double> sorted = x;
    std::sort(sorted.begin(), sorted.end());
    std::vector<double> expected(n);
    for (size_t i = 0; i < n; ++i) {
      const auto lo = std::lower_bound(sorted.begin(), sorted.end(), x[i]) - sorted.begin();
      const auto hi = std::upper_bound(sorted.begin(), sorted.end(), x[i]) - sorted.begin();
      expected[i] = static_cast<double>(lo + hi - 1) / 2.0 + 1.0;
    }
    INFO(n << " values");
    CHECK(average_ranks(x) == expected);
    const size_t cut = n / 4;
    const double middle = std::accumulate(sorted.begin() + static_cast<std::ptrdiff_t>(cut),
                                          sorted.end() - static_cast<std::ptrdiff_t>(cut), 0.0) /
                          static_cast<double>(n - 2 * cut);
    CHECK(same(interquartile_mean(x), middle));
  }
}

TEST_CASE("DrawnRanks ranks drawn entries as average_ranks ranks their values", "[stats][fast]") {
  Rng rng(21);
  for (size_t n : {1, 3, 90, 1000}) {
    std::vector<double> values = group(rng, n);
    if (n == 90) values[7] = kNaN;  // ranked by average_ranks itself
    const DrawnRanks ranks(values);
    for (int trial = 0; trial < 20; ++trial) {
      std::vector<size_t> drawn(1 + rng.below(2 * n));
      std::vector<double> x(drawn.size());
      for (size_t i = 0; i < drawn.size(); ++i) x[i] = values[drawn[i] = rng.below(n)];
      INFO(n << " values, trial " << trial);
      const std::vector<double> expected = average_ranks(x), got = ranks(drawn);
      CHECK(std::equal(got.begin(), got.end(), expected.begin(), expected.end(),
                       [](double a, double b) { return same(a, b); }));
    }
  }
}
