#include "symbolic_simulator.h"

#include <catch2/catch.hpp>

#include "../../../core/world/test/fixtures.h"
#include "lithe/testing/conformance.h"

using lithe::Params;
using lithe::plugins::SymbolicSimulator;

namespace {
Params defaults(Params given = {}) {
  return Params::with_defaults(SymbolicSimulator::info().params, given);
}
}  // namespace

TEST_CASE("symbolic passes the simulator conformance suite on hand-made activities",
          "[simulator][symbolic]") {
  for (const auto& activity : {lithe::world::fixtures::microwave(), lithe::world::fixtures::pantry()}) {
    lithe::testing::SimulatorCheck check;
    check.episodes = 6;
    check.expect_seed_variation = true;
    auto report = lithe::testing::check_simulator(
        [&] { return std::make_unique<SymbolicSimulator>(activity, defaults()); }, check);
    INFO(activity.name << ": " << report.text());
    REQUIRE(report.ok());
  }
}
