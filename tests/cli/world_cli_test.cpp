// lithe solve and lithe bench simulator, run as a user runs them.
#include <catch2/catch.hpp>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

namespace {

// The command's standard output; `status` gets its exit status.
std::string capture(const std::string& args, int& status) {
  const std::string command = std::string(LITHE_BINARY_DIR) + "/bin/lithe " + args;
  std::string out;
  if (FILE* pipe = popen(command.c_str(), "r")) {
    char chunk[4096];
    while (size_t got = fread(chunk, 1, sizeof chunk, pipe)) out.append(chunk, got);
    status = pclose(pipe);
  } else {
    status = -1;
  }
  return out;
}

}  // namespace

TEST_CASE("lithe solve plans and executes the paper's activities", "[cli][solve]") {
  for (const char* name : {"putting_away_Halloween_decorations", "locking_every_window"}) {
    // Truncation far beyond 64 steps, so that the step bound below is checked, not enforced.
    int status = 0;
    const auto j = nlohmann::json::parse(
        capture(std::string("solve ") + name + " --seed 2 --json --param max_steps=1000", status));
    INFO(j.dump(2));
    CHECK(status == 0);
    CHECK(j["plan_found"] == true);
    CHECK(j["plan_optimal"] == true);
    CHECK(j["goal_reached"] == true);
    CHECK(j["steps"].get<int>() <= 64);
    CHECK(j["plan_length"].get<size_t>() == j["plan"].size());
  }
  int status = 0;
  const std::string text = capture("solve locking_every_window", status);
  CHECK(status == 0);
  CHECK_THAT(text, Catch::Contains("plan: 4 actions (shortest") &&
                       Catch::Contains("CLOSE(window_1)") && Catch::Contains("goal reached: yes"));
  const std::string none = capture("solve cleaning_up_after_a_meal 2>&1", status);
  CHECK(status != 0);
  CHECK_THAT(none, Catch::Contains("unsupported") && Catch::Contains("cleaning tool"));
  capture("solve no_such_activity 2>/dev/null", status);
  CHECK(WEXITSTATUS(status) == 2);
}

TEST_CASE("lithe bench simulator prints steps per second as JSON", "[cli][bench]") {
  int status = 0;
  const auto j = nlohmann::json::parse(capture(
      "bench simulator --simulator symbolic --activity storing_food --steps 20000 --text", status));
  CHECK(status == 0);
  CHECK(j["steps"] == 20000);
  CHECK(j["text"] == true);
  CHECK(j["steps_per_second"].get<double>() > 0);
  CHECK(j["executable_fraction"].get<double>() > 0.2);
  CHECK(j["executable_fraction"].get<double>() < 0.9);
}

TEST_CASE("lithe bench simulator --plan replays plans and times placements", "[cli][bench]") {
  int status = 0;
  const auto j = nlohmann::json::parse(capture(
      "bench simulator --simulator simbody --activity storing_food --steps 60 --plan", status));
  CHECK(status == 0);
  CHECK(j["actions"] == "plan");
  CHECK(j["executable_fraction"].get<double>() == 1.0);
  CHECK(j["place_latency_ms"]["count"].get<int>() >= 20);
  CHECK(j["place_latency_ms"]["p50"].get<double>() > 0);
  CHECK(j["plan_lengths"].size() == 8);
}

TEST_CASE("lithe scene render draws the floor plan and the furniture", "[cli][scene]") {
  const std::string svg = std::string(LITHE_BINARY_DIR) + "/scene_test.svg";
  int status = 0;
  capture("scene render storing_food --seed 3 --after-plan --out " + svg, status);
  CHECK(status == 0);
  std::string text;
  if (FILE* f = std::fopen(svg.c_str(), "r")) {
    char chunk[4096];
    while (size_t got = fread(chunk, 1, sizeof chunk, f)) text.append(chunk, got);
    std::fclose(f);
  }
  // The room, the pieces, and the foods inside the cabinet after the plan, as the state says.
  CHECK_THAT(text, Catch::StartsWith("<svg") && Catch::Contains(">kitchen<") &&
                       Catch::Contains(">cabinet_1, open<") &&
                       Catch::Contains("oatmeal_1: inside") && Catch::Contains(">robot<"));
  const std::string none =
      capture("scene render storing_food --simulator symbolic --out " + svg + " 2>&1", status);
  CHECK(WEXITSTATUS(status) == 2);
  CHECK_THAT(none, Catch::Contains("no scene geometry"));
}
