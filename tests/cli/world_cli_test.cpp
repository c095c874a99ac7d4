// lithe solve and lithe bench simulator, run as a user runs them.
#include <catch2/catch.hpp>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../support/run_lithe.h"

using lithe::test::run_lithe;

TEST_CASE("lithe solve plans and executes the paper's activities", "[cli][solve]") {
  for (const char* name : {"putting_away_Halloween_decorations", "locking_every_window"}) {
    // Truncation far beyond 64 steps, so that the step bound below is checked, not enforced.
    const auto r =
        run_lithe(std::string("solve ") + name + " --seed 2 --json --param max_steps=1000");
    const auto j = nlohmann::json::parse(r.out);
    INFO(j.dump(2));
    CHECK(r.exit_code == 0);
    CHECK(j["plan_found"] == true);
    CHECK(j["plan_optimal"] == true);
    CHECK(j["goal_reached"] == true);
    CHECK(j["result"] == "solved");
    CHECK(j["steps"].get<int>() <= 64);
    CHECK(j["plan_length"].get<size_t>() == j["plan"].size());
  }
  const auto text = run_lithe("solve locking_every_window");
  CHECK(text.exit_code == 0);
  CHECK_THAT(text.out, Catch::Contains("plan: 4 actions (shortest") &&
                           Catch::Contains("CLOSE(window_1)") &&
                           Catch::Contains("goal reached: yes"));
  const auto none = run_lithe("solve cleaning_up_after_a_meal");
  CHECK(none.exit_code != 0);
  CHECK_THAT(none.out, Catch::Contains("no plan: unsolvable in the world model: ") &&
                           Catch::Contains("cleaning tool") &&
                           Catch::Contains("result: unsolvable"));
  // A table lacking the activity's categories: unsupported, every missing one named, no crash.
  const std::string table = std::string(LITHE_BINARY_DIR) + "/tests/agent_and_floor.yaml";
  std::ofstream(table) << "categories:\n"
                          "  agent.n.01: {size: [0.6, 0.6, 1.6], mass: 60, agent: true}\n"
                          "  floor.n.01: {size: [5, 5, 0], mass: 0, floor: true, shape: floor}\n";
  const auto bare = run_lithe("solve storing_food --json --param categories=" + table);
  CHECK(bare.exit_code == 1);
  const auto b = nlohmann::json::parse(bare.out);
  CHECK(b["result"] == "unsupported");
  CHECK_THAT(b["reason"].get<std::string>(),
             Catch::StartsWith("unsupported: categories not in the category table") &&
                 Catch::Contains("cabinet.n.01") && Catch::Contains("oatmeal.n.01"));
  CHECK(run_lithe("solve no_such_activity").exit_code == 2);
}

TEST_CASE("lithe solve plans with the --param values the simulator gets", "[cli][solve]") {
  // Nothing in storing_food weighs under 100 g, so nothing can be grasped and no plan exists.
  const auto light = run_lithe("solve storing_food --json --param grasp_max_mass=0.1");
  const auto j = nlohmann::json::parse(light.out);
  CHECK(j["plan_found"] == false);
  CHECK_THAT(j["reason"].get<std::string>(), Catch::Contains("cannot be grasped"));
  const auto bad = run_lithe("solve storing_food --param grasp_max_mas=1");
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Catch::Contains("did you mean 'grasp_max_mass'?"));
}

TEST_CASE("lithe bench simulator prints steps per second as JSON", "[cli][bench]") {
  const auto r = run_lithe(
      "bench simulator --simulator symbolic --activity storing_food --steps 20000 --text");
  CHECK(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["steps"] == 20000);
  CHECK(j["text"] == true);
  CHECK(j["steps_per_second"].get<double>() > 0);
  CHECK(j["executable_fraction"].get<double>() > 0.2);
  CHECK(j["executable_fraction"].get<double>() < 0.9);
}

TEST_CASE("lithe bench simulator --plan replays plans and times placements", "[cli][bench]") {
  const auto r =
      run_lithe("bench simulator --simulator simbody --activity storing_food --steps 60 --plan");
  CHECK(r.exit_code == 0);
  const auto j = nlohmann::json::parse(r.out);
  CHECK(j["actions"] == "plan");
  CHECK(j["executable_fraction"].get<double>() == 1.0);
  CHECK(j["place_latency_ms"]["count"].get<int>() >= 20);
  CHECK(j["place_latency_ms"]["p50"].get<double>() > 0);
  CHECK(j["plan_lengths"].size() == 8);
}

TEST_CASE("lithe scene render draws the floor plan and the furniture", "[cli][scene]") {
  const std::string svg = std::string(LITHE_BINARY_DIR) + "/scene_test.svg";
  CHECK(run_lithe("scene render storing_food --seed 3 --after-plan --out " + svg).exit_code == 0);
  const std::string text = lithe::test::read_file(svg);
  // The room, the pieces, and the foods inside the cabinet after the plan, as the state says.
  CHECK_THAT(text, Catch::StartsWith("<svg") && Catch::Contains(">kitchen<") &&
                       Catch::Contains(">cabinet_1, open<") &&
                       Catch::Contains("oatmeal_1: inside") && Catch::Contains(">robot<"));
  const auto none = run_lithe("scene render storing_food --simulator symbolic --out " + svg);
  CHECK(none.exit_code == 2);
  CHECK_THAT(none.out + none.err, Catch::Contains("no scene geometry"));
}
