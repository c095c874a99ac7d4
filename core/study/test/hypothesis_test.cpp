// The hypothesis test's statistics (docs/analysis.md, "Similarity and transfer" and "Measures
// that survive saturation"): the Mantel permutation test on matrices with known answers, the
// threshold measures on hand-made curves, source selection's ratios, and the same numbers for
// any thread count.
#include <catch2/catch.hpp>
#include <cmath>

#include "../src/mantel.h"
#include "../src/transfer_measures.h"
#include "lithe/study/analysis.h"
#include "lithe/study/test/synthetic_all_pairs.h"

using namespace lithe::study;
using detail::MatrixCell;

namespace {

// All ordered pairs of n labels with similarity sim[r][c] and cell value f(sim).
std::vector<MatrixCell> cells_of(const std::vector<std::vector<double>>& sim,
                                 const std::function<double(size_t, size_t)>& value) {
  std::vector<MatrixCell> cells;
  for (size_t r = 0; r < sim.size(); ++r)
    for (size_t c = 0; c < sim.size(); ++c)
      if (r != c) cells.push_back({r, c, value(r, c)});
  return cells;
}

std::vector<std::vector<double>> random_similarity(size_t n, uint64_t seed) {
  stats::Rng rng(seed);
  std::vector<std::vector<double>> s(n, std::vector<double>(n, 1.0));
  for (size_t r = 0; r < n; ++r)
    for (size_t c = r + 1; c < n; ++c)
      s[r][c] = s[c][r] = static_cast<double>(rng.below(10000)) / 1e4;
  return s;
}

}  // namespace

TEST_CASE("Mantel: a ratio matrix ordered as the similarity is significant at 1/(P+1)",
          "[hypothesis]") {
  const auto sim = random_similarity(8, 3);
  const auto cells = cells_of(sim, [&](size_t r, size_t c) { return 2 * sim[r][c] + 0.5; });
  const auto m = detail::mantel_spearman(sim, cells, 999, 42, 1);
  CHECK(m.rho == Approx(1));
  CHECK(m.test.permutations == 999);
  CHECK(m.test.labels == 8);
  CHECK(m.test.p_greater == Approx(1.0 / 1000));
  CHECK(m.test.p_two_sided == Approx(1.0 / 1000));
  // Reversed: rho -1, not significant one-sided, significant two-sided.
  const auto reversed = cells_of(sim, [&](size_t r, size_t c) { return -sim[r][c]; });
  const auto n = detail::mantel_spearman(sim, reversed, 999, 42, 1);
  CHECK(n.rho == Approx(-1));
  CHECK(n.test.p_greater == Approx(1.0));
  CHECK(n.test.p_two_sided == Approx(1.0 / 1000));
}

TEST_CASE("Mantel: values independent of the similarity are not significant", "[hypothesis]") {
  const auto sim = random_similarity(9, 5);
  stats::Rng noise(11);
  const auto cells =
      cells_of(sim, [&](size_t, size_t) { return static_cast<double>(noise.below(1000)); });
  const auto m = detail::mantel_spearman(sim, cells, 1999, 7, 1);
  CHECK(std::abs(m.rho) < 0.3);
  CHECK(m.test.p_greater > 0.05);
  CHECK(m.test.p_two_sided > 0.05);
}

TEST_CASE("Mantel: a target effect alone is not taken for similarity predicting transfer",
          "[hypothesis]") {
  // Every pair into a target gets that target's level (a pair-dependence the permutations keep:
  // a column's cells move together), and the similarity is unrelated to the levels.
  const size_t n = 10;
  stats::Rng rng(9);
  std::vector<double> level(n);
  for (double& l : level) l = static_cast<double>(rng.below(1000));
  const auto sim = random_similarity(n, 13);
  const auto cells = cells_of(sim, [&](size_t, size_t c) { return level[c]; });
  const auto m = detail::mantel_spearman(sim, cells, 999, 3, 1);
  CHECK(m.test.p_two_sided > 0.05);
}

TEST_CASE("Mantel: the same p-values for any thread count", "[hypothesis]") {
  const auto sim = random_similarity(12, 21);
  stats::Rng noise(4);
  const auto cells = cells_of(sim, [&](size_t r, size_t c) {
    return sim[r][c] + static_cast<double>(noise.below(1000)) / 2000.0;
  });
  const auto one = detail::mantel_spearman(sim, cells, 1000, 99, 1);
  const auto three = detail::mantel_spearman(sim, cells, 1000, 99, 3);
  CHECK(one.rho == three.rho);
  CHECK(one.test.p_greater == three.test.p_greater);
  CHECK(one.test.p_two_sided == three.test.p_two_sided);
  CHECK(one.test.p_greater < 0.05);  // a real but noisy relation
  const auto other_seed = detail::mantel_spearman(sim, cells, 1000, 100, 3);
  CHECK(other_seed.rho == one.rho);
}

TEST_CASE("episodes to threshold on hand-made curves", "[hypothesis]") {
  const std::vector<double> r{0, 0, 10, 10, 10, 0};
  CHECK(detail::episodes_to_threshold(r, 6, 1, 10) == 3);  // the first episode at 10
  CHECK(detail::episodes_to_threshold(r, 6, 2, 10) == 4);  // trailing mean of 2: episode 4
  CHECK(detail::episodes_to_threshold(r, 6, 3, 10) == 5);
  CHECK(detail::episodes_to_threshold(r, 4, 3, 10) == 0);  // not within 4 episodes: censored
  CHECK(detail::episodes_to_threshold(r, 6, 1, 11) == 0);
  CHECK(detail::episodes_to_threshold({20}, 1, 10, 10) == 1);  // fewer than 10 so far: their mean
}

namespace {
// A curve at `low` until episode k (1-based, exclusive), then `high`; episodes of `length` steps
// before and `short_length` after, successful after.
Curve step_curve(Phase phase, std::string source, std::string target, std::string variant,
                 uint64_t run, size_t n, size_t k, double low, double high) {
  Curve c{phase, std::move(source), std::move(target), std::move(variant), run, {}, {}};
  uint64_t steps = 0;
  for (size_t e = 1; e <= n; ++e) {
    const bool solved = e >= k;
    c.reward.push_back(solved ? high : low);
    steps += solved ? 10 : 40;
    c.steps.push_back(steps);
    c.success.push_back(solved ? 1 : 0);
  }
  return c;
}
}  // namespace

TEST_CASE("saturated rewards: threshold episodes, steps, success and length still differ",
          "[hypothesis]") {
  // Both learners end at 200 (ratio near 1 late); transfer solves from episode 3, scratch from
  // episode 21 (one scratch run never within the 20-episode window).
  StudyData d;
  for (uint64_t k = 0; k < 2; ++k)
    d.curves.push_back(step_curve(Phase::scratch, "", "t", kScratchVariant, k, 40, 5, -64, 200));
  d.curves.push_back(step_curve(Phase::transfer, "", "t", kScratchVariant, 0, 40, 21, -64, 200));
  d.curves.push_back(step_curve(Phase::transfer, "", "t", kScratchVariant, 1, 40, 11, -64, 200));
  for (uint64_t k = 0; k < 2; ++k)
    d.curves.push_back(step_curve(Phase::transfer, "s", "t", "default", k, 40, 3, -64, 200));
  AnalysisOptions o;
  o.windows = {20};
  o.head_episodes = 1;  // no smoothing: the first episode at the threshold
  o.bootstrap.resamples = 200;
  const Analysis a = analyze(d, o);
  REQUIRE(a.transfer.size() == 1);
  REQUIRE(a.baseline.size() == 1);
  const auto& m = a.transfer[0];
  // Threshold: 90% of the way from -64 to the best scratch final 200: 173.6.
  CHECK(a.baseline[0].threshold == Approx(-64 + 0.9 * 264));
  CHECK(m.threshold_episodes.at(20)[0][0].value == 3);
  CHECK(m.threshold_steps.at(20)[0][0].value == 40 + 40 + 10);
  CHECK(m.censored.at(20)[0][0].value == 0);
  // Baseline: run 0 censored (21 counts), run 1 at 11: mean 16; gain 16 - 3.
  CHECK(a.baseline[0].threshold_episodes.at(20).value == 16);
  CHECK(a.baseline[0].censored.at(20) == 0.5);
  CHECK(m.threshold_gain.at(20)[0][0].value == 13);
  CHECK(m.threshold_gain.at(20)[0][0].low <= 13);
  // Success: transfer 18 of 20 episodes; scratch (0 + 10) / 2 of 20.
  CHECK(m.success_area.at(20)[0][0].value == Approx(0.9));
  CHECK(a.baseline[0].success_area.at(20).value == Approx(0.25));
  // Length areas: transfer 2*40 + 18*10 = 260; scratch (20*40 + (10*40 + 10*10)) / 2 = 650.
  CHECK(m.length_ratio.at(20)[0][0].value == Approx(260.0 / 650));
}

TEST_CASE("source selection: best, most similar and random sources' ratios, top-5",
          "[hypothesis]") {
  lithe::test::AllPairsShape shape;
  shape.activities = 7;
  shape.seeds = 2;
  shape.episodes = 40;
  AnalysisOptions o;
  o.windows = {40};
  o.bootstrap.resamples = 200;
  o.permutations = 99;
  const Analysis a = analyze(lithe::test::synthetic_all_pairs(shape), o);
  REQUIRE(a.selection.size() == 1);
  const Selection& s = a.selection[0];
  REQUIRE(s.rows.size() == 7);
  for (const SelectionRow& r : s.rows) {
    const size_t t = static_cast<size_t>(std::find(a.targets.begin(), a.targets.end(), r.target) -
                                         a.targets.begin());
    double best = -1e300, sum = 0;
    size_t n = 0;
    for (size_t src = 0; src < a.sources.size(); ++src) {
      const double v = a.transfer[0].ratio.at(40)[src][t].value;
      if (std::isnan(v)) continue;
      best = std::max(best, v);
      sum += v;
      ++n;
    }
    CHECK(r.best_ratio.value == best);
    CHECK(r.random_ratio == Approx(sum / static_cast<double>(n)));
    CHECK(r.chosen_ratio.value <= best);
    CHECK(r.regret == Approx(best - r.chosen_ratio.value));
    CHECK(r.random_top5 == Approx(5.0 / 6));  // six measured sources, no ties
    if (r.hit == 1) CHECK(r.chosen_overlaps_best);
  }
  // Transfer grows with similarity here: the choice beats a random source.
  CHECK(s.top1_ci.value > s.random_top1);
  CHECK(s.top1_ci.low <= s.top1_ci.value);
  CHECK(s.regret_ci.value < s.random_regret);
  CHECK(s.top5_ci.value >= s.top1_ci.value);
}

TEST_CASE("the analysis gives the same numbers on 1 and 4 threads", "[hypothesis]") {
  lithe::test::AllPairsShape shape;
  shape.activities = 6;
  shape.seeds = 2;
  shape.episodes = 40;
  shape.coupling = 5;
  AnalysisOptions o;
  o.windows = {20, 40};
  o.bootstrap.resamples = 100;
  o.permutations = 300;
  const auto d = lithe::test::synthetic_all_pairs(shape);
  o.threads = 1;
  const Analysis one = analyze(d, o);
  o.threads = 4;
  const Analysis four = analyze(d, o);
  auto same = [](const EstimateMatrix& x, const EstimateMatrix& y) {
    for (size_t r = 0; r < x.size(); ++r)
      for (size_t c = 0; c < x[r].size(); ++c) {
        const auto &e = x[r][c], &f = y[r][c];
        if (!(std::isnan(e.value) && std::isnan(f.value)) &&
            (e.value != f.value || e.low != f.low || e.high != f.high))
          return false;
      }
    return true;
  };
  for (uint64_t w : o.windows) {
    CHECK(same(one.transfer[0].ratio.at(w), four.transfer[0].ratio.at(w)));
    CHECK(same(one.transfer[0].threshold_gain.at(w), four.transfer[0].threshold_gain.at(w)));
  }
  REQUIRE(one.correlation.size() == four.correlation.size());
  for (size_t i = 0; i < one.correlation.size(); ++i) {
    CHECK(one.correlation[i].target == four.correlation[i].target);
    CHECK(one.correlation[i].spearman.low == four.correlation[i].spearman.low);
    if (!one.correlation[i].target.empty()) continue;  // the Mantel test is the pooled one's
    REQUIRE_FALSE(std::isnan(one.correlation[i].mantel.p_greater));
    CHECK(one.correlation[i].mantel.p_greater == four.correlation[i].mantel.p_greater);
  }
  REQUIRE(one.improvement.size() == four.improvement.size());
  CHECK(one.improvement[0].probability.low == four.improvement[0].probability.low);
  CHECK(one.missing == four.missing);
}
