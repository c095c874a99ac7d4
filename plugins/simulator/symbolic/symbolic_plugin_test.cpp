// The symbolic simulator through the plugin boundary, as the host and learners use it.
#include <catch2/catch.hpp>

#include "lithe/host/registry.h"
#include "lithe/testing/conformance.h"
#include "lithe/world/planner.h"
#include "lithe/world/test/shared_activities.h"

using namespace lithe;

TEST_CASE("the symbolic plugin loads, conforms and executes plans through the boundary",
          "[plugin][symbolic]") {
  host::Registry registry;
  registry.scan({LITHE_PLUGIN_DIR});
  REQUIRE(registry.find(Kind::Simulator, "symbolic") != nullptr);
  const ActivityData activity = world::fixtures::shared_activity("storing_food");

  testing::SimulatorCheck check;
  check.expect_seed_variation = true;
  auto report = testing::check_simulator(
      [&] { return registry.make_simulator("symbolic", {}, activity); }, check);
  INFO(report.text());
  REQUIRE(report.ok());

  const world::World model(activity, world::CategoryTable::builtin(), world::Config{});
  const auto plan = world::plan(model, 4);
  REQUIRE(plan.found);
  auto sim = registry.make_simulator("symbolic", {}, activity);
  const auto run = world::execute(*sim, 4, plan.actions);
  CHECK(run.success);
  CHECK(run.actions.size() >= plan.actions.size());
  CHECK(run.reward == Approx(200.0));

  Params bad;
  bad.set("grasp_success", 1.5);
  CHECK_THROWS_WITH(registry.make_simulator("symbolic", bad, activity),
                    Catch::Contains("grasp_success"));
}
