// Transfer studies end to end in the symbolic world: the scratch runs give the source policies,
// ppo learners start from them on every target against a scratch baseline with the same
// seeds, and the study writes every input, matrix, figure and report, results.json last; a
// rerun resumes to the same results.json; a failing run is recorded and named in the report.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>

#include "lithe/host/files.h"
#include "lithe/host/spec_error.h"
#include "lithe/study/metrics_csv.h"
#include "lithe/study/report.h"
#include "lithe/study/run.h"
#include "lithe/study/test/study_files.h"
#include "lithe/study/test/study_registry.h"

using namespace lithe;
using test::slurp;
namespace fs = std::filesystem;

namespace {

const host::Registry& registry() { return test::fixture_registry(); }

fs::path scratch(const std::string& name) { return test::fresh_dir("transfer_test_" + name); }

// A small ppo (few updates, small nets) so that a whole study takes seconds; dense input, so
// its texts go through the encoder cache (sparse vectors bypass it).
const std::string kPpo =
    "{name: ppo, n_steps: 64, batch_size: 32, n_epochs: 2, net_arch_pi: [16], net_arch_vf: "
    "[16], input: dense}";

study::Spec spec(const std::string& learner = kPpo, const std::string& study = "paper",
                 const std::string& extra = "") {
  return test::spec_from_yaml(
      "lithe: 1\n"
      "name: transfer_test\n"
      "seed: 3\n"
      "study: " +
          study +
          "\n"
          "activities: [locking_every_window, cleaning_microwave_oven, storing_food]\n"
          "simulator: {name: symbolic}\n"
          "encoder: {name: hashing, dim: 64}\n"
          "learner: " +
          learner +
          "\n"
          "train: {episodes: 12, runs: 2}\n"
          "transfer: {sources: [locking_every_window, cleaning_microwave_oven], episodes: 10,\n"
          "           windows: [5, 10], seeds: 2}\n"
          "encoders: [{name: hashing, dim: 64}, {name: hashing, label: small, dim: 16}]\n"
          "analysis: {resamples: 200, head_episodes: 3}\n" +
          extra,
      "transfer_test.yaml", registry());
}

using ojson = nlohmann::ordered_json;

// rows x cols of numbers or nulls.
void check_matrix(const ojson& m, size_t rows, size_t cols) {
  REQUIRE(m.is_array());
  CHECK(m.size() == rows);
  for (const auto& r : m) {
    CHECK(r.size() == cols);
    for (const auto& v : r) CHECK((v.is_number() || v.is_null()));
  }
}

void check_estimate_matrix(const ojson& e, size_t rows, size_t cols) {
  for (const char* k : {"mean", "ci_low", "ci_high"}) {
    INFO(k);
    REQUIRE(e.contains(k));
    check_matrix(e[k], rows, cols);
  }
}

}  // namespace

TEST_CASE("a paper study writes every file, resumes to the same results.json",
          "[study][transfer]") {
  REQUIRE(registry().find(Kind::Learner, "ppo") != nullptr);
  const fs::path out = scratch("paper");
  study::RunOptions opt;
  opt.out = out;
  const study::Spec s = spec();
  auto o = study::run_study(s, registry(), opt);
  // 3 activities x 2 scratch runs, 3 targets x 2 baseline seeds, 4 pairs x 2 seeds.
  CHECK(o.runs_total == 6 + 6 + 8);
  CHECK(s.run_count().total() == o.runs_total);  // what validate counts is what runs
  CHECK(o.runs_done == 20);
  CHECK(o.failures.empty());
  for (const char* f : {"spec.yaml", "summary.csv", "curves.csv", "similarity.csv", "report.md",
                        "report.html", "results.json"})
    CHECK(fs::exists(out / f));
  CHECK_FALSE(fs::exists(out / "failures.csv"));
  CHECK(fs::exists(out / "baseline/storing_food/seed_1/result.json"));
  CHECK(fs::exists(
      out / "transfer/paper/locking_every_window/cleaning_microwave_oven/seed_0/result.json"));
  CHECK(fs::exists(out / "runs/cleaning_microwave_oven/run_1/progress.csv"));
  for (const char* m : {"ratio_paper_W5", "ratio_paper_W10_ci_low", "jump_start_paper",
                        "forgetting_paper_W10_ci_high", "similarity_hashing", "similarity_small"})
    CHECK(fs::exists(out / "matrices" / (std::string(m) + ".csv")));
  if (study::gnuplot_available()) {
    for (const char* f : {"similarity_hashing", "ratio_paper_W10", "scatter_hashing_paper_W10",
                          "curves_storing_food_paper", "scratch_curves"}) {
      INFO(f);
      CHECK(fs::exists(out / "figures" / (std::string(f) + ".svg")));
      CHECK(fs::exists(out / "figures" / (std::string(f) + ".png")));
    }
  } else {
    WARN("gnuplot not installed: figures not checked");
  }

  // curves.csv holds every run: 6 x 12 scratch episodes, 14 x 10 transfer and baseline episodes.
  CHECK(test::count_lines(out / "curves.csv") == 1 + 6 * 12 + 14 * 10);

  const ojson j = ojson::parse(slurp(out / "results.json"));
  // Provenance: resolved spec, plugins with versions, seeds, build.
  const ojson& p = j["provenance"];
  CHECK(p["spec"].get<std::string>() == slurp(out / "spec.yaml"));
  CHECK(p["plugins"]["learner"]["name"] == "ppo");
  CHECK(p["plugins"]["learner"]["version"].is_string());
  CHECK(p["plugins"]["simulator"]["name"] == "symbolic");
  CHECK(p["plugins"]["encoders"].size() == 2);
  CHECK(p["plugins"]["activities"].size() == 3);
  CHECK(p["seeds"]["scratch"]["storing_food"] == ojson::array({3, 4}));
  CHECK(p["seeds"]["transfer"] == ojson::array({3, 4}));
  for (const char* k : {"lithe_version", "sdk_abi_version", "git_revision", "compiler"})
    CHECK(p.contains(k));
  // Scratch: every activity, its chosen run the one with the highest final.
  for (const char* a : {"locking_every_window", "cleaning_microwave_oven", "storing_food"}) {
    const ojson& sc = j["scratch"][a];
    REQUIRE(sc["final_rewards"].size() == 2);
    const size_t chosen = sc["chosen_run"];
    CHECK(sc["final_mean_reward"] == sc["final_rewards"][chosen]);
    CHECK(sc["final_rewards"][chosen].get<double>() >=
          sc["final_rewards"][1 - chosen].get<double>());
  }
  // Similarity: the first encoder's at top level, every encoder's by label.
  CHECK(j["similarity"]["encoder"] == "hashing");
  check_matrix(j["similarity"]["matrix"], 3, 3);
  CHECK(j["similarity"]["encoders"].contains("small"));
  CHECK(j["similarity"]["matrix"][0][0].get<double>() == Approx(1.0));
  // Transfer: rows sources, columns targets, by window, with intervals.
  const ojson& t = j["transfer"];
  CHECK(t["sources"] == ojson::array({"locking_every_window", "cleaning_microwave_oven"}));
  CHECK(t["targets"] ==
        ojson::array({"locking_every_window", "cleaning_microwave_oven", "storing_food"}));
  CHECK(t["windows"] == ojson::array({5, 10}));
  CHECK(t["variants"] == ojson::array({"paper"}));
  for (const char* w : {"5", "10"}) {
    check_estimate_matrix(t["ratio"][w], 2, 3);
    check_estimate_matrix(t["forgetting"][w], 2, 3);
  }
  check_estimate_matrix(t["jump_start"], 2, 3);
  CHECK(t["ratio"]["10"]["mean"][0][0].is_null());          // source == target: not measured
  CHECK(t["ratio"]["10"]["mean"][0][2].get<double>() > 0);  // window -> storing_food
  CHECK(j["correlation"].size() >= 2 * 2);                  // pooled, per encoder and window
  CHECK(j["selection"].size() == 2 * 2);
  // The encoder cache, summed over every run's own cache.
  const ojson& cache = j["metrics"]["encoder_cache"]["policy"];
  CHECK(cache["encoder"] == "hashing");
  CHECK(cache["runs"] == 20);
  CHECK(j["metrics"]["encoder_cache"]["similarity"]["small"]["misses"] == 3);
  CHECK(cache["hits"].get<uint64_t>() > 0);
  CHECK(cache["hit_rate"].get<double>() > 0);
  CHECK(cache["hit_rate"].get<double>() < 1);
  CHECK(j["missing"].empty());
  const std::string md = slurp(out / "report.md");
  CHECK_THAT(md, Catch::Contains("paper Table 1") && Catch::Contains("Transfer ratio") &&
                     Catch::Contains("Source selection"));

  // A rerun skips every finished run and writes the same results.json.
  const std::string first = slurp(out / "results.json");
  auto again = study::run_study(s, registry(), opt);
  CHECK(again.runs_resumed == 20);
  CHECK(again.runs_done == 0);
  CHECK(slurp(out / "results.json") == first);
  // A transfer run lost (killed before its result.json) is redone to the same numbers.
  fs::remove(out / "transfer/paper/cleaning_microwave_oven/storing_food/seed_1/result.json");
  fs::remove(out / "baseline/locking_every_window/seed_0/result.json");
  auto resumed = study::run_study(s, registry(), opt);
  CHECK(resumed.runs_done == 2);
  CHECK(resumed.runs_resumed == 18);
  CHECK(slurp(out / "results.json") == first);
  fs::remove_all(out);
}

TEST_CASE("a failing run is recorded, the study goes on and the report names it",
          "[study][transfer]") {
  const fs::path out = scratch("flaky");
  study::RunOptions opt;
  opt.out = out;
  // Seed index 1 gets seed 4: every run with it fails (scratch run 1, baseline and transfer
  // seed 1); run 0 of each source is its source policy.
  auto o = study::run_study(spec("{name: flaky, fail_seed: 4, fail_after: 2}", "transfer"),
                            registry(), opt);
  CHECK(o.runs_total == 4 + 6 + 8);
  CHECK(spec("{name: flaky, fail_seed: 4, fail_after: 2}", "transfer").run_count().total() ==
        o.runs_total);
  CHECK(o.failures.size() == 2 + 3 + 4);
  CHECK(o.runs_done == 9);
  const std::string failures = slurp(out / "failures.csv");
  CHECK_THAT(failures, Catch::Contains("scratch,,locking_every_window,scratch,1,") &&
                           Catch::Contains("transfer,,storing_food,scratch,1,") &&
                           Catch::Contains("transfer,cleaning_microwave_oven,storing_food,paper,1,"
                                           "learner 'flaky'") &&
                           Catch::Contains("failed on purpose in episode 2"));
  const auto j = nlohmann::json::parse(slurp(out / "results.json"));
  CHECK(j["missing"].size() >= 9);
  CHECK(j["transfer"]["ratio"]["10"]["mean"][0][2].is_number());  // seed 0 still measured
  const std::string md = slurp(out / "report.md");
  CHECK_THAT(md, Catch::Contains("## Missing") &&
                     Catch::Contains("transfer cleaning_microwave_oven -> storing_food (paper) run "
                                     "1 failed"));
  CHECK_THAT(slurp(out / "report.html"), Catch::Contains("failed on purpose"));
  fs::remove_all(out);
}

TEST_CASE("a source whose every scratch run failed has no source policy", "[study][transfer]") {
  const fs::path out = scratch("nosource");
  study::RunOptions opt;
  opt.out = out;
  // Seed 3 is scratch run 0 and seed index 0; with one run, the sources have no policy.
  auto s = spec("{name: flaky, fail_seed: 3, fail_after: 1}", "transfer", "threads: 1\n");
  s.train.runs = 1;
  auto o = study::run_study(s, registry(), opt);
  const std::string failures = slurp(out / "failures.csv");
  CHECK_THAT(failures,
             Catch::Contains("no source policy: no scratch run of locking_every_window finished"));
  CHECK(fs::exists(out / "results.json"));
  fs::remove_all(out);
}

TEST_CASE("a similarity study trains nothing and writes the matrices", "[study][similarity]") {
  const fs::path out = scratch("similarity");
  const study::Spec s = test::spec_from_yaml(
      "lithe: 1\nname: sim\nstudy: similarity\n"
      "activities: [locking_every_window, cleaning_microwave_oven, storing_food]\n"
      "encoders: [{name: wordnet}, {name: hashing}]\n",
      "sim.yaml", registry());
  study::RunOptions opt;
  opt.out = out;
  auto o = study::run_study(s, registry(), opt);
  CHECK(o.runs_total == 0);
  CHECK(o.failures.empty());
  const auto j = nlohmann::json::parse(slurp(out / "results.json"));
  CHECK(j["similarity"]["encoder"] == "wordnet");
  CHECK(j["similarity"]["encoders"]["hashing"]["matrix"].size() == 3);
  CHECK(j["metrics"]["encoder_cache"]["similarity"]["wordnet"]["misses"] == 3);
  CHECK(fs::exists(out / "matrices/similarity_wordnet.csv"));
  CHECK_FALSE(fs::exists(out / "runs"));
  fs::remove_all(out);
}

TEST_CASE("progress.csv: rows appended, rewritten only for a new key", "[study][metrics]") {
  const fs::path dir = scratch("metrics");
  study::MetricsCsv csv(dir / "progress.csv");
  for (int i = 0; i < 50; ++i) csv.add({{"train/a", 1.0 * i}, {"train/b", 2.0}});
  CHECK(csv.rewrites() == 1);
  csv.add({{"train/a", 7.0}, {"train/c", 3.5}});  // a late key: one rewrite, b left empty
  CHECK(csv.rewrites() == 2);
  for (int i = 0; i < 50; ++i) csv.add({{"train/a", 0.5}, {"train/b", 1.0}, {"train/c", 2.0}});
  CHECK(csv.rewrites() == 2);
  csv.close();
  std::ifstream in(dir / "progress.csv");
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  REQUIRE(lines.size() == 1 + 50 + 1 + 50);
  CHECK(lines[0] == "train/a,train/b,train/c");
  CHECK(lines[1] == "0,2,");
  CHECK(lines[50] == "49,2,");
  CHECK(lines[51] == "7,,3.5");
  CHECK(lines[52] == "0.5,1,2");
  fs::remove_all(dir);
}

TEST_CASE("progress.csv: a rewrite that fails leaves the file as it was", "[study][metrics]") {
  const fs::path dir = scratch("metrics_fail");
  study::MetricsCsv csv(dir / "progress.csv");
  csv.add({{"train/a", 1.0}});
  csv.add({{"train/a", 2.5}});
  const std::string before = slurp(dir / "progress.csv");
  CHECK(before == "train/a\n1\n2.5\n");
  // A new key rewrites the file; the write fails (as on a full disk, files.h's test hook), and
  // the old header and rows are all still there: the file is replaced whole or not at all.
  ::setenv("LITHE_TEST_FAIL_WRITES", "progress.csv", 1);
  CHECK_THROWS_AS(csv.add({{"train/a", 3.0}, {"train/b", 4.0}}), host::WriteError);
  ::unsetenv("LITHE_TEST_FAIL_WRITES");
  CHECK(slurp(dir / "progress.csv") == before);
  // No temporary file left behind.
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);
  fs::remove_all(dir);
}

namespace {

// A small ppo transfer study: two activities, each the other's source; 4 scratch runs, 4
// baselines, 4 transfer runs. A large step size, so that a transfer run's episodes depend on
// its source policy within a few updates.
const std::string kFastPpo =
    "{name: ppo, n_steps: 64, batch_size: 32, n_epochs: 4, learning_rate: 0.003, net_arch_pi: "
    "[16], net_arch_vf: [16], input: dense}";

study::Spec ppo_study(int threads) {
  study::Spec s = test::spec_from_yaml(
      "lithe: 1\nname: ppo_threads\nseed: 5\nstudy: transfer\n"
      "activities: [locking_every_window, cleaning_microwave_oven]\n"
      "simulator: {name: symbolic}\nencoder: {name: hashing, dim: 32}\n"
      "learner: " +
          kFastPpo +
          "\n"
          "train: {episodes: 8, runs: 2}\n"
          "transfer: {episodes: 6, windows: [3, 6], seeds: 2}\n"
          "analysis: {resamples: 100, head_episodes: 2}\n"
          "threads: " +
          std::to_string(threads) + "\n",
      "ppo_threads.yaml", registry());
  CHECK(s.threads == threads);
  return s;
}

// The study's result files (test::result_files), run on `threads` threads into a fresh folder.
std::map<std::string, std::string> ppo_study_files(int threads, const fs::path& out) {
  study::RunOptions opt;
  opt.out = out;
  auto o = study::run_study(ppo_study(threads), registry(), opt);
  CHECK(o.runs_total == 12);
  CHECK(o.runs_done == 12);
  CHECK(o.failures.empty());
  return test::result_files(out);
}

bool ends_with(const std::string& s, const std::string& end) {
  return s.size() >= end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

// Per file, so that a failure names it.
void check_same_files(const std::map<std::string, std::string>& got,
                      const std::map<std::string, std::string>& want) {
  CHECK(got.size() == want.size());
  for (const auto& entry : want) {
    INFO(entry.first);
    auto it = got.find(entry.first);
    REQUIRE(it != got.end());
    if (ends_with(entry.first, "/policy"))  // binary: its checksum, readably
      CHECK(host::checksum_text(it->second) == host::checksum_text(entry.second));
    else
      CHECK(it->second == entry.second);
  }
}

}  // namespace

TEST_CASE("a ppo transfer study gives the same files on 1 and 2 threads and resumes on either",
          "[study][transfer][threads]") {
  REQUIRE(registry().find(Kind::Learner, "ppo") != nullptr);
  const fs::path one = scratch("ppo_threads_1"), two = scratch("ppo_threads_2");
  const auto first = ppo_study_files(1, one);
  for (const char* f : {"results.json", "curves.csv", "summary.csv", "matrices/ratio_paper_W6.csv",
                        "report.md", "runs/locking_every_window/run_1/episodes.csv",
                        "runs/locking_every_window/run_1/progress.csv",
                        "transfer/paper/cleaning_microwave_oven/locking_every_window/seed_1/"
                        "progress.csv"}) {
    INFO(f);
    CHECK(first.count(f) == 1);
  }
  check_same_files(ppo_study_files(2, two), first);  // policies and losses too
  fs::remove_all(two);
  // The comparison means something: the learner updated, and runs differ by seed and source.
  CHECK_THAT(first.at("runs/locking_every_window/run_0/progress.csv"),
             Catch::Contains("train/value_loss") && !Catch::Contains("time/fps"));
  CHECK(first.at("runs/locking_every_window/run_0/episodes.csv") !=
        first.at("runs/locking_every_window/run_1/episodes.csv"));
  CHECK(
      first.at("baseline/locking_every_window/seed_0/episodes.csv") !=
      first.at("transfer/paper/cleaning_microwave_oven/locking_every_window/seed_0/episodes.csv"));

  // The 1-thread folder loses a source's scratch run and a transfer run and is finished on 2
  // threads: the scratch run comes out the same, policy included, so the transfer runs that
  // started from it are kept.
  fs::remove(one / "runs/cleaning_microwave_oven/run_0/result.json");
  fs::remove(one /
             "transfer/paper/locking_every_window/cleaning_microwave_oven/seed_1/result.json");
  study::RunOptions opt;
  opt.out = one;
  auto resumed = study::run_study(ppo_study(2), registry(), opt);
  CHECK(resumed.runs_done == 2);
  CHECK(resumed.runs_resumed == 10);
  check_same_files(test::result_files(one), first);
  fs::remove_all(one);
}
