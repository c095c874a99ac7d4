// lithe solve and lithe bench simulator, run as a user runs them.
#include <sys/mount.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "run_lithe.h"

using lithe::test::run_lithe;
namespace fs = std::filesystem;

TEST_CASE("lithe solve plans and executes the paper's activities", "[cli][solve]") {
  for (const char* name : {"putting_away_Halloween_decorations", "locking_every_window"}) {
    // Truncation far beyond 64 steps, so that the step bound below is checked, not enforced.
    const auto r = run_lithe(std::string("solve ") + name +
                             " --simulator symbolic --seed 2 --json --param max_steps=1000");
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
  // An activity with a category the table lacks: unsupported, the category named, no crash.
  const fs::path folder = fs::path(LITHE_BINARY_DIR) / "tests" / "unhostable_bddl";
  fs::create_directories(folder / "storing_food");
  {
    std::ifstream in(fs::path(LITHE_SOURCE_DIR) /
                     "data/behavior100/activities/storing_food/problem0.bddl");
    std::string bddl((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (size_t at; (at = bddl.find("oatmeal.n.01")) != std::string::npos;)
      bddl.replace(at, 12, "moon_rock.n.01");
    std::ofstream(folder / "storing_food" / "problem0.bddl") << bddl;
  }
  const auto bare =
      run_lithe("solve storing_food --simulator symbolic --json --bddl " + folder.string());
  CHECK(bare.exit_code == 2);
  const auto b = nlohmann::json::parse(bare.out);
  CHECK(b["result"] == "unsupported");
  CHECK_THAT(b["reason"].get<std::string>(),
             Catch::StartsWith("unsupported: ") && Catch::Contains("moon_rock.n.01"));
  CHECK(run_lithe("solve no_such_activity").exit_code == 2);
}

TEST_CASE("lithe solve plans with the --param values the simulator gets", "[cli][solve]") {
  // Nothing in storing_food weighs under 100 g, so nothing can be grasped and no plan exists.
  const auto light =
      run_lithe("solve storing_food --simulator symbolic --json --param grasp_max_mass=0.1");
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

TEST_CASE("lithe scene render checks that its picture was written", "[cli][scene]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "lithe_scene_write_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string render = "scene render locking_every_window --out ";
  const auto missing = run_lithe(render + (dir / "no/such/folder/x.svg").string());
  CHECK(missing.exit_code == 1);
  CHECK_THAT(missing.err,
             Catch::Contains("cannot write " + (dir / "no/such/folder/x.svg").string()) &&
                 Catch::Contains("No such file or directory"));
  CHECK_THAT(missing.out, !Catch::Contains("wrote"));
  for (const char* ext : {"svg", "png"}) {
    // /dev/full is a device: written in place (never replaced), and every write fails.
    fs::create_symlink("/dev/full", dir / (std::string("full.") + ext));
    const auto r = run_lithe(render + (dir / (std::string("full.") + ext)).string());
    CHECK(r.exit_code == 1);
    CHECK_THAT(r.err, Catch::Contains("No space left on device"));
    CHECK_THAT(r.out, !Catch::Contains("wrote"));
  }
  CHECK(fs::is_character_file("/dev/full"));
  const auto good = run_lithe(render + (dir / "ok.png").string());
  CHECK(good.exit_code == 0);
  CHECK(lithe::test::read_file(dir / "ok.png").substr(1, 3) == "PNG");
  fs::remove_all(dir);
}

TEST_CASE("lithe scene render says what went wrong with PNG conversion", "[cli][scene]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "lithe_scene_png_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "bin");
  // An rsvg-convert that is installed but fails: its own message, not "install it".
  std::ofstream(dir / "bin/rsvg-convert") << "#!/bin/sh\necho 'bad svg on purpose' >&2\nexit 3\n";
  fs::permissions(dir / "bin/rsvg-convert", fs::perms::owner_all);
  const std::string render = "scene render locking_every_window --out " + (dir / "x.png").string();
  const auto failing = run_lithe(render, "PATH=" + (dir / "bin").string() + ":$PATH");
  CHECK(failing.exit_code == 1);
  CHECK_THAT(failing.err, Catch::Contains("rsvg-convert failed") &&
                              Catch::Contains("exit code 3: bad svg on purpose") &&
                              !Catch::Contains("install"));
  // None on the PATH at all: then installing it is the advice.
  const auto missing = run_lithe(render, "PATH=" + (dir / "empty").string());
  CHECK(missing.exit_code == 1);
  CHECK_THAT(missing.err, Catch::Contains("needs rsvg-convert, which is not installed"));
  CHECK_FALSE(fs::exists(dir / "x.png"));
  fs::remove_all(dir);
}

TEST_CASE("lithe scene render into a read-only folder fails naming the file", "[cli][scene]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / "lithe_scene_ro_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // Root ignores permission bits, so as root the folder is a read-only tmpfs instead.
  const bool mounted =
      ::geteuid() == 0 && ::mount("tmpfs", dir.c_str(), "tmpfs", MS_RDONLY, "size=16k") == 0;
  if (!mounted) fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
  if (::geteuid() == 0 && !mounted) {
    WARN("root without mount permission: no read-only folder to test; skipped");
    return;
  }
  const auto r = run_lithe("scene render locking_every_window --out " + (dir / "x.svg").string());
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("cannot write " + (dir / "x.svg").string()) &&
                        (Catch::Contains("Read-only file system") ||
                         Catch::Contains("Permission denied")));
  CHECK_THAT(r.out, !Catch::Contains("wrote"));
  if (mounted) ::umount(dir.c_str());
  fs::permissions(dir, fs::perms::owner_all);
  fs::remove_all(dir);
}

TEST_CASE("lithe solve plans for the reward and lists every failed step with its reason",
          "[cli][solve][failure]") {
  // The shortest plan to this goal goes through a grounding reward_option first does not count;
  // the plan for the reward earns the full 200 less what the start already satisfied.
  const auto r = run_lithe(
      "solve cleaning_kitchen_cupboard --simulator symbolic --json --param grasp_success=1 "
      "--param place_success=1");
  const auto j = nlohmann::json::parse(r.out);
  INFO(j.dump(2));
  CHECK(j["goal_reached"] == true);
  CHECK(j["full_reward"] == true);
  CHECK(j["reward"].get<double>() > 0);
  CHECK(j["failed_steps"].empty());
  // Grasps that slip half the time: each failure named, counted, and repaired.
  const auto slips = run_lithe(
      "solve storing_food --simulator symbolic --json --seed 1 --param grasp_success=0.5 "
      "--param place_success=1 --param max_steps=200");
  const auto s = nlohmann::json::parse(slips.out);
  INFO(s.dump(2));
  REQUIRE(s["failed_steps"].size() > 0);
  for (const auto& f : s["failed_steps"]) {
    CHECK(f["reason"] == "slipped");
    CHECK_THAT(f["feedback"].get<std::string>(), Catch::Contains("but it slipped"));
  }
  CHECK(s["failure_counts"]["slipped"] == s["failed_steps"].size());
  CHECK(s["failures"] == s["failed_steps"].size());
  const auto text = run_lithe(
      "solve storing_food --simulator symbolic --seed 1 --param grasp_success=0.5 --param "
      "place_success=1 --param max_steps=200");
  CHECK_THAT(text.out, Catch::Contains(" failed (slipped): tried to grasp "));
}

TEST_CASE("one default simulator: simbody, for solve and as lithe plugins marks it",
          "[cli][solve]") {
  CHECK_THAT(run_lithe("solve locking_every_window").out, Catch::Contains("simulator: simbody"));
  CHECK_THAT(run_lithe("plugins").out, Catch::Contains("simbody 1.2.0  Physical household world "
                                                       "(Simbody)  (default)"));
  CHECK_THAT(run_lithe("solve --help").out + run_lithe("scene render --help").out,
             Catch::Contains("--simulator TEXT=simbody"));
}

namespace {
struct LabelBox {
  std::string text;
  double x0, y0, x1, y1;
};

// The floor plan's labels (class "plan-label") of an SVG, with the boxes lithe gives them:
// centred, 0.62 em a glyph, from 0.8 em above the baseline to 0.25 em below it.
std::vector<LabelBox> plan_labels(const std::string& svg) {
  std::vector<LabelBox> out;
  auto attr = [](const std::string& tag, const std::string& name) {
    const size_t at = tag.find(" " + name + "=\"") + name.size() + 3;
    return std::stod(tag.substr(at, tag.find('"', at) - at));
  };
  for (size_t at = 0; (at = svg.find("<text ", at)) != std::string::npos; ++at) {
    const size_t close = svg.find('>', at), end = svg.find("</text>", at);
    const std::string tag = svg.substr(at, close - at);
    if (tag.find("class=\"plan-label\"") == std::string::npos) continue;
    const std::string text = svg.substr(close + 1, end - close - 1);
    const double x = attr(tag, "x"), y = attr(tag, "y"), size = attr(tag, "font-size");
    const double w = 0.62 * size * static_cast<double>(text.size());
    out.push_back({text, x - w / 2, y - 0.8 * size, x + w / 2, y + 0.25 * size});
  }
  return out;
}
}  // namespace

TEST_CASE("lithe scene render places the floor plan's labels so that none overlap",
          "[cli][scene]") {
  const fs::path dir = fs::temp_directory_path() / ("lithe_labels_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  // cleaning_kitchen_cupboard put bowl_2 over cabinet_2 and bowl_1 over countertop_1.
  for (const char* name :
       {"cleaning_kitchen_cupboard", "storing_food", "collect_misplaced_items"}) {
    const fs::path svg = dir / (std::string(name) + ".svg");
    REQUIRE(run_lithe(std::string("scene render ") + name + " --out " + svg.string()).exit_code ==
            0);
    const auto labels = plan_labels(lithe::test::read_file(svg));
    CHECK(labels.size() > 3);
    for (size_t i = 0; i < labels.size(); ++i)
      for (size_t k = i + 1; k < labels.size(); ++k) {
        const LabelBox &a = labels[i], &b = labels[k];
        INFO(name << ": " << a.text << " and " << b.text);
        CHECK_FALSE((a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1));
      }
  }
  fs::remove_all(dir);
}

TEST_CASE("a study's planner column is lithe solve's, and the report and findings show it",
          "[cli][solve][references]") {
  const fs::path dir = fs::temp_directory_path() / "lithe_world_cli_references";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path spec = dir / "spec.yaml", out = dir / "out";
  std::ofstream(spec) << "lithe: 1\nname: references\nseed: 2\n"
                         "activities: [locking_every_window, cleaning_microwave_oven]\n"
                         "simulator: {name: symbolic, max_steps: 40}\n"
                         "encoder: {name: hashing, dim: 32}\nlearner: {name: random}\n"
                         "train: {episodes: 4, runs: 1}\nanalysis: {resamples: 50}\n";
  const auto r = run_lithe("-q run " + spec.string() + " --out " + out.string());
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("references beside Table 1 (random policy, planner): 2 done"));
  const auto results = nlohmann::json::parse(lithe::test::read_file(out / "results.json"));
  for (const char* name : {"locking_every_window", "cleaning_microwave_oven"}) {
    INFO(name);
    const auto solve = run_lithe(std::string("solve ") + name +
                                 " --simulator symbolic --param max_steps=40 --seed 2 --json");
    REQUIRE(solve.exit_code == 0);
    const auto want = nlohmann::json::parse(solve.out);
    const auto& got = results["references"][name]["planner"];
    CHECK(got["result"] == want["result"]);
    CHECK(got["steps"] == want["steps"]);
    CHECK(got["plan_length"] == want["plan_length"]);
    CHECK(got["reward"] == want["reward"]);
    CHECK(got["plan_optimal"] == want["plan_optimal"]);
    CHECK(results["references"][name]["random_policy"]["episodes"] == 4);
  }
  const std::string steps =
      std::to_string(results["references"]["locking_every_window"]["planner"]["steps"].get<int>());
  const std::string report = lithe::test::read_file(out / "report.md");
  CHECK_THAT(report, Catch::Contains("random policy [95% CI]") && Catch::Contains("| planner |") &&
                         Catch::Contains(steps + " steps (return 200.0)"));
  const auto findings = run_lithe("findings " + out.string());
  REQUIRE(findings.exit_code == 0);
  CHECK_THAT(findings.out, Catch::Contains("random policy ") &&
                               Catch::Contains("planner " + steps + " steps (return 200.0)"));
  // Only the similarity part, into a named block: this study has no transfer, and says so.
  const fs::path doc = dir / "findings.md";
  const auto part = run_lithe("findings " + out.string() + " --parts similarity --block refs " +
                              "--into " + doc.string());
  REQUIRE(part.exit_code == 0);
  const std::string written = lithe::test::read_file(doc);
  CHECK_THAT(written, Catch::Contains("<!-- lithe findings refs: begin") &&
                          Catch::Contains("No answer in this results.json") &&
                          !Catch::Contains("Verdict rules"));
  const auto bad = run_lithe("findings " + out.string() + " --parts claims,tables");
  CHECK(bad.exit_code != 0);
  CHECK_THAT(bad.err, Catch::Contains("tables") && Catch::Contains("similarity"));
  fs::remove_all(dir);
}
