// The statistics against values computed by hand (the arithmetic is in the comments) and the
// bootstrap against the exact distributions of tiny samples.
#include <catch2/catch.hpp>
#include <cmath>

#include "lithe/study/stats.h"

using namespace lithe::study::stats;

TEST_CASE("interquartile mean drops floor(n/4) values at each end, as scipy's trim_mean",
          "[stats]") {
  CHECK(interquartile_mean({8, 1, 7, 2, 6, 3, 5, 4}) == Approx(4.5));  // mean(3,4,5,6)
  CHECK(interquartile_mean({1, 2, 3, 4, 100}) == Approx(3.0));         // mean(2,3,4)
  CHECK(interquartile_mean({1, 2, 3}) == Approx(2.0));                 // nothing cut
  CHECK(std::isnan(interquartile_mean({})));
}

TEST_CASE("quantile interpolates linearly between order statistics", "[stats]") {
  CHECK(quantile({4, 1, 3, 2}, 0.25) == Approx(1.75));    // position 0.75 between 1 and 2
  CHECK(quantile({4, 1, 3, 2}, 0.975) == Approx(3.925));  // position 2.925
  CHECK(quantile({5}, 0.5) == 5);
}

TEST_CASE("ties share the average of their ranks", "[stats]") {
  CHECK(average_ranks({10, 20, 20, 30}) == std::vector<double>{1, 2.5, 2.5, 4});
  CHECK(average_ranks({3, 3, 3}) == std::vector<double>{2, 2, 2});
}

TEST_CASE("Pearson and Spearman on small samples", "[stats]") {
  // x = 1,2,3, y = 2,4,7: sxy = 5, sxx = 2, syy = 114/9.
  CHECK(pearson({1, 2, 3}, {2, 4, 7}) == Approx(5.0 / std::sqrt(2.0 * 114.0 / 9.0)));
  // y ranks 1,2,3.5,5,3.5 against 1..5: sxy = 8, sxx = 10, syy = 9.5 (scipy.stats.spearmanr
  // gives 0.8207826816681233).
  CHECK(spearman({1, 2, 3, 4, 5}, {5, 6, 7, 8, 7}) == Approx(8.0 / std::sqrt(95.0)));
  CHECK(spearman({1, 2, 3, 4}, {1, 4, 9, 16}) == Approx(1.0));
  CHECK(spearman({1, 2, 3, 4}, {4, 3, 2, 1}) == Approx(-1.0));
  CHECK(std::isnan(pearson({1, 2, 3}, {5, 5, 5})));
  CHECK(std::isnan(pearson({1}, {2})));
}

TEST_CASE("probability of improvement counts wins and half the ties over all pairs", "[stats]") {
  CHECK(probability_of_improvement({1, 2, 3}, {2, 2}) == Approx(0.5));        // (0+0+.5+.5+1+1)/6
  CHECK(probability_of_improvement({3, 4}, {1, 2, 3}) == Approx(5.5 / 6.0));  // 2.5 + 3
  CHECK(probability_of_improvement({0}, {1}) == 0);
}

TEST_CASE("bootstrap: constant data give a point interval", "[stats][bootstrap]") {
  auto e = bootstrap({{2, 2, 2}, {4, 4}}, [](const Groups& g) { return mean(g[0]) / mean(g[1]); },
                     {1000, 7, 0.95});
  CHECK(e.value == 0.5);
  CHECK(e.low == 0.5);
  CHECK(e.high == 0.5);
}

TEST_CASE("bootstrap resamples each group with replacement and independently",
          "[stats][bootstrap]") {
  // Two draws from {0, 1}: the mean is 0 with probability 1/4; both groups at 0: 1/16.
  size_t zero_a = 0, zero_both = 0, calls = 0;
  auto e = bootstrap({{0, 1}, {0, 1}},
                     [&](const Groups& g) {
                       ++calls;
                       zero_a += mean(g[0]) == 0;
                       zero_both += mean(g[0]) == 0 && mean(g[1]) == 0;
                       return mean(g[0]);
                     },
                     {10000, 3, 0.95});
  REQUIRE(calls == 10001);  // the data once, then each resample
  // Binomial standard deviations: 43 and 24; allow 4 of them.
  CHECK(std::abs(static_cast<double>(zero_a) - 2500.0) < 4 * 43);
  CHECK(std::abs(static_cast<double>(zero_both) - 625.0) < 4 * 24);
  CHECK(e.value == 0.5);
  CHECK(e.low == 0);  // the 2.5% and 97.5% points of {0: 1/4, .5: 1/2, 1: 1/4}
  CHECK(e.high == 1);
}

TEST_CASE("bootstrap is deterministic for a seed and differs across seeds", "[stats][bootstrap]") {
  const Groups g{{1.0, 4.0, 2.5, 8.0, 3.0}, {2.0, 2.5, 1.0}};
  auto diff = [](const Groups& x) { return mean(x[0]) - mean(x[1]); };
  auto a = bootstrap(g, diff, {2000, 11, 0.95});
  auto b = bootstrap(g, diff, {2000, 11, 0.95});
  auto c = bootstrap(g, diff, {2000, 12, 0.95});
  CHECK(a.low == b.low);
  CHECK(a.high == b.high);
  CHECK((a.low != c.low || a.high != c.high));
  CHECK(a.low < a.value);
  CHECK(a.value < a.high);
  // python3 core/study/test/bootstrap_reference.py (an independent implementation of the documented
  // procedure) prints -0.10000000000000009 4.266666666666666.
  CHECK(a.low == Approx(-0.10000000000000009));
  CHECK(a.high == Approx(4.266666666666666));
}

TEST_CASE("bootstrap over tasks draws the tasks too only when asked", "[stats][bootstrap]") {
  const Tasks tasks{{{0.0}}, {{1.0}}};
  auto avg = [](const Tasks& ts) {
    double s = 0;
    for (const auto& t : ts) s += t[0][0];
    return s / static_cast<double>(ts.size());
  };
  auto fixed = bootstrap_tasks(tasks, avg, {4000, 5, 0.95}, false);
  CHECK(fixed.low == 0.5);
  CHECK(fixed.high == 0.5);
  auto drawn = bootstrap_tasks(tasks, avg, {4000, 5, 0.95}, true);
  CHECK(drawn.low == 0);
  CHECK(drawn.high == 1);
}

TEST_CASE("bootstrap leaves undefined replicates out and gives no interval when most are",
          "[stats][bootstrap]") {
  // Spearman of two points resampled from two: half the replicates repeat one point (NaN).
  auto e = bootstrap_tasks(
      {{{0.0}, {0.0}}, {{1.0}, {1.0}}},
      [](const Tasks& ts) {
        std::vector<double> x, y;
        for (const auto& t : ts) x.push_back(t[0][0]), y.push_back(t[1][0]);
        return spearman(x, y);
      },
      {1000, 1, 0.95}, true);
  CHECK(e.value == Approx(1.0));
  // About half the replicates are defined (all equal to 1) -- or too few: either way no
  // interval other than [1, 1] may come out.
  CHECK((std::isnan(e.low) || (e.low == Approx(1.0) && e.high == Approx(1.0))));
}

TEST_CASE("Rng::below stays in range and covers it", "[stats]") {
  Rng rng(42);
  std::vector<int> seen(7, 0);
  for (int i = 0; i < 7000; ++i) ++seen.at(rng.below(7));
  for (int n : seen) CHECK(n > 800);
}
