// `lithe report DIR` through the real binary: it redraws a study folder from its inputs,
// keeps the recorded options (same numbers on a redraw), and refuses bad folders, bad counts and
// another study's results.json with code 2.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "lithe/study/report.h"
#include "lithe/study/test/synthetic_study.h"
#include "run_lithe.h"

using lithe::test::read_file;
using lithe::test::run_lithe;
namespace fs = std::filesystem;

namespace {
fs::path folder(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("lithe_report_cli_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}
}  // namespace

TEST_CASE("lithe report redraws every output of a study folder from its inputs", "[cli][report]") {
  const fs::path dir = folder("synthetic");
  lithe::study::write_inputs(dir, lithe::test::synthetic_study());
  auto r = run_lithe("report " + dir.string() + " --windows 20 40 --resamples 300 --seed 5");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("report.html") && Catch::Contains("1 missing item"));
  const auto j = nlohmann::json::parse(read_file(dir / "results.json"));
  CHECK(j["analysis_options"]["bootstrap_resamples"] == 300);
  CHECK(j["analysis_options"]["bootstrap_seed"] == 5);
  CHECK(j["transfer"]["ratio"].contains("40"));
  CHECK(fs::exists(dir / "report.md"));
  CHECK(fs::exists(dir / "matrices" / "ratio_default_W20.csv"));
  if (lithe::study::gnuplot_available())
    CHECK(fs::exists(dir / "figures" / "similarity_hashing.svg"));

  // A redraw without options uses the recorded ones: the same numbers.
  const std::string before = read_file(dir / "results.json");
  auto again = run_lithe("-q report " + dir.string(),
                         "LITHE_GNUPLOT=lithe-no-such-gnuplot");  // numbers only
  REQUIRE(again.exit_code == 0);
  CHECK(read_file(dir / "results.json") == before);
}

TEST_CASE("lithe report --reward-floor moves the ratio's zero, and a redraw keeps it",
          "[cli][report]") {
  const fs::path dir = folder("floor");
  lithe::study::write_inputs(dir, lithe::test::synthetic_study());
  const std::string numbers_only = "LITHE_GNUPLOT=lithe-no-such-gnuplot";
  REQUIRE(run_lithe("-q report " + dir.string() + " --windows 20 40 --resamples 50", numbers_only)
              .exit_code == 0);
  const auto paper = nlohmann::json::parse(read_file(dir / "results.json"));
  CHECK(paper["analysis_options"]["reward_floor"] == -64.0);
  auto r = run_lithe("-q report " + dir.string() + " --reward-floor -264", numbers_only);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto low = nlohmann::json::parse(read_file(dir / "results.json"));
  CHECK(low["analysis_options"]["reward_floor"] == -264.0);
  CHECK(low["reward_floor_check"]["floor"] == -264.0);
  CHECK(low["reward_floor_check"]["below"] == 0);
  CHECK(low["reward_floor_check"]["episodes"] == paper["reward_floor_check"]["episodes"]);
  // A lower zero pulls every ratio towards 1.
  const auto& at_64 = paper["transfer"]["ratio"]["40"]["mean"];
  const auto& at_264 = low["transfer"]["ratio"]["40"]["mean"];
  size_t compared = 0;
  for (size_t i = 0; i < at_64.size(); ++i)
    for (size_t k = 0; k < at_64[i].size(); ++k) {
      if (at_64[i][k].is_null()) continue;
      CHECK(std::abs(at_264[i][k].get<double>() - 1) < std::abs(at_64[i][k].get<double>() - 1));
      ++compared;
    }
  CHECK(compared == 4);
  REQUIRE(run_lithe("-q report " + dir.string(), numbers_only).exit_code == 0);
  CHECK(nlohmann::json::parse(
            read_file(dir / "results.json"))["analysis_options"]["reward_floor"] == -264.0);
  for (const char* bad : {"low", "-64x", "inf"}) {
    auto b = run_lithe("report " + dir.string() + " --reward-floor " + bad);
    CHECK(b.exit_code == 2);
    CHECK_THAT(b.err, Catch::Contains("--reward-floor: expected a finite number"));
  }
}

TEST_CASE("lithe report refuses a folder without curves or with malformed ones", "[cli][report]") {
  const fs::path dir = folder("bad");
  auto r = run_lithe("report " + dir.string());
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("no curves.csv and no runs/"));
  std::ofstream(dir / "curves.csv") << "study,source,target,variant,run,episode,reward,steps\n"
                                       "scratch,,a,scratch,x,1,2,3\n";
  r = run_lithe("report " + dir.string());
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("curves.csv:2: column 'run': expected a non-negative integer"));
  CHECK(run_lithe("report " + (dir / "nowhere").string()).exit_code == 2);
}

TEST_CASE("lithe report reads a real scratch study's runs", "[cli][report]") {
  const fs::path dir = folder("scratch_study");
  std::ofstream(dir / "spec.in.yaml")
      << "lithe: 1\nname: report_cli\nstudy: scratch\n"
         "activities: [locking_every_window, cleaning_microwave_oven]\n"
         "simulator: {name: symbolic}\nencoder: {name: hashing, dim: 32}\n"
         "learner: {name: random}\ntrain: {episodes: 20, runs: 2}\n";
  auto run =
      run_lithe("-q run " + (dir / "spec.in.yaml").string() + " --out " + (dir / "out").string());
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  auto r = run_lithe("-q report " + (dir / "out").string() + " --resamples 200");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::ordered_json::parse(read_file(dir / "out" / "results.json"));
  REQUIRE(j["scratch"].size() == 2);
  CHECK(j["scratch"].begin().key() == "locking_every_window");  // the spec's order
  const auto& w = j["scratch"]["locking_every_window"];
  CHECK(w["runs"] == nlohmann::ordered_json::array({0, 1}));
  const double chosen = w["final_rewards"][w["chosen_run"].get<size_t>()];
  CHECK(w["final_mean_reward"] == chosen);
  CHECK(chosen >= w["final_rewards"][0].get<double>());
  CHECK(chosen >= w["final_rewards"][1].get<double>());
  CHECK(j["provenance"]["name"] == "report_cli");
  CHECK_THAT(j["provenance"]["spec"].get<std::string>(), Catch::Contains("locking_every_window"));
  CHECK_THAT(read_file(dir / "out" / "report.md"),
             Catch::Contains("report_cli") && Catch::Contains("196.0") && Catch::Contains("189.0"));
}

namespace {

// Every file's name under `dir`, longest first.
size_t longest_file_name(const fs::path& dir) {
  size_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    n = std::max(n, e.path().filename().string().size());
  return n;
}

// The synthetic study with every activity, variant and encoder name made `length` characters.
lithe::study::StudyData long_names(size_t length) {
  auto data = lithe::test::synthetic_study();
  auto grow = [&](std::string& s) {
    if (!s.empty() && s != "scratch") s += std::string(length - s.size(), 'x');
  };
  for (auto& c : data.curves) {
    grow(c.source);
    grow(c.target);
    grow(c.variant);
  }
  for (auto& f : data.failures) {
    grow(f.source);
    grow(f.target);
    grow(f.variant);
  }
  for (auto& m : data.similarity) {
    grow(m.encoder);
    for (auto& a : m.activities) grow(a);
  }
  return data;
}

}  // namespace

TEST_CASE("lithe report refuses counts that are no counts, and windows longer than the runs",
          "[cli][report]") {
  const fs::path dir = folder("counts");
  lithe::study::write_inputs(dir, lithe::test::synthetic_study());
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {"--windows -3", "--windows: -3 is out of range [1, inf]"},
           {"--windows 0", "--windows: 0 is out of range [1, inf]"},
           {"--windows 20 20", "--windows: window 20 is listed twice"},
           {"--windows 2x", "--windows: expected an int, got '2x'"},
           {"--resamples 0", "--resamples: 0 is out of range [1, inf]"},
           {"--seed -1", "--seed: -1 is out of range [0, inf]"},
           // The spec's own refusal: the synthetic transfer runs have 40 episodes.
           {"--windows 20 41",
            "--windows: window 41 is longer than the 40 episodes of a "
            "transfer run (the longest in " +
                (dir / "curves.csv").string() + ")"}}) {
    INFO(args);
    const auto r = run_lithe("-q report " + dir.string() + " " + args);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains(message));
    CHECK_FALSE(fs::exists(dir / "results.json"));  // nothing recorded
  }
  REQUIRE(run_lithe("-q report " + dir.string() + " --windows 40").exit_code == 0);
}

TEST_CASE("lithe report --windows replaces the matrices and figures of the earlier windows",
          "[cli][report]") {
  const fs::path dir = folder("rewindow");
  lithe::study::write_inputs(dir, lithe::test::synthetic_study());
  REQUIRE(run_lithe("-q report " + dir.string() + " --windows 20 40 --resamples 50").exit_code ==
          0);
  REQUIRE(fs::exists(dir / "matrices" / "forgetting_default_W40_ci_low.csv"));
  const bool figures = lithe::study::gnuplot_available();
  if (figures) REQUIRE(fs::exists(dir / "figures" / "ratio_default_W40.svg"));
  std::ofstream(dir / "matrices" / "my_notes.csv") << "mine\n";  // not lithe's: stays
  // A temporary of a killed writer (a pid that no longer exists), and one of a living process.
  const pid_t dead = fork();
  if (dead == 0) _exit(0);
  REQUIRE(dead > 0);
  REQUIRE(::waitpid(dead, nullptr, 0) == dead);
  const fs::path stale = dir / "matrices" / ("ratio_default_W20.csv.tmp." + std::to_string(dead));
  const fs::path live =
      dir / "matrices" / ("ratio_default_W20.csv.tmp." + std::to_string(getpid()));
  std::ofstream(stale) << "half";
  std::ofstream(live) << "in progress";

  REQUIRE(run_lithe("-q report " + dir.string() + " --windows 20").exit_code == 0);
  CHECK(fs::exists(dir / "matrices" / "ratio_default_W20.csv"));
  for (const char* gone : {"ratio_default_W40.csv", "final_gain_freeze_trunk_W40_ci_high.csv",
                           "forgetting_default_W40_ci_low.csv"}) {
    INFO(gone);
    CHECK_FALSE(fs::exists(dir / "matrices" / gone));
  }
  CHECK(fs::exists(dir / "matrices" / "my_notes.csv"));
  CHECK_FALSE(fs::exists(stale));
  CHECK(fs::exists(live));
  if (figures) {
    CHECK(fs::exists(dir / "figures" / "ratio_default_W20.svg"));
    CHECK_FALSE(fs::exists(dir / "figures" / "ratio_default_W40.svg"));
    CHECK_FALSE(fs::exists(dir / "figures" / "ratio_default_W40.png"));
  }
}

TEST_CASE(
    "lithe report: names at the 200-character limit make files within it, and a figure "
    "gnuplot cannot draw is a failure",
    "[cli][report]") {
  const fs::path dir = folder("long_names");
  lithe::study::write_inputs(dir, long_names(200));
  auto r = run_lithe("report " + dir.string() + " --windows 20 40 --resamples 50");
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(longest_file_name(dir) <= 200);
  if (lithe::study::gnuplot_available()) {
    // As many figures as with short names.
    const fs::path short_dir = folder("short_names");
    lithe::study::write_inputs(short_dir, lithe::test::synthetic_study());
    const auto s = run_lithe("report " + short_dir.string() + " --windows 20 40 --resamples 50");
    REQUIRE(s.exit_code == 0);
    const auto figures = [](const std::string& out) {
      return out.substr(out.find("report: "), out.find(" figures") - out.find("report: "));
    };
    CHECK(figures(r.out).substr(figures(r.out).rfind('(')) ==
          figures(s.out).substr(figures(s.out).rfind('(')));
    CHECK_THAT(r.out, !Catch::Contains("(0 figures"));
  }
  // A gnuplot that is there and fails: the numbers are written, the command fails.
  const fs::path broken = dir / "broken_gnuplot";
  std::ofstream(broken) << "#!/bin/sh\necho 'cannot draw' >&2\nexit 1\n";
  fs::permissions(broken, fs::perms::owner_all);
  r = run_lithe("-q report " + dir.string(), "LITHE_GNUPLOT=" + broken.string());
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("failed: No figures: gnuplot failed"));
  CHECK(fs::exists(dir / "results.json"));
}

TEST_CASE("lithe report checks a folder against its spec.yaml", "[cli][report]") {
  const fs::path dir = folder("spec_check");
  lithe::study::write_inputs(dir, lithe::test::synthetic_study());
  const std::string spec =
      "lithe_version: x\nname: mine\nstudy: transfer\ntransfer:\n  episodes: 40\n  windows: [10, "
      "30]\nanalysis:\n  resamples: 40\n  seed: 3\n";
  std::ofstream(dir / "spec.yaml") << spec;
  SECTION("without a results.json, the spec's options") {
    auto r = run_lithe("-q report " + dir.string());
    INFO(r.err);
    REQUIRE(r.exit_code == 0);
    const auto j = nlohmann::json::parse(read_file(dir / "results.json"));
    CHECK(j["analysis_options"]["windows"] == nlohmann::json::array({10, 30}));
    CHECK(j["analysis_options"]["bootstrap_resamples"] == 40);
    CHECK(j["provenance"]["name"] == "mine");
    CHECK(j["provenance"]["spec"] == spec);
    // Another study's results.json is refused, and left as it is.
    std::ofstream(dir / "spec.yaml") << spec << "seed: 9\n";
    const std::string foreign = read_file(dir / "results.json");
    r = run_lithe("-q report " + dir.string());
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains((dir / "results.json").string() + " was not written for " +
                                      (dir / "spec.yaml").string() + " (line 10: 'seed: 9'"));
    CHECK(read_file(dir / "results.json") == foreign);
  }
  SECTION("a transfer study's folder without curves.csv is refused, naming it") {
    fs::remove(dir / "curves.csv");
    fs::create_directories(dir / "runs" / "storing_food" / "run_0");  // its sources' runs
    fs::create_directories(dir / "baseline");
    const auto r = run_lithe("-q report " + dir.string());
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("no curves.csv, and this is a transfer study"));
    CHECK_FALSE(fs::exists(dir / "results.json"));
  }
  SECTION("its spec.yaml is read through the bounded YAML reader") {
    std::string laughs = "a0: &a0 [lol]\n";
    for (int i = 1; i <= 10; ++i) {
      laughs += "a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
      for (int k = 0; k < 10; ++k)
        laughs += std::string(k ? ", " : "") + "*a" + std::to_string(i - 1);
      laughs += "]\n";
    }
    std::ofstream(dir / "spec.yaml") << laughs;
    const auto r = run_lithe("-q report " + dir.string());
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains((dir / "spec.yaml").string()) && Catch::Contains("alias"));
    CHECK_FALSE(fs::exists(dir / "results.json"));
  }
}
