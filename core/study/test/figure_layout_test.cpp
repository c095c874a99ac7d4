// The figures' layout: the clustering order on a matrix whose answer is known by hand, labels
// short and unique over BEHAVIOR-100's names, one colour per source across every gnuplot plot,
// and ratio cells whose interval includes 1 drawn muted.
#include "lithe/study/figure_layout.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "lithe/study/report.h"
#include "lithe/study/test/study_files.h"
#include "lithe/study/test/synthetic_study.h"

using namespace lithe::study;
using lithe::test::slurp;
namespace fs = std::filesystem;

namespace {

// Similarity 1 - |x_i - x_j| / 10 of points on a line.
std::vector<std::vector<double>> line_similarity(const std::vector<double>& x) {
  std::vector<std::vector<double>> s(x.size(), std::vector<double>(x.size()));
  for (size_t i = 0; i < x.size(); ++i)
    for (size_t j = 0; j < x.size(); ++j) s[i][j] = 1 - std::abs(x[i] - x[j]) / 10;
  return s;
}

AnalysisOptions quick() {
  AnalysisOptions o;
  o.windows = {20, 40};
  o.bootstrap.resamples = 300;
  return o;
}

// The synthetic study drawn; the gnuplot script's text, or "" without gnuplot. Its window ->
// cupboard transfer runs (default variant) learn exactly as the scratch baseline: a ratio whose
// interval includes 1.
std::string drawn_script(const fs::path& dir, Analysis* analysis = nullptr) {
  StudyData d = lithe::test::synthetic_study();
  std::map<uint64_t, std::vector<double>> baseline;
  for (const auto& c : d.curves)
    if (c.study == Phase::transfer && c.source.empty() && c.target == "cleaning_kitchen_cupboard")
      baseline[c.run] = c.reward;
  for (auto& c : d.curves)
    if (c.source == "locking_every_window" && c.target == "cleaning_kitchen_cupboard" &&
        c.variant == "default")
      c.reward = baseline.at(c.run);
  write_inputs(dir, d);
  const ReportOutcome out = write_outputs(dir, d, quick(), build_provenance(), nullptr, {});
  if (analysis) *analysis = out.analysis;
  if (!gnuplot_available()) return "";
  return slurp(dir / "figures" / "data" / "figures.gp");
}

}  // namespace

TEST_CASE("the clustering order joins the closest activities first (average linkage)",
          "[report][figures]") {
  // Points 7, 0, 8, 1, 3: {7, 8} and {0, 1} tie at 0.1 (the pair listed first merges first),
  // then 3 joins {0, 1} (mean distance 0.25 against 0.45), and the two clusters last.
  CHECK(cluster_order(line_similarity({7, 0, 8, 1, 3})) == std::vector<size_t>{0, 2, 1, 3, 4});
  // 5.7 and 4.7 join first (0.1), then 7.8 and 6.7 (0.11); average linkage then joins the two
  // pairs (mean distance 0.205), where single linkage would chain 6.7 onto {5.7, 4.7} (0.1)
  // before 7.8 (order 0 1 3 4 2). Merge heights checked against scipy's linkage('average').
  CHECK(cluster_order(line_similarity({1.4, 5.7, 7.8, 4.7, 6.7})) ==
        std::vector<size_t>{0, 1, 3, 2, 4});
  // An unknown similarity is the largest distance: its activity joins last.
  auto s = line_similarity({0, 1, 2});
  s[0][1] = s[1][0] = s[0][2] = s[2][0] = NAN;
  CHECK(cluster_order(s) == std::vector<size_t>{0, 1, 2});
  CHECK(cluster_order({}).empty());
}

TEST_CASE("labels are short, unique and deterministic over BEHAVIOR-100", "[report][figures]") {
  std::ifstream in(LITHE_BEHAVIOR100_MANIFEST);
  std::vector<std::string> names;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) names.push_back(line);
  REQUIRE(names.size() == 100);
  const auto labels = unique_labels(names);
  std::set<std::string> distinct;
  for (const auto& n : names) {
    INFO(n << " -> " << labels.at(n));
    CHECK(labels.at(n).size() <= 20);
    CHECK(labels.at(n).size() < n.size() + 1);
    distinct.insert(labels.at(n));
  }
  CHECK(distinct.size() == names.size());
  CHECK(labels.at("storing_food") == "food");  // the paper's own
  CHECK(labels.at("assembling_gift_baskets") == "asse gift bask");
  // Colliding abbreviations take more of their words; the rest keep theirs.
  const auto close = unique_labels(
      {"packing_lunches_for_kids", "packing_lunches_for_kids_today", "bottling_fruit"});
  CHECK(close.at("packing_lunches_for_kids") == "pack lunc kids");
  CHECK(close.at("packing_lunches_for_kids_today") == "pack lunc kids toda");
  CHECK(close.at("bottling_fruit") == "bott frui");
  CHECK(unique_labels(names) == labels);
}

TEST_CASE("similarity digits follow the spread, an interval excludes 1 only wholly",
          "[report][figures]") {
  SimilarityMatrix m{"e", {"a", "b", "c"}, {{1, 0.9, 0.2}, {0.9, 1, 0.5}, {0.2, 0.5, 1}}};
  CHECK(similarity_digits(m) == 2);
  m.values = {{1, 0.991, 0.993}, {0.991, 1, 0.996}, {0.993, 0.996, 1}};  // spread 0.005
  CHECK(similarity_digits(m) == 4);
  CHECK(interval_excludes({1.3, 1.1, 1.5}, 1));
  CHECK(interval_excludes({0.8, 0.6, 0.9}, 1));
  CHECK_FALSE(interval_excludes({1.23, 0.62, 1.95}, 1));  // the saturated red cell
  CHECK_FALSE(interval_excludes({1.2, NAN, NAN}, 1));
  CHECK(activity_color(3) == activity_color(3));
  std::set<std::string> colors;
  for (size_t i = 0; i < 91; ++i) colors.insert(activity_color(i));
  CHECK(colors.size() == 91);
}

TEST_CASE("a source has one colour in every plot of a study", "[report][figures]") {
  const std::string gp = drawn_script(lithe::test::fresh_dir("layout_palette"));
  if (gp.empty()) {
    WARN("gnuplot not installed: figures not checked");
    return;
  }
  // Curves ("... lc rgb '#c' title 'from X'") and scatter keys ("keyentry with lines lw 4 lc
  // rgb '#c' title 'from X'"): every title naming a source, with the colour drawn for it.
  const std::regex drawn("lc rgb '(#[0-9a-f]{6})' title 'from ([^']+)'");
  std::map<std::string, std::set<std::string>> colors;
  std::map<std::string, int> plots;
  for (auto it = std::sregex_iterator(gp.begin(), gp.end(), drawn); it != std::sregex_iterator();
       ++it) {
    colors[(*it)[2]].insert((*it)[1]);
    ++plots[(*it)[2]];
  }
  REQUIRE(colors.size() == 3);  // food, cupboard, window as sources
  std::set<std::string> all;
  for (const auto& [source, c] : colors) {
    INFO(source);
    CHECK(c.size() == 1);
    CHECK(plots[source] >= 4);  // curve figures of both variants and the scatters
    all.insert(*c.begin());
  }
  CHECK(all.size() == 3);                               // and sources differ from each other
  CHECK(*colors["food"].begin() == activity_color(0));  // the spec's first activity
}

TEST_CASE("ratio cells whose interval includes 1 are drawn muted, the others coloured",
          "[report][figures]") {
  const fs::path dir = lithe::test::fresh_dir("layout_muted");
  Analysis a;
  const std::string gp = drawn_script(dir, &a);
  if (gp.empty()) {
    WARN("gnuplot not installed: figures not checked");
    return;
  }
  const auto& ratio = a.transfer.at(0).ratio.at(20);  // spec order: no clustering at 3 x 2
  std::string expected_muted, expected_matrix;
  for (size_t r = 0; r < a.sources.size(); ++r) {
    for (size_t c = 0; c < a.targets.size(); ++c) {
      const auto& e = ratio[r][c];
      const bool muted = !std::isnan(e.value) && !interval_excludes(e, 1);
      if (muted) expected_muted += std::to_string(c) + " " + std::to_string(r) + "\n";
      expected_matrix += (c ? " " : "") + std::string(muted || std::isnan(e.value) ? "NaN" : "x");
    }
    expected_matrix += "\n";
  }
  REQUIRE(!expected_muted.empty());  // the synthetic study has cells of both kinds
  REQUIRE(expected_matrix.find('x') != std::string::npos);
  const fs::path data = dir / "figures" / "data";
  CHECK(slurp(data / "ratio_default_W20.muted") == expected_muted);
  std::string matrix =
      std::regex_replace(slurp(data / "ratio_default_W20.matrix"), std::regex("[-0-9.e]+"), "x");
  CHECK(matrix == expected_matrix);
  CHECK_THAT(gp, Catch::Contains("title 'grey: the 95% interval includes 1'"));
}

TEST_CASE("a study of many targets draws the per-target correlations' histogram",
          "[report][figures]") {
  // Nine activities, every ordered pair, 2 seeds; a pair's head start grows with its
  // similarity, so most targets' rank correlations are positive.
  std::vector<std::string> acts;
  for (int i = 0; i < 9; ++i) acts.push_back("activity_" + std::to_string(i));
  std::vector<double> x;
  for (int i = 0; i < 9; ++i) x.push_back(i);
  StudyData d;
  d.similarity = {{"hashing", acts, line_similarity(x)}};
  lithe::study::stats::Rng rng(3);
  auto curve = [&](const std::string& src, const std::string& tgt, const std::string& variant,
                   uint64_t run, double boost) {
    Curve c{Phase::transfer, src, tgt, variant, run, {}, {}, {}};
    for (size_t e = 0; e < 40; ++e) {
      c.reward.push_back(-40.0 + 0.3 * static_cast<double>(e) + boost +
                         static_cast<double>(rng.below(100)) / 100.0);
      c.steps.push_back(30 * (e + 1));
    }
    return c;
  };
  for (size_t t = 0; t < acts.size(); ++t)
    for (uint64_t k = 0; k < 2; ++k) {
      d.curves.push_back(curve("", acts[t], kScratchVariant, k, 0));
      for (size_t s = 0; s < acts.size(); ++s)
        if (s != t)
          d.curves.push_back(
              curve(acts[s], acts[t], "default", k, 20 * d.similarity[0].values[s][t]));
    }
  const fs::path dir = lithe::test::fresh_dir("layout_histogram");
  write_inputs(dir, d);
  AnalysisOptions o = quick();
  o.bootstrap.resamples = 100;
  const ReportOutcome out = write_outputs(dir, d, o, build_provenance(), nullptr, {});
  size_t per_target = 0;
  for (const auto& c : out.analysis.correlation)
    if (!c.target.empty() && c.encoder == "hashing" && c.window == 40 &&
        !std::isnan(c.spearman.value))
      ++per_target;
  REQUIRE(per_target == acts.size());
  if (!gnuplot_available()) {
    WARN("gnuplot not installed: figures not checked");
    return;
  }
  CHECK(fs::exists(dir / "figures" / "correlations_hashing_default_W40.svg"));
  // The bins hold every target once.
  std::istringstream bins(slurp(dir / "figures" / "data" / "correlations_hashing_default_W40"));
  double centre = 0;
  int count = 0, total = 0;
  while (bins >> centre >> count) total += count;
  CHECK(total == static_cast<int>(acts.size()));
  CHECK(slurp(dir / "report.md").find("correlations_hashing_default_W40") != std::string::npos);
  // The three-activity study has too few targets for one.
  CHECK(drawn_script(lithe::test::fresh_dir("layout_no_histogram")).find("correlations_") ==
        std::string::npos);
}
