#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <set>

#include "lithe/sdk/error.h"
#include "lithe/world/planner.h"
#include "lithe/world/simulator.h"
#include "lithe/world/symbolic.h"
#include "lithe/world/test/fixtures.h"
#include "lithe/world/test/shared_activities.h"

using namespace lithe;
using namespace lithe::world;

namespace {

std::unique_ptr<HouseholdSimulator> make(const ActivityData& a, SymbolicConfig sym = {},
                                         Config cfg = {}) {
  return std::make_unique<HouseholdSimulator>(a, cfg, symbolic_kinematics(sym));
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

TEST_CASE("the category table covers every category of the BEHAVIOR-100 activities", "[world]") {
  // The categories of the activities' objects, as lithe_activity parses them.
  const auto names = fixtures::shared_activity_names();
  CHECK(names.size() == 100);
  std::set<std::string> used;
  for (const auto& name : names)
    for (const ObjectInfo& o : fixtures::shared_activity(name).objects) used.insert(o.category);
  CHECK(used.size() == 194);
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

TEST_CASE("a category table is read within lithe's YAML limits", "[world]") {
  // The same reader as specs: a second document, alias bombs, a duplicate key and an endless
  // file are refused naming the table and the line.
  const std::string cup = "  cup.n.01: {size: [1, 1, 1], mass: 1}\n";
  CHECK_THROWS_WITH(CategoryTable::parse("categories:\n" + cup + "---\ncategories: {}\n", "t"),
                    Catch::StartsWith("t:3:") && Catch::Contains("a second YAML document"));
  std::string laughs = "x0: &x0 a\n";
  for (int i = 1; i <= 10; ++i) {
    laughs += "x" + std::to_string(i) + ": &x" + std::to_string(i) + " [";
    for (int j = 0; j < 10; ++j) laughs += (j ? ", *x" : "*x") + std::to_string(i - 1);
    laughs += "]\n";
  }
  CHECK_THROWS_WITH(CategoryTable::parse("categories:\n" + cup + laughs, "t"),
                    Catch::Contains("once aliases are expanded"));
  CHECK_THROWS_WITH(CategoryTable::parse("categories:\n" + cup + cup, "t"),
                    Catch::StartsWith("t:3:") && Catch::Contains("duplicate key"));
  CHECK_THROWS_WITH(CategoryTable::load("/dev/zero"),
                    Catch::Contains("/dev/zero") && Catch::Contains("larger than"));
}

TEST_CASE("a simulator's categories file and the activity's categories add to the table",
          "[world]") {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "lithe_world_test_categories.yaml";
  std::ofstream(file)
      << "categories:\n"
         "  watering_can.n.01: {size: [0.4, 0.15, 0.3], mass: 0.8, container: true}\n"
         "  sink.n.01: {size: [0.8, 0.6, 0.4], mass: 25, container: true}\n";
  ActivityData a = fixtures::microwave();
  const size_t builtin = CategoryTable::builtin().size();
  const CategoryTable from_file = CategoryTable::for_activity(a, file.string());
  CHECK(from_file.size() == builtin + 1);  // watering can added, sink replaced
  CHECK(from_file.at("sink.n.01").mass == 25);
  CHECK(from_file.find("microwave.n.02") != nullptr);  // the built-in entries stay
  REQUIRE(from_file.overrides().size() == 1);
  CHECK_THAT(from_file.overrides()[0], Catch::Contains("'sink.n.01'") &&
                                           Catch::Contains(file.string()) &&
                                           Catch::Contains("built-in"));

  Category stand;
  stand.name = "plant_stand.n.01";
  stand.size = {1.2, 0.4, 0.7};
  stand.mass = 12;
  stand.surface = true;
  Category can = from_file.at("watering_can.n.01");
  can.mass = 1.1;
  a.introduced_categories = {stand, can};
  const CategoryTable both = CategoryTable::for_activity(a, file.string());
  CHECK(both.size() == builtin + 2);
  CHECK(both.at("watering_can.n.01").mass == 1.1);  // the activity's entry wins
  CHECK(both.at("plant_stand.n.01").surface);
  CHECK(both.overrides().size() == 2);
  CHECK_THAT(both.overrides()[1], Catch::Contains("activity 'cleaning_microwave_oven'"));

  a.introduced_categories[0].mass = 0;
  CHECK_THROWS_WITH(CategoryTable::for_activity(a, ""),
                    Catch::Contains("plant_stand.n.01") && Catch::Contains("positive size"));
  std::filesystem::remove(file);
}

TEST_CASE("a category missing from the table is named with its objects and the fields it needs",
          "[world]") {
  ActivityData a = fixtures::microwave();
  CHECK(missing_categories(a, CategoryTable::builtin()).empty());
  a.objects.push_back({"watering_can.n.01_1", "watering_can.n.01", "watering_can_1", -1, 0});
  const auto missing = missing_categories(a, CategoryTable::builtin());
  REQUIRE(missing.size() == 1);
  CHECK_THAT(missing[0], Catch::Contains("'watering_can.n.01' (objects watering_can.n.01_1)") &&
                             Catch::Contains("size: [x, y, z]") &&
                             Catch::Contains("introduced_categories"));
  CHECK_THROWS_WITH(World(a, CategoryTable::builtin(), Config{}),
                    Catch::Contains("watering_can.n.01") && Catch::Contains("mass (kg)"));
  Category can;
  can.name = "watering_can.n.01";
  can.size = {0.4, 0.15, 0.3};
  can.mass = 0.8;
  a.introduced_categories = {can};
  CHECK(missing_categories(a, CategoryTable::for_activity(a, "")).empty());
  CHECK_NOTHROW(ConfiguredWorld(a, Config{}));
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
  CHECK(sim->step(act(*sim, Primitive::ToggleOn, "rag_1")).info.feedback ==
        "cannot toggle on rag_1: it has no switch");
  CHECK(sim->step(act(*sim, Primitive::Close, "cabinet_1")).info.feedback ==
        "cannot close cabinet_1: it is already closed");
  CHECK(sim->step(act(*sim, Primitive::Open, "cabinet_1")).info.action_executable);
  CHECK(sim->step(act(*sim, Primitive::Open, "cabinet_1")).info.feedback ==
        "cannot open cabinet_1: it is already open");
  CHECK(sim->step(act(*sim, Primitive::ToggleOn, "sink_1")).info.action_executable);
  CHECK(sim->step(act(*sim, Primitive::ToggleOn, "sink_1")).info.feedback ==
        "cannot toggle on sink_1: it is already on");
}

TEST_CASE("the episode's atoms say what its facts say", "[world]") {
  for (const ActivityData& a : {fixtures::microwave(), fixtures::pantry()}) {
    INFO(a.name);
    auto sim = make(a);
    const Spaces& s = sim->spaces();
    const StepResult* r = &sim->reset(7);
    for (int step = 0; step < 300; ++step) {
      if (r->terminated || r->truncated) r = &sim->reset(static_cast<uint64_t>(step));
      std::set<std::tuple<Predicate, int32_t, int32_t>> facts;
      for (const Fact& f : r->observation.facts) facts.emplace(f.predicate, f.a, f.b);
      for (int32_t x = 0; x < s.n_objects; ++x) {
        const int ox = s.activity_object[static_cast<size_t>(x)];
        for (Predicate p :
             {Predicate::InReachOfRobot, Predicate::InSameRoomAsRobot, Predicate::InFovOfRobot,
              Predicate::InHandOfRobot, Predicate::Open, Predicate::Dusty, Predicate::Soaked}) {
          INFO(predicate_name(p) << " " << s.object_names[static_cast<size_t>(x)]);
          CHECK(sim->episode().atom(p, ox, -1) == (facts.count({p, x, -1}) > 0));
        }
      }
      // Executable actions, from the mask, so that the state moves.
      std::vector<int32_t> can;
      for (size_t i = 0; i < r->info.action_mask.size(); ++i)
        if (r->info.action_mask[i]) can.push_back(static_cast<int32_t>(i));
      REQUIRE_FALSE(can.empty());
      r = &sim->step(s.unflat(can[static_cast<size_t>(step * 7919) % can.size()]));
    }
  }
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
  CHECK(plan(w, 1).actions.size() == 3);  // grasp, toggle the tap on with it, wipe
}

TEST_CASE("the hand working a sink's tap soaks what it holds, as iGibson's stream does",
          "[world]") {
  // docs/world.md, Household processes 1: TOGGLE_ON/OFF of a water source puts the hand at the
  // tap while the water runs; anything else near a running sink stays dry.
  auto sim = make(fixtures::microwave(), SymbolicConfig{1.0, 1.0});
  sim->reset(1);
  StepResult r = sim->step(act(*sim, Primitive::ToggleOn, "sink_1"));
  CHECK_FALSE(has(r.observation.state_text, "rag_1 is soaked"));  // the rag lies on the counter
  r = sim->step(act(*sim, Primitive::Grasp, "rag_1"));
  CHECK_FALSE(has(r.observation.state_text, "rag_1 is soaked"));  // held at the running sink
  r = sim->step(act(*sim, Primitive::ToggleOff, "sink_1"));
  CHECK(has(r.observation.state_text, "rag_1 is soaked"));
  r = sim->step(act(*sim, Primitive::PlaceOnTop, "microwave_1"));  // one wipe: dust and stain
  CHECK(r.reward == Approx(200.0));
  CHECK(r.info.success);
  // Toggling another appliance with the rag in hand does not wet it.
  sim->reset(2);
  sim->step(act(*sim, Primitive::Grasp, "rag_1"));
  r = sim->step(act(*sim, Primitive::ToggleOn, "microwave_1"));
  CHECK_FALSE(has(r.observation.state_text, "rag_1 is soaked"));
  r = sim->step(act(*sim, Primitive::PlaceOnTop, "microwave_1"));
  CHECK(r.info.subgoals_satisfied == 1);  // the dust only
}

TEST_CASE("execute repairs slipped grasps and dropped placements, and stops on divergence",
          "[world][planner]") {
  const ActivityData a = fixtures::pantry();
  const World w(a, CategoryTable::builtin(), Config{});
  Config long_episodes;
  long_episodes.max_steps = 1000;
  auto sim = make(a, SymbolicConfig{0.5, 0.5}, long_episodes);
  int failures = 0;
  for (uint64_t seed = 0; seed < 10; ++seed) {
    const PlanResult p = plan(w, seed);
    REQUIRE(p.found);
    const Execution run = execute(*sim, seed, p.actions);
    INFO("seed " << seed);
    CHECK(run.success);
    CHECK_FALSE(run.diverged);
    CHECK(run.actions.size() >= p.actions.size() + static_cast<size_t>(run.failures));
    failures += run.failures;
  }
  CHECK(failures > 0);
  // A placement with an empty hand is not executable: the plan met a state it did not foresee.
  const Execution off = execute(*sim, 0, {act(*sim, Primitive::PlaceOnTop, "countertop_1")});
  CHECK(off.diverged);
  CHECK(off.actions.size() == 1);
  CHECK(off.reward == -1.0);
  CHECK_FALSE(off.success);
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

TEST_CASE("heat sources cook, cold sources freeze, slicers slice", "[world][processes]") {
  fixtures::Builder b("kitchen");
  const int mw = b.object(
      "microwave.n.02", 1,
      LITHE_ABILITY_OPENABLE | LITHE_ABILITY_TOGGLEABLE | LITHE_ABILITY_HEAT_SOURCE, "kitchen");
  const int fridge = b.object("electric_refrigerator.n.01", 1,
                              LITHE_ABILITY_OPENABLE | LITHE_ABILITY_COLD_SOURCE, "kitchen");
  const int counter = b.object("countertop.n.01", 1, 0, "kitchen");
  const int floor = b.object("floor.n.01", 1, 0, "kitchen");
  const int chicken = b.object("chicken.n.01", 1, LITHE_ABILITY_COOKABLE | LITHE_ABILITY_FREEZABLE);
  const int fish = b.object("fish.n.02", 1, LITHE_ABILITY_FREEZABLE | LITHE_ABILITY_COOKABLE);
  const int apple = b.object("apple.n.01", 1, LITHE_ABILITY_SLICEABLE);
  const int knife = b.object("knife.n.01", 1, LITHE_ABILITY_SLICER);
  const int agent = b.object("agent.n.01", 1);
  for (int o : {chicken, fish, apple, knife}) b.init(Predicate::OnTop, o, counter);
  b.init(Predicate::OnFloor, agent, floor);
  const ActivityData a =
      b.goal({fixtures::lit(Predicate::Cooked, chicken), fixtures::lit(Predicate::Frozen, fish),
              fixtures::lit(Predicate::Sliced, apple)});
  (void)mw;
  (void)fridge;
  auto sim = make(a, SymbolicConfig{1.0, 1.0});
  sim->reset(2);
  auto run = [&](Primitive p, const std::string& o) { return sim->step(act(*sim, p, o)); };
  run(Primitive::Open, "microwave_1");
  run(Primitive::Grasp, "chicken_1");
  run(Primitive::PlaceInside, "microwave_1");
  run(Primitive::ToggleOn, "microwave_1");
  CHECK_FALSE(has(sim->step(act(*sim, Primitive::Grasp, "knife_1")).observation.state_text,
                  "chicken_1 is cooked"));  // the door is open
  run(Primitive::PlaceOnTop, "apple_1");
  CHECK(has(run(Primitive::Close, "microwave_1").observation.state_text, "chicken_1 is cooked"));
  CHECK(has(sim->episode().world().object(apple).display, "apple_1"));
  CHECK(sim->episode().atom(Predicate::Sliced, apple, -1));
  run(Primitive::Open, "electric_refrigerator_1");
  run(Primitive::Grasp, "fish_1");
  run(Primitive::PlaceInside, "electric_refrigerator_1");
  CHECK_FALSE(sim->episode().atom(Predicate::Frozen, fish, -1));  // open door
  const StepResult& r = run(Primitive::Close, "electric_refrigerator_1");
  CHECK(sim->episode().atom(Predicate::Frozen, fish, -1));
  CHECK(r.terminated);
}

TEST_CASE("upstream's option 0 or the best option", "[world]") {
  const ActivityData a = fixtures::shared_activity("cleaning_kitchen_cupboard");
  REQUIRE(a.options.size() == 2);
  World w(a, CategoryTable::builtin(), Config{});
  for (uint64_t seed = 0; seed < 6; ++seed) {
    const PlanResult p = plan(w, seed);
    REQUIRE(p.found);
    double first_return = 0, best_return = 0;
    for (RewardOption mode : {RewardOption::First, RewardOption::Best}) {
      Config cfg;
      cfg.reward_option = mode;
      auto sim = make(a, SymbolicConfig{1.0, 1.0}, cfg);
      const StepResult start = sim->reset(seed);
      double total = 0;
      StepResult r = start;
      for (const Action& x : p.actions) total += (r = sim->step(x)).reward;
      REQUIRE(r.terminated);
      CHECK(total == Approx(200.0 *
                            (static_cast<double>(r.info.subgoals_satisfied) -
                             start.info.subgoals_satisfied) /
                            r.info.subgoals_total));
      (mode == RewardOption::First ? first_return : best_return) = total;
      if (mode == RewardOption::Best) CHECK(r.info.subgoals_satisfied == r.info.subgoals_total);
    }
    CHECK(best_return >= first_return);
  }
}

TEST_CASE("activities no primitive sequence can solve are reported with the reason", "[world]") {
  const World meal(fixtures::shared_activity("cleaning_up_after_a_meal"), CategoryTable::builtin(),
                   Config{});
  CHECK_THAT(meal.unsolvable_reason(),
             Catch::Contains("(not (stained bowl_1))") && Catch::Contains("cleaning tool"));
  const PlanResult p = plan(meal, 0);
  CHECK_FALSE(p.found);
  CHECK_THAT(p.reason, Catch::StartsWith("unsolvable in the world model: "));
  CHECK(World(fixtures::shared_activity("storing_food"), CategoryTable::builtin(), Config{})
            .unsolvable_reason()
            .empty());
  // A row gives two neighbours: serving_a_meal's plates on the table need three (structural,
  // not a search budget running out).
  const World serving(fixtures::shared_activity("serving_a_meal"), CategoryTable::builtin(),
                      Config{});
  CHECK_THAT(serving.unsolvable_reason(),
             Catch::Contains("(ontop plate_1 table_1): plate_1 then stands in a row") &&
                 Catch::Contains("must be next to 3 (bread_1, salad_1, cake_1)"));
  // No rows inside containers: two cereal boxes both in the cabinet are never next to each other.
  CHECK_THAT(
      World(fixtures::shared_activity("storing_the_groceries"), CategoryTable::builtin(), Config{})
          .unsolvable_reason(),
      Catch::Contains("(nextto cereal_1 cereal_2): both must lie inside containers"));
  // The solvability table of docs/world.md: of the 100, exactly these are unsolvable.
  std::set<std::string> unsupported;
  for (const auto& name : fixtures::shared_activity_names())
    if (!World(fixtures::shared_activity(name), CategoryTable::builtin(), Config{})
             .unsolvable_reason()
             .empty())
      unsupported.insert(name);
  CHECK(unsupported == std::set<std::string>{"cleaning_bedroom", "cleaning_up_after_a_meal",
                                             "making_tea", "packing_car_for_trip",
                                             "preserving_food", "serving_a_meal",
                                             "storing_the_groceries"});
}

TEST_CASE("an activity whose categories the table lacks is unsupported, naming every one",
          "[world]") {
  const CategoryTable small = CategoryTable::parse(
      "categories:\n  agent.n.01: {size: [0.6, 0.6, 1.6], mass: 60, agent: true}\n"
      "  floor.n.01: {size: [5, 5, 0], mass: 0, floor: true}\n",
      "small.yaml");
  const ActivityData food = fixtures::shared_activity("storing_food");
  const std::string problem = support_problem(food, small, Config{});
  CHECK_THAT(problem, Catch::StartsWith("unsupported: categories not in the category table "
                                        "(small.yaml): ") &&
                          Catch::Contains("cabinet.n.01") && Catch::Contains("oatmeal.n.01"));
  CHECK_THROWS_WITH(World(food, small, Config{}),
                    Catch::Contains("cabinet.n.01") && Catch::Contains("oatmeal.n.01"));
  CHECK(support_problem(food, CategoryTable::builtin(), Config{}).empty());
  CHECK_THAT(
      support_problem(fixtures::shared_activity("making_tea"), CategoryTable::builtin(), Config{}),
      Catch::StartsWith("unsolvable in the world model: "));
}

TEST_CASE("every BEHAVIOR-100 activity starts with its initial literals holding", "[world]") {
  for (const auto& name : fixtures::shared_activity_names()) {
    INFO(name);
    const ActivityData a = fixtures::shared_activity(name);
    auto sim = make(a);
    for (uint64_t seed = 0; seed < 3; ++seed) CHECK_NOTHROW(sim->reset(seed));
  }
}

// On demand (minutes; not CI): the solvability table of docs/world.md.
TEST_CASE("solvability of the BEHAVIOR-100 activities", "[.planner100]") {
  int solved = 0, shortest = 0;
  for (const auto& name : fixtures::shared_activity_names()) {
    const World w(fixtures::shared_activity(name), CategoryTable::builtin(), Config{});
    PlanOptions o;
    o.max_expansions = 200000;
    const PlanResult p = plan(w, 0, o);
    solved += p.found;
    shortest += p.found && p.optimal;
    std::printf("%-42s %-9s %3zu actions %7zu states  %s\n", name.c_str(),
                p.found ? (p.optimal ? "shortest" : "weighted") : "none", p.actions.size(),
                p.expanded, p.reason.c_str());
  }
  std::printf("solved %d of 100 (%d shortest)\n", solved, shortest);
  CHECK(solved >= 90);
}

TEST_CASE("cleaning_sneakers is reachable: wipe, then two shoes under and two beside the table",
          "[world]") {
  // Longer than the planner's budget reaches (docs/world.md); this 30-step plan proves it.
  auto sim = make(fixtures::shared_activity("cleaning_sneakers"), SymbolicConfig{1.0, 1.0});
  sim->reset(0);
  const std::vector<std::pair<Primitive, std::string>> plan = {
      {Primitive::ToggleOn, "sink_1"},
      {Primitive::Grasp, "towel_1"},
      {Primitive::PlaceInside, "sink_1"},
      {Primitive::Grasp, "towel_1"},
      {Primitive::PlaceOnTop, "gym_shoe_1"},
      {Primitive::Grasp, "towel_1"},
      {Primitive::PlaceOnTop, "gym_shoe_2"},
      {Primitive::Grasp, "towel_1"},
      {Primitive::PlaceOnTop, "gym_shoe_3"},
      {Primitive::Grasp, "towel_1"},
      {Primitive::PlaceOnTop, "gym_shoe_4"},
      {Primitive::Grasp, "towel_1"},
      {Primitive::PlaceOnTop, "countertop_1"},
      {Primitive::Grasp, "brush_1"},
      {Primitive::PlaceOnTop, "countertop_1"},
      {Primitive::Open, "cabinet_1"},
      {Primitive::Grasp, "soap_1"},
      {Primitive::PlaceInside, "sink_1"},
      {Primitive::Grasp, "gym_shoe_1"},
      {Primitive::PlaceInside, "table_1"},
      {Primitive::Grasp, "gym_shoe_2"},
      {Primitive::PlaceInside, "table_1"},
      {Primitive::Grasp, "gym_shoe_3"},
      {Primitive::PlaceOnTop, "table_1"},
      {Primitive::Grasp, "gym_shoe_3"},
      {Primitive::PlaceOnTop, "floor_1"},
      {Primitive::Grasp, "gym_shoe_4"},
      {Primitive::PlaceOnTop, "table_1"},
      {Primitive::Grasp, "gym_shoe_4"},
      {Primitive::PlaceOnTop, "floor_1"}};
  StepResult r;
  for (size_t i = 0; i < plan.size(); ++i) {
    r = sim->step(act(*sim, plan[i].first, plan[i].second));
    INFO(i << ": " << r.info.feedback);
    REQUIRE(r.info.action_succeeded);
    REQUIRE(r.terminated == (i + 1 == plan.size()));
  }
  CHECK(has(r.observation.state_text, "gym_shoe_1 is under table_1."));
  CHECK(has(r.observation.state_text, "gym_shoe_3 is next to table_1."));
  CHECK(has(r.observation.state_text, "brush_1 is next to towel_1."));
}
