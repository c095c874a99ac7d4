#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "fixtures.h"
#include "lithe/sdk/error.h"
#include "lithe/world/planner.h"
#include "lithe/world/simulator.h"
#include "lithe/world/symbolic.h"

using namespace lithe;
using namespace lithe::world;

namespace {

std::unique_ptr<HouseholdSimulator> make(const ActivityData& a, SymbolicConfig sym = {},
                                         Config cfg = {}) {
  return std::make_unique<HouseholdSimulator>(
      a, cfg, [sym](const World& w) -> std::unique_ptr<Kinematics> {
        return std::make_unique<SymbolicKinematics>(w, sym);
      });
}

Action act(const HouseholdSimulator& sim, Primitive p, const std::string& display) {
  const auto& names = sim.spaces().object_names;
  auto it = std::find(names.begin(), names.end(), display);
  REQUIRE(it != names.end());
  return Action{static_cast<int32_t>(p), static_cast<int32_t>(it - names.begin())};
}

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

}  // namespace

TEST_CASE("the category table covers every category of the shared activities", "[world]") {
  const std::filesystem::path dir = std::filesystem::path(LITHE_SHARED_DIR) / "bddl/activities";
  REQUIRE(std::filesystem::is_directory(dir));
  const std::regex typed(R"(-\s+([a-z_]+\.n\.\d+))");
  std::set<std::string> used;
  int activities = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    std::ifstream in(entry.path() / "problem0.bddl");
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    for (std::sregex_iterator it(text.begin(), text.end(), typed), end; it != end; ++it)
      used.insert((*it)[1]);
    ++activities;
  }
  CHECK(activities == 53);
  const CategoryTable& table = CategoryTable::builtin();
  for (const auto& c : used) {
    INFO(c);
    const Category* entry = table.find(c);
    REQUIRE(entry != nullptr);
    CHECK((entry->floor || entry->agent || (entry->mass > 0 && entry->volume() > 0)));
  }
  CHECK_THROWS_WITH(table.at("unicorn.n.01"), Catch::Contains("unicorn.n.01"));
}

TEST_CASE("a category table with a bad entry names it", "[world]") {
  CHECK_THROWS_WITH(CategoryTable::parse("categories:\n  cup.n.01: {size: [1, 2], mass: 1}\n", "t"),
                    Catch::Contains("cup.n.01") && Catch::Contains("size"));
  CHECK_THROWS_WITH(CategoryTable::parse("categories:\n  cup.n.01: {size: [1, 1, 1]}\n", "t"),
                    Catch::Contains("positive size and mass"));
}

TEST_CASE("non-executable actions cost -1, change nothing and say why", "[world]") {
  auto sim = make(fixtures::microwave());
  const StepResult start = sim->reset(3);
  const auto facts = start.observation.facts;
  const StepResult& r = sim->step(act(*sim, Primitive::Grasp, "countertop_1"));
  CHECK_FALSE(r.info.action_executable);
  CHECK(r.reward == -1.0);
  CHECK(r.info.feedback == "cannot grasp countertop_1: it is fixed furniture");
  CHECK(r.observation.facts == facts);
  CHECK(sim->step(act(*sim, Primitive::PlaceInside, "sink_1")).info.feedback ==
        "cannot place anything inside sink_1: the hand is empty");
  CHECK(sim->step(act(*sim, Primitive::ToggleOff, "sink_1")).info.feedback ==
        "cannot toggle off sink_1: it is already off");
  CHECK(sim->step(act(*sim, Primitive::Open, "rag_1")).info.feedback ==
        "cannot open rag_1: it cannot be opened or closed");
}

TEST_CASE("cleaning the microwave: soak the rag under the running sink, then wipe", "[world]") {
  auto sim = make(fixtures::microwave(), SymbolicConfig{1.0, 1.0});
  StepResult r = sim->reset(1);
  CHECK(has(r.observation.state_text, "microwave_1 is dusty. microwave_1 is stained."));
  CHECK(has(r.observation.state_text, "rag_1 is on top of countertop_1."));
  CHECK(has(r.observation.state_text, "countertop_1 is under rag_1."));
  CHECK(r.observation.goal_text == "the goal");
  CHECK(r.info.subgoals_total == 2);
  double total = 0;
  // Without soaking, wiping removes only the dust.
  total += sim->step(act(*sim, Primitive::Grasp, "rag_1")).reward;
  r = sim->step(act(*sim, Primitive::PlaceOnTop, "microwave_1"));
  total += r.reward;
  CHECK(r.info.subgoals_satisfied == 1);
  CHECK(r.reward == Approx(100.0));
  CHECK_FALSE(has(r.observation.state_text, "microwave_1 is dusty"));
  CHECK(has(r.observation.state_text, "microwave_1 is stained"));
  total += sim->step(act(*sim, Primitive::ToggleOn, "sink_1")).reward;
  total += sim->step(act(*sim, Primitive::Grasp, "rag_1")).reward;
  r = sim->step(act(*sim, Primitive::PlaceInside, "sink_1"));
  total += r.reward;
  CHECK(has(r.observation.state_text, "rag_1 is soaked"));
  CHECK(has(r.observation.state_text, "rag_1 is inside sink_1"));
  total += sim->step(act(*sim, Primitive::Grasp, "rag_1")).reward;
  r = sim->step(act(*sim, Primitive::PlaceOnTop, "microwave_1"));
  total += r.reward;
  CHECK(has(r.observation.state_text, "rag_1 is on top of microwave_1"));
  CHECK(r.terminated);
  CHECK(r.info.success);
  CHECK(total == Approx(200.0));
  CHECK_THROWS_AS(sim->step(act(*sim, Primitive::ToggleOff, "sink_1")), lithe::StateError);
}

TEST_CASE("the planner finds a shortest plan, and it reaches the goal", "[world][planner]") {
  for (const ActivityData& a : {fixtures::microwave(), fixtures::pantry()}) {
    INFO(a.name);
    World w(a, CategoryTable::builtin(), Config{});
    const PlanResult astar = plan(w, 5);
    REQUIRE(astar.found);
    PlanOptions bfs;
    bfs.breadth_first = true;
    const PlanResult shortest = plan(w, 5, bfs);
    REQUIRE(shortest.found);
    CHECK(astar.actions.size() == shortest.actions.size());
    CHECK(astar.expanded <= shortest.expanded);

    auto sim = make(a, SymbolicConfig{1.0, 1.0});
    StepResult r = sim->reset(5);
    double total = 0;
    for (const Action& x : astar.actions) {
      r = sim->step(x);
      REQUIRE(r.info.action_executable);
      total += r.reward;
    }
    CHECK(r.terminated);
    CHECK(r.info.success);
    CHECK(total == Approx(200.0));
  }
  World w(fixtures::microwave(), CategoryTable::builtin(), Config{});
  CHECK(plan(w, 1).actions.size() == 5);  // toggle on, grasp, place in sink, grasp, wipe
}

TEST_CASE("different seeds start differently, every initial literal holding", "[world]") {
  auto sim = make(fixtures::pantry());
  std::set<std::string> starts;
  for (uint64_t seed = 0; seed < 20; ++seed) {
    const StepResult& r = sim->reset(seed);
    for (int k = 1; k <= 3; ++k)
      CHECK(has(r.observation.state_text,
                "oatmeal_" + std::to_string(k) + " is on top of countertop_1."));
    starts.insert(r.observation.state_text);
  }
  CHECK(starts.size() > 3);
}

TEST_CASE("placing on a floor puts the object beside the robot's place", "[world]") {
  // The caldron of putting_away_Halloween_decorations: onto the table, then down beside it.
  fixtures::Builder b("beside");
  const int table = b.object("table.n.02", 1, 0, "living_room");
  const int floor = b.object("floor.n.01", 1, 0, "living_room");
  const int caldron = b.object("caldron.n.01", 1);
  const int agent = b.object("agent.n.01", 1);
  b.init(Predicate::OnFloor, caldron, floor);
  b.init(Predicate::OnFloor, agent, floor);
  const ActivityData a = b.goal({fixtures::lit(Predicate::NextTo, caldron, table)});
  World w(a, CategoryTable::builtin(), Config{});
  for (uint64_t seed = 0; seed < 4; ++seed) {
    const PlanResult p = plan(w, seed);
    REQUIRE(p.found);
    CHECK(p.actions.size() <= 4);
  }
  auto sim = make(a, SymbolicConfig{1.0, 1.0});
  sim->reset(0);
  sim->step(act(*sim, Primitive::Grasp, "caldron_1"));
  sim->step(act(*sim, Primitive::PlaceOnTop, "table_1"));
  sim->step(act(*sim, Primitive::Grasp, "caldron_1"));
  const StepResult& r = sim->step(act(*sim, Primitive::PlaceOnTop, "floor_1"));
  CHECK(has(r.observation.state_text, "caldron_1 is next to table_1."));
  CHECK(has(r.observation.state_text, "caldron_1 is on floor_1."));
  CHECK(r.terminated);
}
