#include "symbolic_simulator.h"

#include <catch2/catch.hpp>

#include "lithe/host/test/plugin_under_test.h"
#include "lithe/testing/conformance.h"
#include "lithe/world/planner.h"
#include "lithe/world/test/fixtures.h"
#include "lithe/world/test/shared_activities.h"

using lithe::Params;
using lithe::plugins::SymbolicSimulator;

namespace {
Params defaults(Params given = {}) {
  return Params::with_defaults(SymbolicSimulator::info().params, given);
}
}  // namespace

TEST_CASE("symbolic passes the simulator conformance suite on hand-made activities",
          "[simulator][symbolic]") {
  const auto plugin = lithe::host::test::plugin_under_test();
  for (const auto& activity :
       {lithe::world::fixtures::microwave(), lithe::world::fixtures::pantry()}) {
    lithe::testing::SimulatorCheck check;
    check.episodes = 6;
    check.expect_seed_variation = true;
    auto report = lithe::testing::check_simulator(
        [&] { return plugin.make_simulator("symbolic", defaults(), activity); }, check);
    INFO(activity.name << ": " << report.text());
    REQUIRE(report.ok());
  }
}

TEST_CASE("symbolic passes the conformance suite on the paper's seven activities",
          "[simulator][symbolic]") {
  const auto plugin = lithe::host::test::plugin_under_test();
  for (const auto& name : lithe::world::fixtures::paper_activities()) {
    const auto activity = lithe::world::fixtures::shared_activity(name);
    lithe::testing::SimulatorCheck check;
    check.expect_seed_variation = true;
    auto report = lithe::testing::check_simulator(
        [&] { return plugin.make_simulator("symbolic", defaults(), activity); }, check);
    INFO(name << ": " << report.text());
    CHECK(report.ok());
  }
}

TEST_CASE("the paper's seven activities are solved within 64 steps", "[simulator][symbolic]") {
  for (const auto& name : lithe::world::fixtures::paper_activities()) {
    const auto activity = lithe::world::fixtures::shared_activity(name);
    // The best option: a goal reached through another grounding than upstream's option 0
    // (cleaning_kitchen_cupboard with the cabinets swapped) still earns its reward.
    Params best;
    best.set("reward_option", std::string("best"));
    // Truncation far beyond 64 steps, so that the step bound below is checked, not enforced.
    best.set("max_steps", int64_t{1000});
    SymbolicSimulator sim(activity, defaults(best));
    for (uint64_t seed = 0; seed < 3; ++seed) {
      const auto plan = lithe::world::plan(sim.world(), seed);
      INFO(name << " seed " << seed << ": " << plan.reason);
      REQUIRE(plan.found);
      CHECK(plan.optimal);
      // Executed with the stochastic grasps and placements, failures repaired on the way.
      const auto run = lithe::world::execute(sim, seed, plan.actions);
      INFO(run.actions.size() << " steps, " << run.failures << " failures");
      CHECK(run.success);
      CHECK_FALSE(run.diverged);
      CHECK(run.actions.size() <= 64);
      CHECK(run.reward > 0);
    }
  }
}
