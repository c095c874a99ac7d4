// Studies that grow (docs/specs.md, "Growing a study"): a finished study given more seeds and a
// variant reuses every run whose own inputs did not change and ends with the files a study run
// whole with the larger spec writes; a changed input redoes exactly the runs it feeds; the
// forecast (lithe validate --out) says so beforehand; keep_policies drops the policies of the
// transfer phase without making resume redo those runs.
#include <catch2/catch.hpp>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "lithe/host/spec_error.h"
#include "lithe/study/run.h"
#include "lithe/study/test/study_files.h"
#include "lithe/study/test/study_registry.h"

using namespace lithe;
using test::slurp;
namespace fs = std::filesystem;

namespace {

const host::Registry& registry() { return test::fixture_registry(); }

struct Shape {
  int seeds = 2;
  std::string variants = "{paper: {}}";
  int episodes = 8;  // train.episodes: the scratch runs'
  std::string extra;
  std::string windows = "[3, 6]", analysis = "{resamples: 100, head_episodes: 2}";
};

// A small ppo transfer study: two activities, each the other's source.
study::Spec grow_spec(const Shape& s) {
  return test::spec_from_yaml(
      "lithe: 1\nname: grow\nseed: 5\nstudy: transfer\n"
      "activities: [locking_every_window, cleaning_microwave_oven]\n"
      "simulator: {name: symbolic}\nencoder: {name: hashing, dim: 32}\n"
      "learner: {name: ppo, n_steps: 64, batch_size: 32, n_epochs: 2, learning_rate: 0.003, "
      "net_arch_pi: [16], net_arch_vf: [16], input: dense}\n"
      "train: {episodes: " +
          std::to_string(s.episodes) +
          ", runs: 2}\n"
          "transfer: {episodes: 6, windows: " +
          s.windows + ", seeds: " + std::to_string(s.seeds) + ", variants: " + s.variants +
          "}\nanalysis: " + s.analysis + "\n" + s.extra,
      "grow.yaml", registry());
}

const Shape kGrown{3, "{paper: {}, frozen: {freeze_trunk_updates: 1}}"};

study::StudyOutcome run(const Shape& s, const fs::path& out) {
  study::RunOptions opt;
  opt.out = out;
  return study::run_study(grow_spec(s), registry(), opt);
}

// Every run's result.json (its text and modification time), by folder.
std::map<std::string, std::pair<std::string, fs::file_time_type>> run_results(const fs::path& out) {
  std::map<std::string, std::pair<std::string, fs::file_time_type>> found;
  for (const auto& e : fs::recursive_directory_iterator(out))
    if (e.path().filename() == "result.json" && e.path().parent_path() != out)
      found[fs::relative(e.path().parent_path(), out).string()] = {slurp(e.path()),
                                                                   fs::last_write_time(e.path())};
  return found;
}

// Per file, so that a failure names it (policies by checksum: binary).
void check_same_files(const fs::path& got, const fs::path& want) {
  const auto g = test::result_files(got), w = test::result_files(want);
  CHECK(g.size() == w.size());
  for (const auto& [file, text] : w) {
    INFO(file);
    REQUIRE(g.count(file) == 1);
    CHECK((g.at(file) == text));
  }
}

}  // namespace

TEST_CASE("a finished study grown by a seed and a variant runs only the new runs",
          "[study][grow]") {
  REQUIRE(registry().find(Kind::Learner, "ppo") != nullptr);
  const fs::path out = test::fresh_dir("grow_grown"), whole = test::fresh_dir("grow_whole");
  // 4 scratch runs, 2 targets x 2 seeds of baselines, 2 pairs x 2 seeds of transfer runs.
  auto first = run(Shape{}, out);
  REQUIRE(first.failures.empty());
  REQUIRE(first.runs_done == 12);
  const auto before = run_results(out);

  // The forecast, before: nothing redone, the new seed's and variant's runs new.
  const study::Forecast f = study::forecast_study(grow_spec(kGrown), registry(), out);
  const study::RunGroup scratch = f.total(study::Phase::scratch);
  const study::RunGroup transfer = f.total(study::Phase::transfer);
  CHECK(scratch.reused == 4);
  CHECK(scratch.fresh + scratch.redone + scratch.pending == 0);
  CHECK(transfer.reused == 8);
  CHECK(transfer.fresh == 2 + 2 * 2 * 3 - 4);  // a baseline seed per target, the rest transfer
  CHECK(transfer.redone + transfer.pending == 0);
  bool frozen_group = false;
  for (const auto& g : f.groups)
    if (g.group == "frozen -> locking_every_window") frozen_group = g.fresh == 3 && g.reused == 0;
  CHECK(frozen_group);
  CHECK(run_results(out) == before);  // the forecast wrote nothing

  // Grown: the 12 runs are reused untouched, the 10 new ones run.
  auto grown = run(kGrown, out);
  CHECK(grown.failures.empty());
  CHECK(grown.runs_resumed == 12);
  CHECK(grown.runs_done == 10);
  CHECK(grown.runs_redone == 0);
  const auto after = run_results(out);
  CHECK(after.size() == 22 + 2);  // and the two scratch activities' references, reused too
  for (const auto& [dir, result] : before) {
    INFO(dir);
    REQUIRE(after.count(dir) == 1);
    CHECK((after.at(dir) == result));  // same bytes, same modification time: not rewritten
  }
  // The same files as the larger spec run whole: results.json, curves.csv, report, runs.
  auto w = run(kGrown, whole);
  CHECK(w.runs_done == 22);
  check_same_files(out, whole);
  CHECK(slurp(out / "results.json") == slurp(whole / "results.json"));
  CHECK(slurp(out / "curves.csv") == slurp(whole / "curves.csv"));
  fs::remove_all(out);
  fs::remove_all(whole);
}

TEST_CASE("a changed run input redoes the runs it feeds, and the forecast says which",
          "[study][grow]") {
  REQUIRE(registry().find(Kind::Learner, "ppo") != nullptr);
  const fs::path out = test::fresh_dir("grow_changed"), whole = test::fresh_dir("grow_changed_w");
  REQUIRE(run(Shape{}, out).failures.empty());
  Shape longer;
  longer.episodes = 10;  // the scratch runs' budget: the source policies change with it

  // Scratch runs redone; the baselines reused (their budget is transfer.episodes); the transfer
  // runs wait on their sources' new policies.
  const study::Forecast f = study::forecast_study(grow_spec(longer), registry(), out);
  const study::RunGroup scratch = f.total(study::Phase::scratch);
  const study::RunGroup transfer = f.total(study::Phase::transfer);
  CHECK(scratch.redone == 4);
  CHECK(scratch.reused == 0);
  CHECK(transfer.reused == 4);
  CHECK(transfer.pending == 4);
  REQUIRE_FALSE(f.redo_reasons.empty());
  CHECK_THAT(f.redo_reasons.front(), Catch::Contains("budget.episodes: 8, now 10"));

  auto o = run(longer, out);
  CHECK(o.failures.empty());
  CHECK(o.runs_resumed == 4);
  CHECK(o.runs_done == 8);
  CHECK(o.runs_redone == 8);  // the scratch runs' inputs, the transfer runs' source policies
  REQUIRE(run(longer, whole).runs_done == 12);
  check_same_files(out, whole);

  // Windows, analysis keys and keep_policies are no run's input: only the analysis is redone.
  longer.extra = "keep_policies: all\n";
  longer.windows = "[2, 4, 6]";
  longer.analysis = "{resamples: 50, head_episodes: 3, seed: 7}";
  const study::Forecast again = study::forecast_study(grow_spec(longer), registry(), out);
  CHECK(again.total(study::Phase::scratch).reused == 4);
  CHECK(again.total(study::Phase::transfer).reused == 8);
  fs::remove_all(out);
  fs::remove_all(whole);
}

TEST_CASE("a folder of another study is refused before any run is touched", "[study][grow]") {
  const fs::path out = test::fresh_dir("grow_foreign");
  const std::string yaml =
      "lithe: 1\nname: NAME\nactivities: [locking_every_window]\nsimulator: {name: symbolic}\n"
      "encoder: {name: hashing}\nlearner: {name: random}\ntrain: {episodes: 3, runs: 1}\n";
  auto named = [&](const std::string& name) {
    std::string y = yaml;
    y.replace(y.find("NAME"), 4, name);
    return test::spec_from_yaml(y, "foreign.yaml", registry());
  };
  study::RunOptions opt;
  opt.out = out;
  REQUIRE(study::run_study(named("one"), registry(), opt).runs_done == 1);
  const std::string result = slurp(out / "runs/locking_every_window/run_0/result.json");
  CHECK_THROWS_WITH(study::run_study(named("two"), registry(), opt),
                    Catch::Contains("holds results of study 'one', not 'two'"));
  CHECK_THROWS_WITH(study::forecast_study(named("two"), registry(), out),
                    Catch::Contains("holds results of study 'one'"));
  CHECK(slurp(out / "runs/locking_every_window/run_0/result.json") == result);
  fs::remove_all(out);
}

TEST_CASE("keep_policies: sources drops the transfer phase's policies, resume keeps those runs",
          "[study][grow][keep_policies]") {
  REQUIRE(registry().find(Kind::Learner, "ppo") != nullptr);
  const fs::path out = test::fresh_dir("grow_keep"), all = test::fresh_dir("grow_keep_all");
  REQUIRE(run(Shape{}, out).failures.empty());
  const fs::path scratch_run = out / "runs/locking_every_window/run_0";
  const fs::path baseline = out / "baseline/locking_every_window/seed_0";
  const fs::path transfer =
      out / "transfer/paper/cleaning_microwave_oven/locking_every_window/seed_1";
  CHECK(fs::exists(scratch_run / "policy"));  // a source's: transfer starts from it
  for (const fs::path& dir : {baseline, transfer}) {
    INFO(dir);
    CHECK_FALSE(fs::exists(dir / "policy"));
    CHECK(fs::exists(dir / "episodes.csv"));
    CHECK(fs::exists(dir / "progress.csv"));
    const auto j = nlohmann::json::parse(slurp(dir / "result.json"));
    CHECK(j["policy_kept"] == false);
    CHECK_THAT(j["policy_checksum"].get<std::string>(), Catch::StartsWith("sha256:"));
  }
  // Resume (and a changed keep_policies, no run input) reuses every run.
  Shape keep_all;
  keep_all.extra = "keep_policies: all\n";
  auto resumed = run(keep_all, out);
  CHECK(resumed.runs_resumed == 12);
  CHECK(resumed.runs_done == 0);
  // keep_policies: all keeps every policy, and the numbers do not depend on it.
  REQUIRE(run(keep_all, all).runs_done == 12);
  for (const char* dir : {"baseline/locking_every_window/seed_0",
                          "transfer/paper/cleaning_microwave_oven/locking_every_window/seed_1"}) {
    INFO(dir);
    CHECK(fs::exists(all / dir / "policy"));
    CHECK(nlohmann::json::parse(slurp(all / dir / "result.json"))["policy_checksum"] ==
          nlohmann::json::parse(slurp(out / dir / "result.json"))["policy_checksum"]);
    CHECK(slurp(all / dir / "episodes.csv") == slurp(out / dir / "episodes.csv"));
  }
  // The numbers are the same; the provenance's spec says which policies were kept.
  auto numbers = [](const fs::path& dir) {
    auto j = nlohmann::json::parse(slurp(dir / "results.json"));
    j.erase("provenance");
    return j;
  };
  CHECK(numbers(all) == numbers(out));
  fs::remove_all(out);
  fs::remove_all(all);
}
