// The transfer measures, scratch choice, correlation and source selection on synthetic curves
// whose answers are known in closed form.
#include <catch2/catch.hpp>
#include <cmath>

#include "lithe/sdk/error.h"
#include "lithe/study/analysis.h"

using namespace lithe::study;

namespace {

// A curve of `n` episodes: `early` for the first `k`, `late` afterwards.
Curve curve(std::string study, std::string source, std::string target, std::string variant,
            uint64_t run, size_t n, double late, size_t k = 0, double early = 0) {
  Curve c{*phase(study), std::move(source), std::move(target), std::move(variant), run, {}, {}};
  for (size_t e = 0; e < n; ++e) {
    c.reward.push_back(e < k ? early : late);
    c.steps.push_back(10 * (e + 1));
  }
  return c;
}

AnalysisOptions options() {
  AnalysisOptions o;
  o.windows = {80, 160};
  o.bootstrap.resamples = 500;  // enough for the properties checked here
  return o;
}

SimilarityMatrix similarity(const std::vector<std::string>& names,
                            const std::vector<std::vector<double>>& v) {
  return SimilarityMatrix{"test", names, v};
}

}  // namespace

TEST_CASE("scratch: the run with the highest final reward is the source policy", "[analysis]") {
  CHECK(final_reward({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20},
                     0.1) == Approx(19.5));  // last 2 of 20
  CHECK(final_reward({3, 5}, 0.1) == 5);     // at least one episode
  StudyData d;
  d.curves.push_back(curve("scratch", "", "a", kScratchVariant, 0, 20, -10, 18, -50));  // final -10
  d.curves.push_back(
      curve("scratch", "", "a", kScratchVariant, 1, 20, -5, 19, 100));       // final (100-5)/2
  d.curves.push_back(curve("scratch", "", "a", kScratchVariant, 2, 20, 0));  // final 0
  Analysis a = analyze(d, options());
  REQUIRE(a.scratch.size() == 1);
  const auto& s = a.scratch[0];
  CHECK(s.finals == std::vector<double>{-10, 47.5, 0});
  CHECK(s.chosen_run == 1);
  CHECK(s.final_mean_reward == 47.5);
  CHECK(s.final_over_runs.value == Approx(37.5 / 3));
  CHECK(s.final_over_runs.low <= s.final_over_runs.value);
  CHECK(s.final_over_runs.high >= s.final_over_runs.value);
}

TEST_CASE("transfer measures of a jump-start that is then forgotten", "[analysis]") {
  // Scratch: -54 every episode (10 above the floor of -64). Transfer: -44 for 10 episodes, then
  // -54. Areas: W80 transfer 10*20 + 70*10 = 900, scratch 800; W160 1700 / 1600.
  StudyData d;
  for (uint64_t k = 0; k < 3; ++k) {
    d.curves.push_back(curve("transfer", "", "t", kScratchVariant, k, 160, -54));
    d.curves.push_back(curve("transfer", "s", "t", "default", k, 160, -54, 10, -44));
  }
  Analysis a = analyze(d, options());
  REQUIRE(a.sources == std::vector<std::string>{"s"});
  REQUIRE(a.targets == std::vector<std::string>{"t"});
  REQUIRE(a.transfer.size() == 1);
  const auto& m = a.transfer[0];
  CHECK(m.ratio.at(80)[0][0].value == Approx(900.0 / 800.0));
  CHECK(m.ratio.at(160)[0][0].value == Approx(1700.0 / 1600.0));
  CHECK(m.ratio.at(80)[0][0].low == Approx(900.0 / 800.0));  // identical seeds: no spread
  CHECK(m.jump_start[0][0].value == Approx(10));
  CHECK(m.final_gain.at(80)[0][0].value == Approx(0));
  CHECK(m.forgetting.at(80)[0][0].value == Approx(10));  // all of the jump-start lost
  CHECK(m.ratio_iqm.at(80).value == Approx(900.0 / 800.0));
  // Every transfer run beats every scratch run over the window.
  REQUIRE(!a.improvement.empty());
  CHECK(a.improvement[0].better == "default");
  CHECK(a.improvement[0].worse == kScratchVariant);
  CHECK(a.improvement[0].probability.value == 1.0);
  CHECK(a.missing.empty());
}

TEST_CASE("rewards below the floor: counted, a target without a positive area has no ratio",
          "[analysis]") {
  // Target t: scratch at the floor of -64 with one episode at -100 (area -36 per run, not
  // positive); target u: scratch -54 (area 10 per episode). Source s transfers to both at -44.
  StudyData d;
  for (uint64_t k = 0; k < 3; ++k) {
    d.curves.push_back(curve("transfer", "", "t", kScratchVariant, k, 160, -64, 1, -100));
    d.curves.push_back(curve("transfer", "s", "t", "default", k, 160, -44));
    d.curves.push_back(curve("transfer", "", "u", kScratchVariant, k, 160, -54));
    d.curves.push_back(curve("transfer", "s", "u", "default", k, 160, -44));
  }
  d.curves.push_back(curve("scratch", "", "s", kScratchVariant, 0, 160, -90));  // not counted
  Analysis a = analyze(d, options());
  CHECK(a.floor_check.episodes == 4 * 3 * 160);
  CHECK(a.floor_check.below == 3);  // the scratch study's episodes are not transfer-phase ones
  CHECK(a.floor_check.lowest == -100);
  REQUIRE(a.targets == std::vector<std::string>{"t", "u"});
  const auto& m = a.transfer[0];
  CHECK(std::isnan(m.ratio.at(160)[0][0].value));
  CHECK(m.ratio.at(160)[0][1].value == Approx(2.0));
  // The IQM is over the pairs that have a ratio: u's alone.
  CHECK(m.ratio_iqm.at(160).value == Approx(2.0));
  // With the floor at -264 every area is positive and both targets have ratios.
  AnalysisOptions low = options();
  low.reward_floor = -264;
  const Analysis b = analyze(d, low);
  CHECK(b.floor_check.below == 0);
  CHECK(b.transfer[0].ratio.at(160)[0][0].value == Approx(220.0 * 160 / (200.0 * 160 - 36)));
  CHECK(b.transfer[0].ratio.at(160)[0][1].value == Approx(220.0 / 210.0));
}

TEST_CASE("seed spread gives an interval around the ratio of mean areas", "[analysis]") {
  StudyData d;
  const double transfer_level[] = {-54, -52, -50}, scratch_level[] = {-56, -54, -52};
  for (uint64_t k = 0; k < 3; ++k) {
    d.curves.push_back(curve("transfer", "", "t", kScratchVariant, k, 80, scratch_level[k]));
    d.curves.push_back(curve("transfer", "s", "t", "default", k, 80, transfer_level[k]));
  }
  AnalysisOptions o = options();
  o.windows = {80};
  Analysis a = analyze(d, o);
  const auto& r = a.transfer[0].ratio.at(80)[0][0];
  CHECK(r.value == Approx(12.0 / 10.0));  // mean shifted levels 12 and 10
  CHECK(r.low < r.value);
  CHECK(r.high > r.value);
  // Largest possible resampled ratio: all transfer at 14, all scratch at 8.
  CHECK(r.high <= 14.0 / 8.0);
  CHECK(a.transfer[0].jump_start[0][0].value == Approx(2));
  CHECK(a.transfer[0].forgetting.at(80)[0][0].value == Approx(0));  // flat curves lose nothing
}

TEST_CASE("runs shorter than a window and missing baselines are reported", "[analysis]") {
  StudyData d;
  d.curves.push_back(curve("transfer", "", "t", kScratchVariant, 0, 100, -54));
  d.curves.push_back(curve("transfer", "s", "t", "default", 0, 100, -50));
  d.curves.push_back(curve("transfer", "s", "u", "default", 0, 160, -50));  // no baseline for u
  d.failures.push_back({Phase::transfer, "s", "t", "default", 1, "NaN loss"});
  Analysis a = analyze(d, options());
  CHECK(!std::isnan(a.transfer[0].ratio.at(80)[0][0].value));
  CHECK(std::isnan(a.transfer[0].ratio.at(160)[0][0].value));
  CHECK(std::isnan(a.transfer[0].ratio.at(80)[0][1].value));
  REQUIRE(a.missing.size() == 3);
  CHECK_THAT(a.missing[0], Catch::Contains("NaN loss"));
  auto any = [&](const std::string& s) {
    for (const auto& m : a.missing)
      if (m.find(s) != std::string::npos) return true;
    return false;
  };
  CHECK(any("shorter than the window"));
  CHECK(any("no scratch baseline"));
}

TEST_CASE("duplicate curves and zero windows are refused", "[analysis]") {
  StudyData d;
  d.curves.push_back(curve("scratch", "", "a", kScratchVariant, 0, 5, 0));
  d.curves.push_back(curve("scratch", "", "a", kScratchVariant, 0, 5, 0));
  CHECK_THROWS_AS(analyze(d, options()), lithe::InvalidArgument);
  StudyData reserved;
  reserved.curves.push_back(curve("transfer", "s", "t", kScratchVariant, 0, 5, 0));
  CHECK_THROWS_WITH(analyze(reserved, options()), Catch::Contains("is reserved"));
  StudyData sourceless;
  sourceless.curves.push_back(curve("transfer", "", "t", "default", 0, 5, 0));
  CHECK_THROWS_AS(analyze(sourceless, options()), lithe::InvalidArgument);
  AnalysisOptions o = options();
  o.windows = {0};
  CHECK_THROWS_AS(analyze(StudyData{}, o), lithe::InvalidArgument);
}

namespace {
// Three sources into one target with constant curves: ratio of source i = level_i / 10.
StudyData three_sources(const std::vector<double>& shifted_levels, const SimilarityMatrix& sim) {
  StudyData d;
  const char* names[] = {"s0", "s1", "s2"};
  for (uint64_t k = 0; k < 2; ++k) {
    d.curves.push_back(curve("transfer", "", "t", kScratchVariant, k, 80, -54));
    for (size_t i = 0; i < 3; ++i)
      d.curves.push_back(
          curve("transfer", names[i], "t", "default", k, 80, shifted_levels[i] - 64));
  }
  d.similarity.push_back(sim);
  return d;
}
const std::vector<std::string> kNames{"s0", "s1", "s2", "t"};
}  // namespace

TEST_CASE("source selection: top-1, regret and the random choice's exact expectation",
          "[analysis]") {
  // Ratios 0.5, 1.5, 1.0; similarity to t: 0.2, 0.9, 0.4 -> the most similar is the best.
  auto sim =
      similarity(kNames, {{1, 0, 0, 0.2}, {0, 1, 0, 0.9}, {0, 0, 1, 0.4}, {0.2, 0.9, 0.4, 1}});
  AnalysisOptions o = options();
  o.windows = {80};
  Analysis a = analyze(three_sources({5, 15, 10}, sim), o);
  REQUIRE(a.selection.size() == 1);
  const auto& s = a.selection[0];
  REQUIRE(s.rows.size() == 1);
  CHECK(s.top1 == 1);
  CHECK(s.regret == Approx(0));
  CHECK(s.random_top1 == Approx(1.0 / 3));
  CHECK(s.random_regret == Approx(1.5 - 1.0));  // best minus the mean of 0.5, 1.5, 1.0
  // The correlation over three points: similarity order 0.2 < 0.4 < 0.9 matches ratio order.
  bool pooled = false;
  for (const auto& c : a.correlation)
    if (c.target.empty()) {
      pooled = true;
      CHECK(c.points == 3);
      CHECK(c.spearman.value == Approx(1));
      CHECK(c.pearson.value == Approx(0.35 / std::sqrt(0.26 * 0.5)));  // sxy .35, sxx .26, syy .5
      CHECK(c.slope > 0);
    }
  CHECK(pooled);

  // Ties in similarity share the choice: s0 and s1 equally similar, s1 best.
  auto tied =
      similarity(kNames, {{1, 0, 0, 0.9}, {0, 1, 0, 0.9}, {0, 0, 1, 0.4}, {0.9, 0.9, 0.4, 1}});
  Analysis b = analyze(three_sources({5, 15, 10}, tied), o);
  CHECK(b.selection[0].top1 == Approx(0.5));
  CHECK(b.selection[0].regret == Approx(1.5 - (0.5 + 1.5) / 2));
}

TEST_CASE("probability of improvement between two variants", "[analysis]") {
  StudyData d;
  for (uint64_t k = 0; k < 2; ++k) {
    d.curves.push_back(curve("transfer", "", "t", kScratchVariant, k, 80, -54));
    d.curves.push_back(
        curve("transfer", "s", "t", "a", k, 80, -50 + static_cast<double>(k)));  // 14, 15
    d.curves.push_back(
        curve("transfer", "s", "t", "b", k, 80, -51 + 2.0 * static_cast<double>(k)));  // 13, 15
  }
  AnalysisOptions o = options();
  o.windows = {80};
  Analysis a = analyze(d, o);
  bool found = false;
  for (const auto& i : a.improvement)
    if (i.better == "a" && i.worse == "b") {
      found = true;
      // areas a {14, 15}*80 against b {13, 15}*80: wins 1 + 0.5 + 1 + 0 ... = (1+0)+(1+0.5) = 2.5 /
      // 4
      CHECK(i.probability.value == Approx(2.5 / 4));
      CHECK(i.pairs == 1);
    }
  CHECK(found);
}
