// Running studies: results are written as they come, complete runs are not redone, the same
// spec gives the same numbers, and a failing run neither loses its episodes nor stops the rest.
#include <catch2/catch.hpp>
#include <filesystem>
#include <map>

#include "lithe/host/spec_error.h"
#include "lithe/study/run.h"
#include "lithe/study/test/study_files.h"
#include "lithe/study/test/study_registry.h"

using namespace lithe;
using test::count_lines;
using test::result_files;
using test::slurp;
namespace fs = std::filesystem;

namespace {

const host::Registry& registry() { return test::fixture_registry(); }

study::Spec spec(const std::string& learner = "{name: random}", const std::string& extra = "") {
  return test::spec_from_yaml(
      "lithe: 1\n"
      "name: run_test\n"
      "activities: [locking_every_window, cleaning_microwave_oven]\n"
      "simulator: {name: symbolic}\n"
      "encoder: {name: hashing}\n"
      "learner: " +
          learner +
          "\n"
          "train: {episodes: 6, runs: 2}\n" +
          extra,
      "run_test.yaml", registry());
}

fs::path scratch(const std::string& name) { return test::fresh_dir("run_test_" + name); }

}  // namespace

TEST_CASE("a study writes its results, resumes, and reproduces", "[study][run]") {
  REQUIRE(registry().find(Kind::Simulator, "symbolic") != nullptr);
  const fs::path out = scratch("a"), again = scratch("b");
  study::RunOptions opt;
  opt.out = out;
  auto o = study::run_study(spec(), registry(), opt);
  CHECK(o.runs_total == 4);
  CHECK(o.runs_done == 4);
  CHECK(o.failures.empty());
  for (const char* act : {"locking_every_window", "cleaning_microwave_oven"}) {
    for (int k = 0; k < 2; ++k) {
      fs::path dir = out / "runs" / act / ("run_" + std::to_string(k));
      CHECK(count_lines(dir / "episodes.csv") == 7);  // header + 6 episodes
      CHECK(fs::exists(dir / "result.json"));
      CHECK(fs::exists(dir / "policy"));
    }
  }
  CHECK(count_lines(out / "summary.csv") == 3);
  // The version recorded is the project's (CMakeLists.txt project(VERSION)).
  CHECK_THAT(slurp(out / "spec.yaml"), Catch::Contains("lithe_version: " LITHE_PROJECT_VERSION));

  // Run 1 differs from run 0 (another seed), and the same spec elsewhere gives the same files.
  fs::path r0 = out / "runs/locking_every_window/run_0/episodes.csv";
  fs::path r1 = out / "runs/locking_every_window/run_1/episodes.csv";
  CHECK(slurp(r0) != slurp(r1));
  opt.out = again;
  study::run_study(spec(), registry(), opt);
  CHECK(slurp(r0) == slurp(again / "runs/locking_every_window/run_0/episodes.csv"));
  CHECK(slurp(out / "summary.csv") == slurp(again / "summary.csv"));

  // Resume: complete runs are skipped; a removed one is redone.
  fs::remove(out / "runs/cleaning_microwave_oven/run_1/result.json");
  opt.out = out;
  auto resumed = study::run_study(spec(), registry(), opt);
  CHECK(resumed.runs_resumed == 3);
  CHECK(resumed.runs_done == 1);
  CHECK(slurp(out / "summary.csv") == slurp(again / "summary.csv"));

  // Another learner setting redoes every run (each run's inputs changed), and writes what a
  // fresh folder would.
  auto other = spec("{name: random, use_mask: true}");
  auto changed = study::run_study(other, registry(), opt);
  CHECK(changed.runs_redone == 4);
  CHECK(changed.runs_resumed == 0);
  opt.out = again;
  fs::remove_all(again);
  study::run_study(other, registry(), opt);
  CHECK(slurp(out / "summary.csv") == slurp(again / "summary.csv"));
  CHECK(slurp(out / "spec.yaml") == slurp(again / "spec.yaml"));
  fs::remove_all(out);
  fs::remove_all(again);
}

TEST_CASE("a run that throws keeps its episodes and the study goes on", "[study][run]") {
  REQUIRE(registry().find(Kind::Simulator, "symbolic") != nullptr);
  const fs::path out = scratch("flaky");
  study::RunOptions opt;
  opt.out = out;
  // Run k gets seed k: run 1 of each activity fails after 2 episodes.
  auto o = study::run_study(spec("{name: flaky, fail_seed: 1, fail_after: 2}"), registry(), opt);
  CHECK(o.runs_done == 2);
  REQUIRE(o.failures.size() == 2);
  CHECK_THAT(o.failures[0], Catch::Contains("locking_every_window run 1") &&
                                Catch::Contains("failed on purpose in episode 2"));
  fs::path failed = out / "runs/locking_every_window/run_1";
  CHECK(count_lines(failed / "episodes.csv") == 3);  // the 2 episodes before the failure survive
  CHECK_THAT(slurp(failed / "error.txt"), Catch::Contains("failed on purpose"));
  CHECK_FALSE(fs::exists(failed / "result.json"));
  CHECK(fs::exists(out / "runs/cleaning_microwave_oven/run_0/result.json"));
  fs::remove_all(out);
}

TEST_CASE("results are the same on any number of threads", "[study][run][threads]") {
  REQUIRE(registry().find(Kind::Simulator, "symbolic") != nullptr);
  std::map<std::string, std::string> first;
  for (int threads : {1, 2, 3}) {
    INFO("threads " << threads);
    const fs::path out = scratch("threads_" + std::to_string(threads));
    study::RunOptions opt;
    opt.out = out;
    auto s = spec("{name: random}", "threads: " + std::to_string(threads) + "\n");
    CHECK(s.threads == threads);
    auto o = study::run_study(s, registry(), opt);
    CHECK(o.runs_done == 4);
    CHECK(o.failures.empty());
    const auto files = result_files(out);
    CHECK(files.size() >= 3 + 4 * 2);  // spec.yaml, summary.{csv,json}; episodes.csv, policy
    if (first.empty()) {
      first = files;
    } else {
      CHECK(files == first);  // spec.yaml too: threads is not part of the results
    }
    fs::remove_all(out);
  }
  // Runs differ from each other (else "the same" would prove little).
  CHECK(first.at("runs/locking_every_window/run_0/episodes.csv") !=
        first.at("runs/locking_every_window/run_1/episodes.csv"));
}

TEST_CASE("a folder made on 1 thread resumes on 2", "[study][run][threads]") {
  const fs::path out = scratch("resume_threads");
  study::RunOptions opt;
  opt.out = out;
  study::run_study(spec("{name: random}", "threads: 1\n"), registry(), opt);
  const auto before = result_files(out);
  fs::remove(out / "runs/locking_every_window/run_0/result.json");
  auto o = study::run_study(spec("{name: random}", "threads: 2\n"), registry(), opt);
  CHECK(o.runs_resumed == 3);
  CHECK(o.runs_done == 1);
  CHECK(result_files(out) == before);
  fs::remove_all(out);
}

TEST_CASE("a failing run on a thread pool is recorded while the others finish",
          "[study][run][threads]") {
  const fs::path out = scratch("flaky_threads");
  study::RunOptions opt;
  opt.out = out;
  auto o = study::run_study(spec("{name: flaky, fail_seed: 0, fail_after: 1}", "threads: 2\n"),
                            registry(), opt);
  CHECK(o.runs_done == 2);
  REQUIRE(o.failures.size() == 2);
  // In job order, whichever thread finished first.
  CHECK_THAT(o.failures[0], Catch::StartsWith("scratch locking_every_window run 0: ") &&
                                Catch::Contains("failed on purpose in episode 1"));
  CHECK_THAT(o.failures[1], Catch::StartsWith("scratch cleaning_microwave_oven run 0: "));
  CHECK(fs::exists(out / "runs/locking_every_window/run_1/result.json"));
  CHECK(fs::exists(out / "runs/cleaning_microwave_oven/run_1/result.json"));
  CHECK_THAT(slurp(out / "runs/cleaning_microwave_oven/run_0/error.txt"),
             Catch::Contains("failed on purpose"));
  fs::remove_all(out);
}
