// Hostile input through the real binary: huge names and numbers, negative counts, seeds at the
// edge, deep nesting, duplicate keys, names that are paths, non-finite floats, and where
// errors point. Each must be a clear error with exit code 2, never a crash, hang or silent
// misreading.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "run_lithe.h"

using lithe::test::run_lithe;
namespace fs = std::filesystem;

namespace {

const char* kRest =
    "activities: [locking_every_window]\nsimulator: {name: symbolic}\nencoder: {name: hashing}\n"
    "learner: {name: random}\n";

// A spec file with `head` (lithe:, name:, seed: ...) and `train` lines.
std::string spec_file(const std::string& tag, const std::string& head,
                      const std::string& train = "train: {episodes: 2}\n") {
  const fs::path dir = fs::temp_directory_path() / "lithe_input_cli_test";
  fs::create_directories(dir);
  const fs::path p = dir / (tag + ".yaml");
  std::ofstream(p) << head << kRest << train;
  return p.string();
}

}  // namespace

TEST_CASE("huge names and numbers are refused with the limit, not a crash", "[cli][input]") {
  const std::string digits(100000, '7');
  const std::string letters(30000, 'a');
  const auto in_spec =
      run_lithe("validate " + spec_file("long_int", "lithe: 1\nname: a\nseed: " + digits + "\n"));
  CHECK(in_spec.exit_code == 2);
  CHECK_THAT(in_spec.err, Catch::Contains("seed") && Catch::Contains("at most 64 characters"));
  const auto long_name =
      run_lithe("validate " + spec_file("long_name", "lithe: 1\nname: " + letters + "\n"));
  CHECK(long_name.exit_code == 2);
  CHECK_THAT(long_name.err, Catch::Contains("at most 200 characters"));
  const std::string spec = spec_file("ok", "lithe: 1\nname: a\n");
  const auto set_int = run_lithe("validate " + spec + " --set seed=" + digits);
  CHECK(set_int.exit_code == 2);
  CHECK_THAT(set_int.err, Catch::Contains("at most 64 characters"));
  const auto set_float =
      run_lithe("validate " + spec + " --set simulator.reward_scale=1." + digits);
  CHECK(set_float.exit_code == 2);
  CHECK_THAT(set_float.err, Catch::Contains("at most 64 characters"));
  const auto set_key = run_lithe("validate " + spec + " --set " + letters + "=1");
  CHECK(set_key.exit_code == 2);
  CHECK_THAT(set_key.err, Catch::Contains("at most 200 characters"));
  const auto param =
      run_lithe("solve locking_every_window --simulator symbolic --param max_steps=" + digits);
  CHECK(param.exit_code == 2);
  CHECK_THAT(param.err, Catch::Contains("at most 64 characters"));
  const auto activity = run_lithe("validate " + spec + " --set activities=[" + letters + "]");
  CHECK(activity.exit_code == 2);
  CHECK_THAT(activity.err, Catch::Contains("at most 200 characters"));
}

TEST_CASE("negative counts and seeds are refused, not wrapped", "[cli][input]") {
  const auto steps =
      run_lithe("bench simulator --simulator symbolic --activity locking_every_window --steps -5",
                "timeout 60");
  CHECK(steps.exit_code == 2);
  CHECK_THAT(steps.err, Catch::Contains("--steps"));
  const auto seed = run_lithe("solve locking_every_window --simulator symbolic --seed -1");
  CHECK(seed.exit_code == 2);
  CHECK_THAT(seed.err, Catch::Contains("--seed"));
  for (const char* bench :
       {"bench learner", "bench encoder", "bench simulator --activity storing_food"}) {
    const auto r = run_lithe(std::string(bench) + " --seed -1", "timeout 60");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("--seed: expected a whole number, got '-1'"));
  }
  const auto budget = run_lithe("bench learner --steps 0");
  CHECK(budget.exit_code == 2);
  CHECK_THAT(budget.err, Catch::Contains("--steps: expected a whole number of at least 1"));
  const auto cap = run_lithe("activities --option-cap 0");
  CHECK(cap.exit_code == 2);
  CHECK_THAT(cap.err,
             Catch::Contains("--option-cap: expected a whole number of at least 1, got '0'"));
}

TEST_CASE("validate and run accept the same seeds", "[cli][input]") {
  // Run 1 would get seed 2^63, which no int64 holds.
  const std::string spec = spec_file("max_seed", "lithe: 1\nname: a\nseed: 9223372036854775807\n",
                                     "train: {episodes: 2, runs: 2}\n");
  const auto v = run_lithe("validate " + spec);
  CHECK(v.exit_code == 2);
  CHECK_THAT(v.err, Catch::Contains(spec + ":3:7: seed:") && Catch::Contains("runs"));
  CHECK(run_lithe("validate " + spec + " --set train.runs=1").exit_code == 0);
}

TEST_CASE("deep nesting says what the limit is", "[cli][input]") {
  const std::string deep = std::string(3000, '[') + std::string(3000, ']');
  const auto r =
      run_lithe("validate " + spec_file("deep", "lithe: 1\nname: a\ntaxonomy: " + deep + "\n"));
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains("nested") && Catch::Contains("levels"));
}

TEST_CASE("duplicate keys are an error naming both lines", "[cli][input]") {
  const std::string spec = spec_file("dup", "lithe: 1\nname: a\nseed: 1\nseed: 2\n");
  const auto r = run_lithe("validate " + spec);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains(spec + ":4:1: seed: duplicate key (first on line 3)"));
  const auto nested = run_lithe("validate " + spec_file("dup2", "lithe: 1\nname: a\n",
                                                        "train: {episodes: 2, episodes: 3}\n"));
  CHECK(nested.exit_code == 2);
  CHECK_THAT(nested.err, Catch::Contains("train.episodes: duplicate key"));
}

TEST_CASE("YAML that would not end is refused at once, naming the line", "[cli][input]") {
  // Ten levels of ten aliases ("billion laughs"), under a key nothing reads: 10^10 values.
  std::string laughs = "unread:\n  a0: &a0 lol\n";
  for (int i = 1; i <= 10; ++i) {
    laughs += "  a" + std::to_string(i) + ": &a" + std::to_string(i) + " [";
    for (int j = 0; j < 10; ++j) laughs += (j ? ", *a" : "*a") + std::to_string(i - 1);
    laughs += "]\n";
  }
  const std::string spec = spec_file("laughs", "lithe: 1\nname: a\n" + laughs);
  const auto r = run_lithe("validate " + spec, "timeout 60");
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains(spec + ":10:") && Catch::Contains("alias *a5") &&
                        Catch::Contains("1000000 values"));
  // An endless file: read up to the limit, then refused.
  const auto zero = run_lithe("validate /dev/zero", "timeout 60");
  CHECK(zero.exit_code == 2);
  CHECK_THAT(zero.err, Catch::Contains("/dev/zero: larger than 4194304 bytes"));
}

TEST_CASE("a second YAML document in a spec is refused", "[cli][input]") {
  const std::string spec = spec_file("two_docs", "lithe: 1\nname: a\n",
                                     "train: {episodes: 2}\n"
                                     "---\nseed: 3\n");
  const auto r = run_lithe("validate " + spec);
  CHECK(r.exit_code == 2);
  CHECK_THAT(r.err, Catch::Contains(spec + ":8:") && Catch::Contains("a second YAML document"));
  const auto set = run_lithe("validate " + spec_file("one_doc", "lithe: 1\nname: a\n") +
                             " --set 'seed=1\n---\n2'");
  CHECK(set.exit_code == 2);
  CHECK_THAT(set.err, Catch::Contains("--set seed=1") && Catch::Contains("a second YAML document"));
}

TEST_CASE("a plan of more runs than max_runs is refused with the count", "[cli][input]") {
  const std::string spec =
      spec_file("runs", "lithe: 1\nname: a\n", "train: {episodes: 2, runs: 9223372036854775807}\n");
  for (const char* command : {"validate ", "run "}) {
    INFO(command);
    // Before the limit, run filled memory until std::bad_alloc.
    const auto r = run_lithe(command + spec, "timeout 60");
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains(spec + ":7:") &&
                          Catch::Contains("the study plans 9223372036854775807 runs") &&
                          Catch::Contains("more than max_runs (100000)"));
  }
  const auto ok = run_lithe("validate " + spec + " --set train.runs=3");
  CHECK(ok.exit_code == 0);
  CHECK_THAT(ok.out, Catch::Contains("runs: 3 in all (the limit max_runs is 100000)"));
}

TEST_CASE("a study name is one folder name", "[cli][input]") {
  for (const char* name : {"\".\"", "\"..\"", "a/b"}) {
    INFO(name);
    const auto r =
        run_lithe("validate " + spec_file("dots", std::string("lithe: 1\nname: ") + name + "\n"));
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("name:"));
  }
}

TEST_CASE("non-finite floats are refused", "[cli][input]") {
  const std::string spec = spec_file("inf", "lithe: 1\nname: a\n");
  for (const char* v : {".inf", "-.inf", ".nan"}) {
    INFO(v);
    const auto r = run_lithe("validate " + spec + " --set simulator.reward_scale=" + v);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.err, Catch::Contains("finite"));
  }
}

TEST_CASE("errors from --set and --param cite the argument", "[cli][input]") {
  const std::string spec = spec_file("set", "lithe: 1\nname: a\n");
  const auto value = run_lithe("validate " + spec + " --set seed=abc");
  CHECK(value.exit_code == 2);
  CHECK_THAT(value.err, Catch::Contains("error: --set seed=abc: seed: expected an int"));
  const auto key = run_lithe("validate " + spec + " --set train.epsiodes=3");
  CHECK(key.exit_code == 2);
  CHECK_THAT(key.err,
             Catch::Contains("error: --set train.epsiodes=3: train.epsiodes: unknown key"));
  const auto param =
      run_lithe("solve locking_every_window --simulator symbolic --param max_steps=x");
  CHECK(param.exit_code == 2);
  CHECK_THAT(param.err, Catch::Contains("error: --param max_steps=x: max_steps: expected an int"));
}

TEST_CASE("a missing or malformed BDDL folder in a spec is an input error (exit 2)",
          "[cli][input]") {
  const fs::path bad = fs::temp_directory_path() / "lithe_input_cli_test" / "bad_bddl";
  fs::create_directories(bad / "broken");
  std::ofstream(bad / "broken" / "problem0.bddl") << "(define (problem\n";
  for (const std::string& folder : {std::string("/no/such/folder"), bad.string()}) {
    INFO(folder);
    const std::string spec = (bad.parent_path() / "bddl.yaml").string();
    std::ofstream(spec) << "lithe: 1\nname: a\nactivity: {name: bddl, activity: broken, folders: ["
                        << folder << "]}\nencoder: {name: hashing}\nlearner: {name: random}\n"
                        << "simulator: {name: symbolic}\ntrain: {episodes: 2}\n";
    const auto r = run_lithe("validate " + spec);
    CHECK(r.exit_code == 2);
    // A missing folder is refused at its own key, a malformed one at the activity.
    CHECK_THAT(r.err, Catch::Contains(spec + ":3:") && Catch::Contains(": activity"));
    CHECK(run_lithe("run " + spec + " --out " + (bad.parent_path() / "out").string()).exit_code ==
          2);
  }
}
