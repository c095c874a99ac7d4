// lithe run on a sweep, lithe rerun, and a similarity study's output: as a researcher uses them.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "run_lithe.h"

using lithe::test::read_file;
using lithe::test::run_lithe;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("lithe_sweep_cli_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// A tiny ppo transfer study swept over the fine-tuning's learning rate (an init_from option)
// (an encoder's width too, one value): 2 settings of 5 runs (1 source run, 2 baselines, 2
// transfer runs).
fs::path write_sweep(const fs::path& dir, const std::string& values = "[0.0, 0.001]") {
  const fs::path spec = dir / "sweep.yaml";
  std::ofstream(spec) << "lithe: 1\nname: tiny_sweep\nstudy: transfer\n"
                         "activities: [locking_every_window, cleaning_microwave_oven]\n"
                         "simulator: {name: symbolic}\nencoder: {name: hashing, dim: 32}\n"
                         "learner: {name: ppo, n_steps: 32, batch_size: 16, n_epochs: 1}\n"
                         "train: {episodes: 3, runs: 1}\n"
                         "transfer: {sources: [locking_every_window], targets: "
                         "[cleaning_microwave_oven], episodes: 3, windows: [3], seeds: 2}\n"
                         "analysis: {resamples: 50}\n"
                         "sweep:\n  keys:\n    transfer.variants.paper.learning_rate: "
                      << values << "\n    encoder.dim: [16]\n";
  return spec;
}

nlohmann::json json_of(const fs::path& file) { return nlohmann::json::parse(read_file(file)); }

}  // namespace

TEST_CASE("a sweep runs every setting as a study and names the best per activity", "[cli][sweep]") {
  const fs::path dir = scratch("run");
  const fs::path spec = write_sweep(dir), out = dir / "out";
  const auto r = run_lithe("-q run " + spec.string() + " --out " + out.string());
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("10 runs done, 0 resumed, 0 failed") &&
                        Catch::Contains("best setting per activity"));
  const auto j = json_of(out / "results.json");
  REQUIRE(j["sweep"]["settings"].size() == 2);
  // The grid, first key outermost; each setting's spec holds its values.
  CHECK(j["sweep"]["settings"][1]["values"]["transfer.variants.paper.learning_rate"] == "0.001");
  CHECK(j["sweep"]["settings"][1]["values"]["encoder.dim"] == "16");
  const std::string setting1 = read_file(out / "settings/setting_1/spec.yaml");
  CHECK_THAT(setting1, Catch::Contains("learning_rate: 0.001") && Catch::Contains("dim: 16"));
  CHECK_THAT(j["measure"].get<std::string>(), Catch::Contains("final reward"));
  // The best of each row is the setting with the highest mean, its spread over the seeds.
  REQUIRE(j["best"].size() == 2);  // scratch locking_every_window, transfer cleaning_microwave_oven
  for (const auto& b : j["best"]) {
    double top = -1e300;
    for (const auto& s : j["settings"])
      for (const auto& m : s["measures"])
        if (m["phase"] == b["phase"] && m["activity"] == b["activity"])
          top = std::max(top, m["mean"].get<double>());
    CHECK(b["mean"].get<double>() == top);
    const auto& seeds = b["per_seed"];
    CHECK(seeds.size() == (b["phase"] == "scratch" ? 1u : 2u));
    double mean = 0;
    for (const auto& x : seeds) mean += x.get<double>() / static_cast<double>(seeds.size());
    CHECK(b["mean"].get<double>() == Approx(mean));
    CHECK(b["min"].get<double>() <= b["mean"].get<double>());
    CHECK(b["max"].get<double>() >= b["mean"].get<double>());
  }
  // lithe report on the sweep's folder redraws its tables from the settings' curves alone.
  const std::string results = read_file(out / "results.json");
  fs::remove(out / "report.md");
  CHECK(run_lithe("-q report " + out.string()).exit_code == 0);
  CHECK(read_file(out / "results.json") == results);
  CHECK_THAT(read_file(out / "report.md"), Catch::Contains("## Best setting per activity"));
  // A setting's runs are the runs of the plain spec with its values (the same run identity).
  const fs::path plain = dir / "plain.yaml", plain_out = dir / "plain_out";
  std::string text = read_file(spec);
  text = text.substr(0, text.find("sweep:"));
  std::ofstream(plain) << text;
  const auto p = run_lithe("-q run " + plain.string() + " --out " + plain_out.string() +
                           " --set transfer.variants.paper.learning_rate=0.001 --set "
                           "encoder.dim=16");
  REQUIRE(p.exit_code == 0);
  const std::string run = "transfer/paper/locking_every_window/cleaning_microwave_oven/seed_1";
  CHECK(read_file(plain_out / run / "episodes.csv") ==
        read_file(out / "settings/setting_1" / run / "episodes.csv"));
  CHECK(json_of(plain_out / "results.json")["transfer"] ==
        json_of(out / "settings/setting_1/results.json")["transfer"]);

  SECTION("interrupted, the same command resumes and writes the same results") {
    const std::string before = read_file(out / "results.json");
    // What a kill leaves: runs without result.json, the study-level files not yet written.
    fs::remove(out / "settings/setting_0" / run / "result.json");
    fs::remove(out / "settings/setting_1/runs/locking_every_window/run_0/result.json");
    fs::remove(out / "settings/setting_1/results.json");
    fs::remove(out / "results.json");
    const auto again =
        run_lithe("-q run " + spec.string() + " --out " + out.string() + " --set threads=1");
    INFO(again.err);
    REQUIRE(again.exit_code == 0);
    // The redone source run gives the same policy (same seed): its transfer runs stay valid.
    CHECK_THAT(again.out, Catch::Contains("2 runs done, 8 resumed"));
    CHECK(read_file(out / "results.json") == before);
    // Another sweep into the same folder is refused, naming the difference.
    const fs::path other = write_sweep(dir, "[0.0, 0.002]");
    const auto refused = run_lithe("-q run " + other.string() + " --out " + out.string());
    CHECK(refused.exit_code == 2);
    CHECK_THAT(refused.err, Catch::Contains("holds results of a different spec"));
  }

  SECTION("lithe rerun repeats it from the provenance and compares every number") {
    const auto same = run_lithe("-q rerun " + out.string() + " --out " + (dir / "re1").string());
    INFO(same.err);
    CHECK(same.exit_code == 0);
    CHECK_THAT(same.out, Catch::Contains("rerun matches"));
    // A recorded number tampered with is a difference, named by file and key.
    auto tampered = json_of(out / "settings/setting_1/results.json");
    tampered["scratch"]["locking_every_window"]["final_mean_reward"] =
        tampered["scratch"]["locking_every_window"]["final_mean_reward"].get<double>() + 1;
    std::ofstream(out / "settings/setting_1/results.json") << tampered.dump(2);
    const auto differs = run_lithe("-q rerun " + out.string() + " --out " + (dir / "re2").string());
    CHECK(differs.exit_code == 4);
    CHECK_THAT(differs.out,
               Catch::Contains("rerun differs: 1 difference") &&
                   Catch::Contains("settings/setting_1/results.json: "
                                   "scratch.locking_every_window.final_mean_reward: was"));
    // A recorded plugin version that is not the installed one refuses the rerun.
    tampered["provenance"]["plugins"]["learner"]["version"] = "0.0.1";
    std::ofstream(out / "settings/setting_1/results.json") << tampered.dump(2);
    const auto refused = run_lithe("-q rerun " + out.string() + " --out " + (dir / "re3").string());
    CHECK(refused.exit_code == 2);
    CHECK_THAT(refused.err, Catch::Contains("learner 'ppo': recorded version 0.0.1, installed"));
    CHECK_FALSE(fs::exists(dir / "re3" / "results.json"));
    // Into a folder that holds files it would resume, not repeat: refused.
    const auto full = run_lithe("-q rerun " + out.string() + " --out " + (dir / "re1").string() +
                                " --allow-changed-plugins");
    CHECK(full.exit_code == 2);
    CHECK_THAT(full.err, Catch::Contains("a rerun needs a new folder"));
  }
}

TEST_CASE("lithe rerun of a plain study matches, and a tampered episode differs", "[cli][rerun]") {
  const fs::path dir = scratch("rerun_plain");
  const fs::path spec = dir / "s.yaml", out = dir / "out";
  std::ofstream(spec) << "lithe: 1\nname: plain\nactivities: [locking_every_window, "
                         "storing_food]\nsimulator: {name: symbolic}\nencoder: {name: hashing, "
                         "dim: 32}\nlearner: {name: random, seed: 5}\ntrain: {episodes: 4, runs: "
                         "2}\n";
  REQUIRE(run_lithe("-q run " + spec.string() + " --out " + out.string()).exit_code == 0);
  const auto same = run_lithe("-q rerun " + out.string());
  INFO(same.err);
  CHECK(same.exit_code == 0);
  CHECK_THAT(same.out, Catch::Contains("rerun matches"));
  CHECK(fs::exists(dir / "out-rerun" / "results.json"));
  const fs::path episodes = out / "runs/storing_food/run_1/episodes.csv";
  std::string text = read_file(episodes);
  const size_t line2 = text.find('\n') + 1;
  text.replace(line2, text.find(',', line2) - line2, "7");  // the first episode's number
  std::ofstream(episodes) << text;
  const auto differs = run_lithe("-q rerun " + out.string() + " --out " + (dir / "r2").string());
  CHECK(differs.exit_code == 4);
  CHECK_THAT(differs.out, Catch::Contains("runs/storing_food/run_1/episodes.csv line 2: was '7,"));
}

TEST_CASE("a similarity study prints no scratch table and no interval boilerplate",
          "[cli][similarity]") {
  const fs::path dir = scratch("similarity");
  const fs::path spec = dir / "s.yaml", out = dir / "out";
  std::ofstream(spec) << "lithe: 1\nname: sim\nstudy: similarity\nactivities: "
                         "[locking_every_window, storing_food]\nencoders: [{name: hashing}]\n";
  const auto r = run_lithe("-q run " + spec.string() + " --out " + out.string());
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, !Catch::Contains("final reward") && Catch::Contains("0 runs done"));
  const std::string report = read_file(out / "report.md");
  CHECK_THAT(report, Catch::Contains("Similarity only") && Catch::Contains("## Similarity"));
  CHECK_THAT(report, !Catch::Contains("Confidence intervals") &&
                         !Catch::Contains("transfer ratio") && !Catch::Contains("Scratch:"));
}
