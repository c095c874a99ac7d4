// What a third-party activity author runs: BDDL folders with every command, activities that
// need categories lithe's table lacks, lithe activity check, specs from another folder.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "run_lithe.h"

using lithe::test::run_lithe;
namespace fs = std::filesystem;

namespace {

// A folder of BDDL activities: a copy of upstream's storing_food (served twice, then) and
// watering_sink, whose watering can is in no table.
struct AuthorFolder {
  fs::path root = fs::temp_directory_path() / ("lithe_activity_cli_" + std::to_string(::getpid()));
  fs::path bddl = root / "activities";
  fs::path categories = root / "categories.yaml";

  AuthorFolder() {
    fs::remove_all(root);
    fs::create_directories(bddl / "storing_food");
    fs::create_directories(bddl / "watering_sink");
    fs::create_directories(root / "specs");
    fs::copy_file(
        fs::path(LITHE_SOURCE_DIR) / "data/behavior100/activities/storing_food/problem0.bddl",
        bddl / "storing_food/problem0.bddl");
    std::ofstream(bddl / "watering_sink/problem0.bddl")
        << "(define (problem watering_sink_0)\n (:domain igibson)\n"
           " (:objects watering_can.n.01_1 - watering_can.n.01 sink.n.01_1 - sink.n.01\n"
           "   countertop.n.01_1 - countertop.n.01 floor.n.01_1 - floor.n.01\n"
           "   agent.n.01_1 - agent.n.01)\n"
           " (:init (inside watering_can.n.01_1 sink.n.01_1) (inroom sink.n.01_1 kitchen)\n"
           "   (inroom countertop.n.01_1 kitchen) (inroom floor.n.01_1 kitchen)\n"
           "   (onfloor agent.n.01_1 floor.n.01_1))\n"
           " (:goal (and (ontop ?watering_can.n.01_1 ?countertop.n.01_1))))\n";
    std::ofstream(categories)
        << "categories:\n"
           "  watering_can.n.01: {size: [0.4, 0.15, 0.3], mass: 0.8, container: true}\n"
           "  sink.n.01: {size: [0.8, 0.6, 0.4], mass: 25, container: true, surface: true}\n";
  }
  ~AuthorFolder() { fs::remove_all(root); }
};

}  // namespace

TEST_CASE("lithe solve and bench take --bddl, and a name served twice is reported", "[cli][bddl]") {
  const AuthorFolder f;
  const std::string bddl = " --bddl " + f.bddl.string();
  const auto twice = run_lithe("solve storing_food --simulator symbolic" + bddl);
  CHECK(twice.exit_code == 0);
  CHECK_THAT(twice.err, Catch::Contains("served by 2 sources") &&
                            Catch::Contains((f.bddl / "storing_food").string()) &&
                            Catch::Contains("--activity-plugin bddl"));
  const auto chosen =
      run_lithe("solve storing_food --simulator symbolic --activity-plugin bddl" + bddl);
  CHECK(chosen.exit_code == 0);
  CHECK(chosen.err.empty());
  CHECK(run_lithe("solve watering_sink").exit_code == 2);  // not without its folder

  const auto bench = run_lithe("bench simulator --activity storing_food --steps 200" + bddl);
  CHECK(bench.exit_code == 0);
  CHECK_THAT(bench.err, Catch::Contains("served by 2 sources"));
}

TEST_CASE("an unknown category stops a command before it runs, a categories file adds it",
          "[cli][categories]") {
  const AuthorFolder f;
  const std::string bddl = " --bddl " + f.bddl.string();
  const auto unknown = run_lithe("solve watering_sink --simulator symbolic" + bddl);
  CHECK(unknown.exit_code == 2);
  CHECK_THAT(unknown.err, Catch::Contains("'watering_can.n.01' (objects watering_can.n.01_1)") &&
                              Catch::Contains("size: [x, y, z] (m), mass (kg)"));
  // The same reason from every command that runs it (the world's, world::unhostable_reason),
  // before any learner is made.
  const auto learner =
      run_lithe("bench learner --workload activity --activity watering_sink" + bddl);
  CHECK(learner.exit_code == 2);
  CHECK_THAT(learner.err, Catch::Contains("error: activity 'watering_sink': category not in the "
                                          "category table") &&
                              Catch::Contains("'watering_can.n.01' (objects watering_can.n.01_1)"));
  const auto bench = run_lithe("bench simulator --activity watering_sink" + bddl);
  CHECK(bench.exit_code == 2);
  CHECK_THAT(bench.err, Catch::EndsWith(learner.err));
  const auto shown = run_lithe("activity show watering_sink" + bddl);
  CHECK(shown.exit_code == 2);  // shown, and flagged
  CHECK_THAT(shown.out, Catch::Contains("watering_can_1"));
  CHECK_THAT(shown.err, Catch::Contains("not in the category table") &&
                            Catch::Contains("not in the taxonomy") &&
                            Catch::Contains("no abilities"));

  const std::string with_file = " --param categories=" + f.categories.string();
  const auto solved =
      run_lithe("solve watering_sink --simulator symbolic --json" + bddl + with_file);
  CHECK(solved.exit_code == 0);
  CHECK_THAT(solved.out, Catch::Contains("\"goal_reached\": true"));
  CHECK_THAT(solved.err, Catch::Contains("'sink.n.01' of " + f.categories.string() +
                                         " overrides the one of lithe's built-in table"));
}

TEST_CASE("lithe activity check runs the activity and simulator suites and plays it",
          "[cli][check]") {
  const auto breakfast =
      run_lithe("activity check setting_the_breakfast_table --simulator symbolic");
  INFO(breakfast.out << breakfast.err);
  CHECK(breakfast.exit_code == 0);
  CHECK_THAT(breakfast.out, Catch::Contains("as plugin 'breakfast' gives it") &&
                                Catch::Contains("in simulator 'symbolic' (") &&
                                Catch::Contains(" s): simulator:") &&
                                Catch::Contains("placement") && Catch::Contains("solvable") &&
                                Catch::EndsWith("'setting_the_breakfast_table': OK\n"));
  const AuthorFolder f;
  const auto unknown =
      run_lithe("activity check watering_sink --simulator symbolic --bddl " + f.bddl.string());
  CHECK(unknown.exit_code == 1);
  CHECK_THAT(unknown.out,
             Catch::Contains("neither in lithe's category table") && Catch::EndsWith("FAILED\n"));
  CHECK(run_lithe("activity check watering_sink --simulator symbolic --bddl " + f.bddl.string() +
                  " --param categories=" + f.categories.string())
            .exit_code == 0);
}

TEST_CASE("a spec's relative paths are the spec folder's, and validate checks them",
          "[cli][spec]") {
  const AuthorFolder f;
  const std::string spec =
      "lithe: 1\nname: watering\n"
      "activities: [{name: bddl, folders: [../activities], activity: watering_sink}]\n"
      "simulator: {name: symbolic, categories: ../categories.yaml}\n"
      "encoder: {name: hashing}\nlearner: {name: random}\ntrain: {episodes: 2}\n";
  std::ofstream(f.root / "specs/good.yaml") << spec;
  const std::string elsewhere = "cd " + fs::temp_directory_path().string() + " &&";
  const auto good = run_lithe("validate " + (f.root / "specs/good.yaml").string(), elsewhere);
  INFO(good.err);
  CHECK(good.exit_code == 0);
  std::string missing_file = spec;
  missing_file.replace(missing_file.find("../categories.yaml"), 18, "nothere.yaml");
  std::ofstream(f.root / "specs/missing.yaml") << missing_file;
  const auto missing = run_lithe("validate " + (f.root / "specs/missing.yaml").string(), elsewhere);
  CHECK(missing.exit_code == 2);
  CHECK_THAT(missing.err, Catch::Contains("simulator.categories: no such file") &&
                              Catch::Contains("relative to the spec's folder"));
  std::string no_file = spec;
  no_file.replace(no_file.find(", categories: ../categories.yaml"), 32, "");
  std::ofstream(f.root / "specs/unknown.yaml") << no_file;
  const auto unknown = run_lithe("validate " + (f.root / "specs/unknown.yaml").string(), elsewhere);
  CHECK(unknown.exit_code == 2);
  CHECK_THAT(unknown.err, Catch::Contains("'watering_can.n.01'"));
}

TEST_CASE("global options come after the subcommand too, and lithe plugins shows bounds", "[cli]") {
  // An empty folder of its own: the temporary folder holds other tests' files while they run.
  const AuthorFolder f;
  const auto after = run_lithe("plugins --plugin-path " + f.bddl.string());
  INFO(after.err);
  CHECK(after.exit_code == 0);
  CHECK_THAT(after.out, Catch::Contains("max_steps              int            = 64  in [1, inf]"));
  const auto show =
      run_lithe("activity show --plugin-path " + f.bddl.string() + " setting_the_breakfast_table");
  CHECK(show.exit_code == 0);
  const auto message = run_lithe("solve storing_food --param bogus=1");
  CHECK_THAT(message.err, Catch::Contains("'simbody'. Valid parameters:"));
}

TEST_CASE("lithe activity check is bounded by --budget, and validate takes one file",
          "[cli][check]") {
  // Ten states cannot show storing_food solvable: exit 3, what passed, each check timed.
  const auto short_budget =
      run_lithe("activity check storing_food --simulator symbolic --budget 10");
  INFO(short_budget.out << short_budget.err);
  CHECK(short_budget.exit_code == 3);
  CHECK_THAT(short_budget.out,
             Catch::Contains("not shown solvable within the budget of 10 states") &&
                 Catch::Contains("(passed: as plugin 'bddl' gives it, completed, in simulator "
                                 "'symbolic', placement)") &&
                 Catch::Contains("\nplacement (0.") && Catch::Contains(" s): reset of"));
  CHECK(
      run_lithe("activity check storing_food --simulator symbolic --budget 0.000001s").exit_code ==
      3);
  CHECK(run_lithe("activity check storing_food --simulator symbolic --budget 30s").exit_code == 0);
  const auto bad = run_lithe("activity check storing_food --budget soon");
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Catch::Contains("expected seconds (5s) or a number of states"));

  const AuthorFolder f;
  // Any FILE.bddl, named after the file; a categories.yaml beside it is used.
  fs::copy_file(f.bddl / "watering_sink/problem0.bddl", f.root / "my_sink.bddl");
  REQUIRE(f.categories == f.root / "categories.yaml");  // beside the file already
  const auto file = run_lithe("activity validate " + (f.root / "my_sink.bddl").string() +
                              " --simulator symbolic");
  INFO(file.out << file.err);
  CHECK(file.exit_code == 0);
  CHECK_THAT(file.out, Catch::EndsWith("activity 'my_sink': OK\n"));
  const auto in_folder =
      run_lithe("activity validate " + (f.bddl / "storing_food/problem0.bddl").string() +
                " --simulator symbolic --budget 10");
  CHECK(in_folder.exit_code == 3);
  CHECK_THAT(in_folder.out, Catch::Contains("activity 'storing_food': not shown solvable"));
  std::ofstream(f.root / "broken.bddl")
      << "(define (problem broken_0)\n (:domain igibson)\n (:objects";
  const auto broken = run_lithe("activity validate " + (f.root / "broken.bddl").string());
  CHECK(broken.exit_code == 2);
  CHECK_THAT(broken.err, Catch::Contains((f.root / "broken.bddl").string() + ":"));
  CHECK(run_lithe("activity validate " + (f.root / "none.bddl").string()).exit_code == 2);
}

TEST_CASE("lithe activities --check-semantics shows where forpairs readings differ",
          "[cli][semantics]") {
  const auto r = run_lithe("activities --check-semantics");
  INFO(r.out << r.err);
  CHECK(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("assembling_gift_baskets: goal conjunct") &&
                        Catch::Contains("(forpairs") &&
                        Catch::Contains("upstream: satisfied; matching: not satisfied") &&
                        Catch::EndsWith(" activities\n"));
  CHECK_THAT(r.out, !Catch::Contains("storing_food:"));
}

TEST_CASE("lithe bench learner trains any learner, with the encoder's parameters", "[cli][bench]") {
  const std::string activity =
      "bench learner --workload activity --activity storing_food --simulator symbolic "
      "--encoder hashing --steps 300";
  const auto r = run_lithe(
      activity + " --learner random --learner-param use_mask=true --encoder-param dim=16");
  REQUIRE(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["learner"] == "random");
  CHECK(j["episodes"].get<int>() > 0);
  CHECK(j["steps"].get<double>() >= 300);  // random ends the episode it is in
  CHECK(j["steps_per_cpu_s"].get<double>() > 0);
  CHECK_FALSE(j.contains("update_gflops"));  // ppo's own timings only
  // Parameters are read against the plugins' specifications.
  const auto enc = run_lithe(activity + " --learner random --encoder-param dims=16");
  CHECK(enc.exit_code == 2);
  CHECK_THAT(enc.err, Catch::Contains("did you mean 'dim'?"));
  const auto lrn = run_lithe(activity + " --learner random --learner-param use_masc=true");
  CHECK(lrn.exit_code == 2);
  CHECK_THAT(lrn.err, Catch::Contains("did you mean 'use_mask'?"));
  const auto unknown = run_lithe(activity + " --learner qtable");
  CHECK(unknown.exit_code == 2);
  CHECK_THAT(unknown.err, Catch::Contains("unknown learner 'qtable'") &&
                              Catch::Contains("--plugin-path FOLDER"));
  CHECK(run_lithe("bench learner --encoder-param dim=16 --steps 10").exit_code == 2);
}
