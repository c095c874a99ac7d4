// lithe run as a careless or hostile user drives it: full disks, two processes on one results
// folder, results folders tampered with between runs. Nothing computed may be lost, and nothing
// may be reported as done that is not on disk as reported.
#include <signal.h>
#include <sys/mount.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>

#include "lithe/host/files.h"
#include "run_lithe.h"

using lithe::test::read_file;
using lithe::test::run_lithe;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  fs::path p = fs::temp_directory_path() / ("lithe_study_cli_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// A small study: 2 runs of 3 episodes of one activity on the symbolic simulator.
fs::path write_spec(const fs::path& dir, const std::string& activity = "locking_every_window",
                    const std::string& train = "{episodes: 3, runs: 2}") {
  const fs::path spec = dir / "spec_in.yaml";
  std::ofstream(spec) << "lithe: 1\nname: cli_study\nactivities: [" << activity
                      << "]\nsimulator: {name: symbolic}\nencoder: {name: hashing, dim: 32}\n"
                         "learner: {name: random}\ntrain: "
                      << train << "\n";
  return spec;
}

std::string run_args(const fs::path& spec, const fs::path& out, const std::string& extra = "") {
  return "-q run " + spec.string() + " --out " + out.string() + " " + extra;
}

fs::path run_dir(const fs::path& out, int k, const std::string& activity = "locking_every_window") {
  return out / "runs" / activity / ("run_" + std::to_string(k));
}

}  // namespace

TEST_CASE("a failed write is a failed run, never '0 failed'", "[cli][study][disk]") {
  const fs::path dir = scratch("fail_write");
  const fs::path spec = write_spec(dir);
  for (const char* file : {"episodes.csv", "result.json"}) {
    INFO(file);
    const fs::path out = dir / (std::string("out_") + file);
    const auto r = run_lithe(run_args(spec, out), std::string("LITHE_TEST_FAIL_WRITES=") + file);
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err, Catch::Contains(std::string("cannot write ")) && Catch::Contains(file) &&
                          Catch::Contains("No space left on device"));
    // The two runs and the activity's reference run (random policy, planner) failed to write.
    CHECK_THAT(r.out, Catch::Contains("0 runs done") && Catch::Contains("3 failed") &&
                          Catch::Contains("references beside Table 1 (random policy, planner): "
                                          "0 done"));
    CHECK_FALSE(fs::exists(run_dir(out, 0) / "result.json"));
    CHECK_FALSE(fs::exists(out / "reference" / "locking_every_window" / "result.json"));
    // Without the failure the same folder resumes and completes both runs.
    const auto again = run_lithe(run_args(spec, out));
    CHECK(again.exit_code == 0);
    CHECK_THAT(again.out, Catch::Contains("2 runs done, 0 resumed, 0 failed") &&
                              Catch::Contains("(random policy, planner): 1 done"));
  }
  // The summary is the study's last write: the study fails naming it; the runs stay complete.
  const fs::path out = dir / "out_summary";
  const auto r = run_lithe(run_args(spec, out), "LITHE_TEST_FAIL_WRITES=summary.json");
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("summary.json: No space left on device"));
  CHECK(fs::exists(run_dir(out, 1) / "result.json"));
  CHECK_FALSE(fs::exists(out / "summary.json"));
  const auto again = run_lithe(run_args(spec, out));
  CHECK(again.exit_code == 0);
  CHECK_THAT(again.out, Catch::Contains("0 runs done, 2 resumed, 0 failed"));
}

TEST_CASE("a failed run's folder holds nothing that looks like a result", "[cli][study][disk]") {
  const fs::path dir = scratch("failed_folder");
  const fs::path spec = write_spec(dir);
  const fs::path out = dir / "out";
  REQUIRE(run_lithe(run_args(spec, out)).exit_code == 0);
  // An attempt that saved its policy but was killed before its result.json...
  fs::remove(run_dir(out, 0) / "result.json");
  std::ofstream(run_dir(out, 0) / "result.json.tmp.999999999") << "{";
  REQUIRE(fs::exists(run_dir(out, 0) / "policy"));
  // ...then an attempt that fails before its first episode: its error.txt, and an episodes.csv
  // without episodes (not the earlier attempt's), are all that is left.
  const auto r = run_lithe(run_args(spec, out), "LITHE_TEST_FAIL_WRITES=episodes.csv");
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.out, Catch::Contains("0 runs done, 1 resumed, 1 failed"));
  std::set<std::string> left;
  for (const auto& e : fs::directory_iterator(run_dir(out, 0)))
    left.insert(e.path().filename().string());
  left.erase("episodes.csv");
  CHECK(left == std::set<std::string>{"error.txt"});
  if (fs::exists(run_dir(out, 0) / "episodes.csv")) {
    const std::string episodes = read_file(run_dir(out, 0) / "episodes.csv");
    CHECK(std::count(episodes.begin(), episodes.end(), '\n') <= 1);  // a header at most
  }
  CHECK(fs::exists(run_dir(out, 1) / "policy"));  // the complete run is untouched
  CHECK(fs::exists(run_dir(out, 1) / "result.json"));
}

TEST_CASE("a study on a really full disk fails and loses nothing it reported",
          "[cli][study][disk]") {
  const fs::path dir = scratch("tmpfs");
  const fs::path mnt = dir / "mnt";
  fs::create_directories(mnt);
  // A 16 KiB filesystem holds the spec and a little more, not two runs. Needs root (CI and the
  // dev container are); elsewhere the write hook above covers the same code.
  if (::mount("tmpfs", mnt.c_str(), "tmpfs", 0, "size=16k") != 0) {
    WARN("cannot mount a tmpfs here (not root?); skipped");
    return;
  }
  const fs::path spec = write_spec(dir, "locking_every_window", "{episodes: 2000, runs: 2}");
  const auto r = run_lithe(run_args(spec, mnt / "out"));
  CHECK(r.exit_code != 0);
  CHECK_THAT(r.err, Catch::Contains("episodes.csv: No space left on device"));
  // Whatever claims to be complete is complete: every result.json parses.
  for (int k = 0; k < 2; ++k) {
    const fs::path result = run_dir(mnt / "out", k) / "result.json";
    if (fs::exists(result)) CHECK_NOTHROW(nlohmann::json::parse(read_file(result)));
  }
  ::umount(mnt.c_str());
}

TEST_CASE("a second lithe run on the same folder fails at once naming the holder",
          "[cli][study][lock]") {
  const fs::path dir = scratch("lock");
  const fs::path spec = write_spec(dir, "locking_every_window", "{episodes: 100000000, runs: 1}");
  const fs::path out = dir / "out";
  const fs::path pid_file = dir / "pid";
  // The first process, in the background; its pid comes from the shell.
  const std::string first = "(" + std::string(LITHE_BINARY_DIR) + "/bin/lithe " +
                            run_args(spec, out) + " >/dev/null 2>&1 & echo $! >" +
                            pid_file.string() + ")";
  REQUIRE(std::system(first.c_str()) == 0);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < deadline &&
         !fs::exists(run_dir(out, 0) / "episodes.csv"))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const pid_t pid = std::stoi(read_file(pid_file));
  // Bounded, so that a second process that does not fail at once fails the test, not hangs it.
  const auto second = run_lithe(run_args(spec, out), "timeout 60");
  ::kill(pid, SIGKILL);
  CHECK(second.exit_code == 1);
  CHECK_THAT(second.err, Catch::Contains("is in use by process " + std::to_string(pid)));
  // The kernel released the lock with the process: the folder is usable again at once.
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const fs::path small = write_spec(dir);
  const auto third = run_lithe(run_args(small, dir / "out2"));
  CHECK(third.exit_code == 0);
}

TEST_CASE("an --out that is no folder is named, not 'File exists'", "[cli][study]") {
  const fs::path dir = scratch("out_link");
  const fs::path spec = write_spec(dir);
  fs::create_symlink(dir / "gone", dir / "link");
  const auto dangling = run_lithe(run_args(spec, dir / "link"));
  CHECK(dangling.exit_code == 2);
  CHECK_THAT(dangling.err, Catch::Contains("--out " + (dir / "link").string()) &&
                               Catch::Contains("symbolic link to " + (dir / "gone").string()) &&
                               Catch::Contains("does not exist"));
  std::ofstream(dir / "file") << "x";
  const auto file = run_lithe(run_args(spec, dir / "file"));
  CHECK(file.exit_code == 2);
  CHECK_THAT(file.err, Catch::Contains("exists and is not a folder"));
  // A link to a folder is a folder.
  fs::create_directories(dir / "real");
  fs::create_symlink(dir / "real", dir / "good_link");
  CHECK(run_lithe(run_args(spec, dir / "good_link")).exit_code == 0);
  CHECK(fs::exists(dir / "real" / "summary.csv"));
}

TEST_CASE("resume verifies what it finds", "[cli][study][resume]") {
  const fs::path dir = scratch("resume");
  const fs::path spec = write_spec(dir);
  const fs::path out = dir / "out";
  REQUIRE(run_lithe(run_args(spec, out)).exit_code == 0);
  const std::string summary = read_file(out / "summary.csv");

  SECTION("a deleted spec.yaml does not let other settings reuse the runs") {
    fs::remove(out / "spec.yaml");
    // Each run's result.json says what it was made from: the new budget redoes both.
    const auto r = run_lithe(run_args(spec, out, "--set train.episodes=4"));
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out,
               Catch::Contains("2 runs done, 0 resumed, 0 failed (2 of the runs done redone"));
    CHECK_THAT(read_file(out / "spec.yaml"), Catch::Contains("episodes: 4"));
    const std::string episodes = read_file(run_dir(out, 0) / "episodes.csv");
    CHECK(std::count(episodes.begin(), episodes.end(), '\n') == 5);  // header + 4 episodes
  }
  SECTION("validate --out says beforehand what would be reused, redone and run new") {
    const std::string spec_yaml = read_file(out / "spec.yaml");
    auto validate = [&](const std::string& set) {
      return run_lithe("validate " + spec.string() + " --out " + out.string() + " " + set);
    };
    const auto grown = validate("--set train.runs=3");
    INFO(grown.err);
    CHECK(grown.exit_code == 0);
    CHECK_THAT(grown.out, Catch::Contains("scratch: 2 reused, 0 redone, 1 new") &&
                              Catch::Contains("locking_every_window"));
    const auto changed = validate("--set train.episodes=4");
    CHECK(changed.exit_code == 0);
    CHECK_THAT(changed.out, Catch::Contains("scratch: 0 reused, 2 redone, 0 new") &&
                                Catch::Contains("budget.episodes: 3, now 4"));
    // Nothing was written: the same command runs, and resumes both runs.
    CHECK(read_file(out / "spec.yaml") == spec_yaml);
    CHECK(!fs::exists(out / "runs/locking_every_window/run_2"));
    const auto r = run_lithe(run_args(spec, out));
    CHECK_THAT(r.out, Catch::Contains("0 runs done, 2 resumed, 0 failed"));
    // A folder of another study is refused, naming both.
    const fs::path other = dir / "other_name.yaml";
    std::ofstream(other) << "lithe: 1\nname: another\nactivities: [locking_every_window]\n"
                            "simulator: {name: symbolic}\nencoder: {name: hashing, dim: 32}\n"
                            "learner: {name: random}\ntrain: {episodes: 3, runs: 2}\n";
    const auto foreign = run_lithe("validate " + other.string() + " --out " + out.string());
    CHECK(foreign.exit_code == 2);
    CHECK_THAT(foreign.err, Catch::Contains("holds results of study 'cli_study', not 'another'"));
  }
  SECTION("a result.json from another activity's run is refused") {
    const fs::path other = dir / "other";
    const fs::path other_spec = write_spec(dir, "cleaning_microwave_oven");
    REQUIRE(run_lithe(run_args(other_spec, other)).exit_code == 0);
    fs::copy_file(run_dir(other, 0, "cleaning_microwave_oven") / "result.json",
                  run_dir(out, 0) / "result.json", fs::copy_options::overwrite_existing);
    const auto r = run_lithe(run_args(write_spec(dir), out));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains((run_dir(out, 0) / "result.json").string()) &&
                          Catch::Contains("cleaning_microwave_oven"));
  }
  SECTION("a truncated or replaced episodes.csv or policy is noticed and the run redone") {
    for (const char* file : {"episodes.csv", "policy"}) {
      INFO(file);
      const fs::path f = run_dir(out, 1) / file;
      const std::string good = read_file(f);
      std::ofstream(f, std::ios::trunc) << good.substr(0, good.size() / 2);
      const auto r = run_lithe("run " + spec.string() + " --out " + out.string());
      CHECK(r.exit_code == 0);
      CHECK_THAT(r.err, Catch::Contains(f.string()) && Catch::Contains("checksum"));
      CHECK_THAT(r.out, Catch::Contains("1 runs done, 1 resumed, 0 failed"));
      CHECK(read_file(f) == good);  // same spec and seed: the same file again
      CHECK(read_file(out / "summary.csv") == summary);
    }
  }
  SECTION("a corrupt result.json is an error naming the file") {
    std::ofstream(run_dir(out, 0) / "result.json", std::ios::trunc) << "{\"stats\": ";
    const auto r = run_lithe(run_args(spec, out));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains((run_dir(out, 0) / "result.json").string()) &&
                          Catch::Contains("not valid JSON"));
  }
  SECTION("a complete run records what it is") {
    const auto j = nlohmann::json::parse(read_file(run_dir(out, 1) / "result.json"));
    CHECK(j["activity"] == "locking_every_window");
    CHECK(j["run"] == 1);
    CHECK(j["seed"] == 1);
    // SHA-256, named: a standard tool recomputes a file's (docs/specs.md).
    CHECK(j["inputs_digest"] == lithe::host::checksum_text(j["inputs"].dump()));
    CHECK(j["inputs"]["learner"]["params"]["seed"] == 1);
    CHECK(j["inputs"]["budget"]["episodes"].is_number());
    CHECK(j["inputs"]["activity"]["activity"] == "locking_every_window");
    CHECK_FALSE(j["inputs"].contains("analysis"));  // the analysis is no run's input
    CHECK(j["episodes_checksum"] ==
          lithe::host::checksum_text(read_file(run_dir(out, 1) / "episodes.csv")));
    CHECK_THAT(j["policy_checksum"].get<std::string>(), Catch::Matches("sha256:[0-9a-f]{64}"));
  }
  SECTION("a folder with the checksums earlier versions wrote still resumes") {
    // Rewritten as lithe before SHA-256 left it: 16 hex digits, no algorithm name.
    const std::string legacy = "0000000000000000";
    for (int k = 0; k < 2; ++k) {
      const fs::path run = run_dir(out, k);
      auto j = nlohmann::json::parse(read_file(run / "result.json"));
      // Before run inputs, the whole resolved spec's digest said what a run was made from.
      j.erase("inputs");
      j.erase("inputs_digest");
      j["spec_digest"] = lithe::host::checksum(out / "spec.yaml", legacy);
      j["episodes_checksum"] = lithe::host::checksum(run / "episodes.csv", legacy);
      j["policy_checksum"] = lithe::host::checksum(run / "policy", legacy);
      std::ofstream(run / "result.json", std::ios::trunc) << j.dump(2) << "\n";
    }
    const fs::path f = run_dir(out, 1) / "episodes.csv";
    const std::string good = read_file(f);
    const std::string again = "run " + spec.string() + " --out " + out.string();
    auto r = run_lithe(again);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.out, Catch::Contains("0 runs done, 2 resumed, 0 failed"));
    // And they are still checked: a truncated file is found in the old algorithm too.
    std::ofstream(f, std::ios::trunc) << good.substr(0, good.size() / 2);
    r = run_lithe(again);
    CHECK(r.exit_code == 0);
    CHECK_THAT(r.err, Catch::Contains(f.string()) && Catch::Contains("checksum"));
    CHECK_THAT(r.out, Catch::Contains("1 runs done, 1 resumed, 0 failed"));
    CHECK(read_file(f) == good);
  }
}

TEST_CASE("lithe run: a transfer study with a failing run exits 1 and reports it",
          "[cli][study][transfer]") {
  const fs::path dir = scratch("transfer");
  const fs::path spec = dir / "transfer.yaml";
  std::ofstream(spec) << "lithe: 1\nname: cli_transfer\nstudy: transfer\n"
                         "activities: [locking_every_window, cleaning_microwave_oven]\n"
                         "simulator: {name: symbolic}\nencoder: {name: hashing, dim: 32}\n"
                         "learner: {name: flaky, fail_seed: 1, fail_after: 1}\n"
                         "train: {episodes: 4, runs: 2}\n"
                         "transfer: {episodes: 6, windows: [3, 6], seeds: 2}\n"
                         "encoders: [{name: hashing, dim: 32}]\n"
                         "analysis: {resamples: 50, head_episodes: 2}\n";
  const std::string plugins = std::string("--plugin-path ") + LITHE_FIXTURE_DIR + "/flaky_learner ";
  const fs::path out = dir / "out";
  const auto r = run_lithe(plugins + run_args(spec, out));
  CHECK(r.exit_code == 1);
  // 4 scratch, 4 baseline and 4 transfer runs; seed 1 (run / seed index 1) fails in each.
  CHECK_THAT(r.out, Catch::Contains("6 runs done, 0 resumed, 6 failed") &&
                        Catch::Contains("report: " + (out / "report.html").string()));
  CHECK_THAT(r.err, Catch::Contains("failed: transfer locking_every_window -> "
                                    "cleaning_microwave_oven (paper) seed 1:") &&
                        Catch::Contains("failed on purpose"));
  CHECK_THAT(read_file(out / "report.md"),
             Catch::Contains("transfer locking_every_window -> cleaning_microwave_oven (paper) "
                             "run 1 failed"));
  const std::string results = read_file(out / "results.json");
  CHECK_FALSE(results.empty());
  // A rerun redoes only the failed runs (they fail again) and writes the same results.json.
  const auto again = run_lithe(plugins + run_args(spec, out));
  CHECK_THAT(again.out, Catch::Contains("0 runs done, 6 resumed, 6 failed"));
  CHECK(read_file(out / "results.json") == results);
}

TEST_CASE("lithe run: a spec error stops the study before anything runs",
          "[cli][study][transfer]") {
  const fs::path dir = scratch("transfer_error");
  const fs::path spec = dir / "bad.yaml";
  std::ofstream(spec) << "lithe: 1\nname: bad\nstudy: transfer\n"
                         "activities: [locking_every_window, cleaning_microwave_oven]\n"
                         "simulator: {name: symbolic}\nencoder: {name: hashing, dim: 32}\n"
                         "learner: {name: flaky}\ntrain: {episodes: 4}\n"
                         "transfer:\n  targets: [storing_food]\n  variants: {v: {bias: 1.0}}\n";
  const std::string plugins = std::string("--plugin-path ") + LITHE_FIXTURE_DIR + "/flaky_learner ";
  const auto r = run_lithe(plugins + run_args(spec, dir / "out"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains(spec.string() + ":10:13: transfer.targets[0]: 'storing_food' "
                                                    "is not one of the study's activities"));
  CHECK_FALSE(fs::exists(dir / "out"));
  const std::string fixed = read_file(spec);
  std::ofstream(spec, std::ios::trunc)
      << fixed.substr(0, fixed.find("  targets:")) + "  variants: {v: {biass: 1}}\n";
  const auto v = run_lithe(plugins + "validate " + spec.string());
  CHECK(v.exit_code == 2);
  CHECK_THAT(v.err, Catch::Contains(spec.string() + ":10:14: transfer.variants.v: learner "
                                                    "'flaky' refuses these init_from options") &&
                        Catch::Contains("did you mean 'bias'? Valid parameters: bias"));
}

TEST_CASE("a run's result.json counts its episodes' failures per reason code",
          "[cli][study][failure]") {
  const fs::path dir = scratch("failures");
  std::ofstream(dir / "spec.yaml")
      << "lithe: 1\nname: failures\nactivities: [storing_food]\nsimulator: {name: symbolic}\n"
         "encoder: {name: hashing, dim: 32}\nlearner: {name: random, use_mask: false}\n"
         "train: {episodes: 4, runs: 1}\n";
  const auto r =
      run_lithe("run " + (dir / "spec.yaml").string() + " --out " + (dir / "out").string());
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  fs::path result;
  for (const auto& e : fs::recursive_directory_iterator(dir / "out"))
    if (e.path().filename() == "result.json") result = e.path();
  REQUIRE_FALSE(result.empty());
  const auto j = nlohmann::json::parse(read_file(result));
  const auto& m = j.at("episode_metrics");
  INFO(m.dump(2));
  // Random unmasked actions: mostly not executable, each counted under its precondition code.
  double preconditions = 0;
  for (const char* code : {"hand_empty", "fixed_furniture", "not_a_surface", "not_a_container"})
    preconditions += m.value(std::string("failure/") + code, 0.0);
  CHECK(preconditions > 10);
  // Every not-executable step has exactly one precondition code: their sum is invalid_actions.
  double invalid = 0;
  std::ifstream csv(result.parent_path() / "episodes.csv");
  std::string line;
  std::getline(csv, line);
  while (std::getline(csv, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    invalid += std::stod(cells.at(6));
  }
  double all_preconditions = 0;
  for (const auto& [key, value] : m.items())
    if (key != "failure/slipped" && key != "failure/fell" && key != "failure/blocked" &&
        key != "failure/slid_off" && key != "failure/no_free_spot")
      all_preconditions += value.get<double>();
  CHECK(all_preconditions == invalid);
  fs::remove_all(dir);
}
