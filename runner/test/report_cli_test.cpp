// `lithe report DIR` through the real binary: it redraws a study folder from its inputs,
// keeps the recorded options (same numbers on a redraw), and refuses bad folders with code 2.
#include <catch2/catch.hpp>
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
