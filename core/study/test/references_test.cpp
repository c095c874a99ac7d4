// A study's references beside Table 1 (docs/analysis.md, "References"): per scratch activity a
// uniformly random policy in the unmasked action space over the scratch budget, and the planner.
// They are runs of the study's machinery: identified by their own inputs, reused on resume, the
// same for any thread count, never a source policy nor part of the scratch statistics.
#include <catch2/catch.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "lithe/sdk/learner.h"
#include "lithe/study/findings.h"
#include "lithe/study/run.h"
#include "lithe/study/test/study_files.h"
#include "lithe/study/test/study_registry.h"

using namespace lithe;
using test::slurp;
namespace fs = std::filesystem;

namespace {

const host::Registry& registry() { return test::plugin_registry(); }

constexpr const char* kWindow = "locking_every_window";

// The scratch learner is masked random, so the references (unmasked) differ from its runs.
study::Spec spec(int threads, const std::string& train = "{episodes: 12, runs: 2}") {
  return test::spec_from_yaml(
      "lithe: 1\nname: references\nseed: 3\nthreads: " + std::to_string(threads) +
          "\nactivities: [locking_every_window, cleaning_microwave_oven]\n"
          "simulator: {name: symbolic}\nencoder: {name: hashing, dim: 32}\n"
          "learner: {name: random, use_mask: true}\ntrain: " +
          train + "\nanalysis: {resamples: 200}\n",
      "references.yaml", registry());
}

study::StudyOutcome run(const study::Spec& s, const fs::path& out) {
  study::RunOptions opt;
  opt.out = out;
  return study::run_study(s, registry(), opt);
}

struct Rewards : TrainCallbacks {
  std::vector<double> reward;
  std::vector<bool> success;
  bool on_episode(const EpisodeSummary& e) override {
    reward.push_back(e.reward);
    success.push_back(e.success);
    return true;
  }
};

struct SymbolicSource : EnvSource {
  const ActivityData* activity;
  explicit SymbolicSource(const ActivityData& a) : activity(&a) {}
  std::unique_ptr<Simulator> make() override {
    return registry().make_simulator("symbolic", {}, *activity);
  }
};

// The random learner run directly: seed 3, unmasked, 12 episodes.
Rewards random_policy_directly(const std::string& activity) {
  const ActivityData a = study::load_activity(registry(), activity);
  Params p;
  p.set("seed", int64_t{3});
  p.set("use_mask", false);
  auto learner = registry().make_learner("random", p);
  auto encoder = registry().make_encoder("hashing", {});
  SymbolicSource envs(a);
  Rewards r;
  learner->train(envs, *encoder, Budget{0, 12}, r);
  return r;
}

}  // namespace

TEST_CASE("references: the random policy is the random learner's own, apart from the scratch runs",
          "[study][references]") {
  const fs::path out = test::fresh_dir("references_one");
  const auto o = run(spec(1), out);
  REQUIRE(o.failures.empty());
  CHECK(o.runs_done == 4);  // the learner's runs; the references are counted apart
  CHECK(o.references_total == 2);
  CHECK(o.references_done == 2);
  const auto results = nlohmann::json::parse(slurp(out / "results.json"));
  const Rewards direct = random_policy_directly(kWindow);
  REQUIRE(direct.reward.size() == 12);
  double sum = 0, successes = 0;
  for (size_t e = 0; e < direct.reward.size(); ++e) {
    sum += direct.reward[e];
    successes += direct.success[e] ? 1 : 0;
  }
  const auto& random = results["references"][kWindow]["random_policy"];
  CHECK(random["episodes"] == 12);
  CHECK(random["use_mask"] == false);
  CHECK(random["reward"]["mean"].get<double>() == Approx(sum / 12).epsilon(1e-12));
  CHECK(random["reward"]["ci_low"].get<double>() <= random["reward"]["mean"].get<double>());
  CHECK(random["success_rate"].get<double>() == Approx(successes / 12));
  // The scratch statistics hold the two learner runs only, and the masked learner differs.
  CHECK(results["scratch"][kWindow]["runs"] == nlohmann::json::array({0, 1}));
  CHECK(test::count_lines(out / "runs" / kWindow / "run_0" / "episodes.csv") == 13);
  CHECK(slurp(out / "reference" / kWindow / "episodes.csv") !=
        slurp(out / "runs" / kWindow / "run_0" / "episodes.csv"));
  CHECK_FALSE(fs::exists(out / "reference" / kWindow / "policy"));
  // The planner solved the window activity: its 4 actions, the full reward.
  const auto& planner = results["references"][kWindow]["planner"];
  CHECK(planner["result"] == "solved");
  CHECK(planner["plan_length"] == 4);
  CHECK(planner["reward"].get<double>() == Approx(200));
  // The report's scratch table and lithe findings' Table 1 rows show both.
  const std::string report = slurp(out / "report.md");
  CHECK_THAT(report, Catch::Contains("random policy [95% CI]") &&
                         Catch::Contains(" steps (return 200.0)") &&
                         Catch::Contains("use_mask false, seed 3, 12 episodes"));
  CHECK_THAT(slurp(out / "report.html"), Catch::Contains("random policy [95% CI]"));
  CHECK_THAT(study::findings_markdown(results, out.string()),
             Catch::Contains("; random policy ") && Catch::Contains("; planner "));
  fs::remove_all(out);
}

TEST_CASE(
    "references: reused on resume, the same on 1 and 2 threads, redone when their inputs "
    "change",
    "[study][references][resume]") {
  const fs::path one = test::fresh_dir("references_t1"), two = test::fresh_dir("references_t2");
  REQUIRE(run(spec(1), one).failures.empty());
  const fs::path result = one / "reference" / kWindow / "result.json";
  const std::string bytes = slurp(result);
  const auto written = fs::last_write_time(result);
  const auto again = run(spec(1), one);
  CHECK(again.references_resumed == 2);
  CHECK(again.references_done == 0);
  CHECK(slurp(result) == bytes);
  CHECK(fs::last_write_time(result) == written);

  REQUIRE(run(spec(2), two).failures.empty());
  for (const char* file : {"references.json", "reference/locking_every_window/episodes.csv",
                           "reference/cleaning_microwave_oven/episodes.csv"}) {
    INFO(file);
    CHECK(slurp(one / file) == slurp(two / file));
  }
  auto references = [](const fs::path& dir) {
    return nlohmann::json::parse(slurp(dir / "results.json"))["references"];
  };
  CHECK(references(one) == references(two));

  // The forecast lists them; a longer scratch budget redoes them, more runs do not.
  const study::Forecast more =
      study::forecast_study(spec(1, "{episodes: 12, runs: 3}"), registry(), one);
  CHECK(more.total(study::Phase::reference).reused == 2);
  const study::Forecast longer =
      study::forecast_study(spec(1, "{episodes: 14, runs: 2}"), registry(), one);
  CHECK(longer.total(study::Phase::reference).redone == 2);
  fs::remove_all(one);
  fs::remove_all(two);
}

TEST_CASE("references: train.references false plans none", "[study][references]") {
  const fs::path out = test::fresh_dir("references_off");
  const auto o = run(spec(1, "{episodes: 4, runs: 1, references: false}"), out);
  REQUIRE(o.failures.empty());
  CHECK(o.references_total == 0);
  CHECK_FALSE(fs::exists(out / "reference"));
  CHECK_FALSE(fs::exists(out / "references.json"));
  CHECK(nlohmann::json::parse(slurp(out / "results.json"))["references"].empty());
  CHECK_THAT(slurp(out / "report.md"), !Catch::Contains("random policy"));
  const study::Forecast f = study::forecast_study(spec(1), registry(), out);
  CHECK(f.total(study::Phase::reference).fresh == 2);
  fs::remove_all(out);
}
