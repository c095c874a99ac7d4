#include <catch2/catch.hpp>

#include "lithe/activity/catalog.h"
#include "lithe/activity/complete.h"
#include "lithe/activity/goal.h"
#include "lithe/host/test/plugin_under_test.h"
#include "lithe/testing/conformance.h"
#include "lithe/world/planner.h"
#include "lithe/world/simulator.h"
#include "lithe/world/symbolic.h"

using lithe::ActivityData;
using lithe::Literal;
using lithe::Params;
using lithe::Predicate;
namespace act = lithe::activity;

namespace {

ActivityData completed(int64_t settings) {
  Params given;
  given.set("place_settings", settings);
  const auto plugin = lithe::host::test::plugin_under_test().make_activity("breakfast", given);
  ActivityData a = plugin->data();
  static const act::Taxonomy taxonomy = act::Taxonomy::load(act::default_taxonomy_file());
  act::complete_activity(a, &taxonomy);
  return a;
}

}  // namespace

TEST_CASE("breakfast: passes the activity conformance suite once completed",
          "[activity][breakfast]") {
  for (int64_t settings = 1; settings <= 4; ++settings) {
    const ActivityData a = completed(settings);
    const auto report = lithe::testing::check_activity(a);
    INFO(report.text());
    REQUIRE(report.ok());
    REQUIRE(a.objects.size() == static_cast<size_t>(2 * settings + 7));
  }
}

TEST_CASE("breakfast: completion resolves abilities, names, one option and texts",
          "[activity][breakfast]") {
  const ActivityData a = completed(2);
  const auto cabinet = a.find_object("cabinet.n.01_1");
  const auto coffee = a.find_object("coffee_maker.n.01_1");
  REQUIRE(lithe::has_ability(a.objects[static_cast<size_t>(cabinet)].abilities,
                             LITHE_ABILITY_OPENABLE));
  REQUIRE(lithe::has_ability(a.objects[static_cast<size_t>(coffee)].abilities,
                             LITHE_ABILITY_TOGGLEABLE));
  REQUIRE(a.objects[static_cast<size_t>(coffee)].display_name == "coffee_maker_1");
  // forall over plates and mugs are products of one option each: one option of 2 + 2 + 2.
  REQUIRE(a.options.size() == 1);
  REQUIRE(a.options[0].size() == 6);
  REQUIRE(a.goal_text ==
          "For every plate, the plate is on top of table_1. For every mug, the mug is on top of "
          "table_1. coffee_maker_1 is toggled on. The following is NOT true: cabinet_1 is open.");
  REQUIRE(a.init_text.find("plate_1 is inside cabinet_1.") == 0);
  REQUIRE(a.init_text.find("coffee_maker_1 is not toggled on.") != std::string::npos);
}

TEST_CASE("breakfast: the goal fails at the start and holds once the table is set",
          "[activity][breakfast]") {
  const ActivityData a = completed(2);
  const act::GroundGoal goal = act::compile_goal(a);
  REQUIRE_FALSE(goal.holds(act::AtomSet::positive_init(a)));

  const int32_t table = a.find_object("table.n.02_1");
  std::vector<Literal> done{{Predicate::ToggledOn, a.find_object("coffee_maker.n.01_1"), -1, 0}};
  for (const char* dish : {"plate.n.04_1", "plate.n.04_2", "mug.n.04_1", "mug.n.04_2"})
    done.push_back({Predicate::OnTop, a.find_object(dish), table, 0});
  REQUIRE(goal.holds(act::AtomSet(done)));
  REQUIRE(act::count_satisfied(a.options[0], act::AtomSet(done)) == 6);

  done.pop_back();  // one mug left in the cabinet
  REQUIRE_FALSE(goal.holds(act::AtomSet(done)));
  REQUIRE(goal.satisfied_conjuncts(act::AtomSet(done)) == 3);
}

TEST_CASE("breakfast: the built-in household simulator runs it and a plan sets the table",
          "[activity][breakfast]") {
  namespace world = lithe::world;
  for (int64_t settings = 1; settings <= 4; ++settings) {
    INFO("place_settings " << settings);
    const ActivityData a = completed(settings);
    auto make = [&] {
      return std::make_unique<world::HouseholdSimulator>(
          a, world::Config{}, [](const world::World& w) -> std::unique_ptr<world::Kinematics> {
            return std::make_unique<world::SymbolicKinematics>(w, world::SymbolicConfig{});
          });
    };
    const auto report = lithe::testing::check_simulator(make);
    INFO(report.text());
    REQUIRE(report.ok());
    auto sim = make();
    const world::PlanResult plan = world::plan(sim->world(), /*seed=*/1);
    INFO(plan.reason);
    REQUIRE(plan.found);
    REQUIRE(world::execute(*sim, /*seed=*/1, plan.actions).success);
  }
}
