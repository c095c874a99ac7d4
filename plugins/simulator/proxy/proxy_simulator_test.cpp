#include "proxy_simulator.h"

#include <catch2/catch.hpp>

#include "lithe/host/test/plugin_under_test.h"
#include "lithe/testing/conformance.h"

using namespace lithe;
using lithe::plugins::ProxySimulator;

namespace {

std::unique_ptr<ProxySimulator> make_proxy() {
  return std::make_unique<ProxySimulator>(ActivityData{},
                                          Params::with_defaults(ProxySimulator::info().params));
}

// The goal tokens "g<o>_<phase>" of the goal text.
std::vector<std::pair<int, int>> goals(const std::string& text) {
  std::vector<std::pair<int, int>> g;
  size_t i = 0;
  while ((i = text.find('g', i)) != std::string::npos) {
    const size_t us = text.find('_', i);
    g.emplace_back(std::stoi(text.substr(i + 1, us - i - 1)), std::stoi(text.substr(us + 1)));
    i = us;
  }
  return g;
}

}  // namespace

TEST_CASE("proxy passes the simulator conformance suite", "[proxy]") {
  // Every episode starts with all phases 0; seeds vary the goals only, so no seed variation
  // of the first state is expected.
  const auto plugin = lithe::host::test::plugin_under_test();
  auto report = testing::check_simulator([&] {
    return plugin.make_simulator("proxy", Params::with_defaults(ProxySimulator::info().params),
                                 ActivityData{});
  });
  INFO(report.text());
  REQUIRE(report.ok());
}

TEST_CASE("proxy: the anchor's rules", "[proxy]") {
  auto sim = make_proxy();
  const Spaces& s = sim->spaces();
  CHECK(s.n_actions() == 140);
  for (uint64_t seed = 0; seed < 20; ++seed) {
    const StepResult first = sim->reset(seed, {}, kObsAll);
    const auto g = goals(first.observation.goal_text);
    REQUIRE(g.size() == 3);
    // Oracle: push each goal object's phase up with an executable primitive.
    double total = 0;
    int steps = 0;
    const StepResult* r = &first;
    for (const auto& [obj, target] : g)
      for (int ph = 0; ph < target && !r->terminated; ++ph) {
        int prim = 0;
        while (!r->info.action_mask[static_cast<size_t>(s.flat({prim, obj}))]) ++prim;
        r = &sim->step({prim, obj}, kObsAll);
        total += r->reward;
        ++steps;
      }
    CHECK(r->terminated);
    CHECK(total == Approx(200.0));
    CHECK(r->info.success);
  }
  // Exactly two primitives work on a fresh object; a maxed object takes none; invalid = -1.
  const StepResult start = sim->reset(3, {}, kObsAll);
  for (int o = 0; o < s.n_objects; ++o) {
    int n = 0;
    for (int p = 0; p < 7; ++p) n += start.info.action_mask[static_cast<size_t>(s.flat({p, o}))];
    CHECK(n == 2);
  }
  const StepResult* r = &sim->reset(3, {}, kObsAll);
  double total = 0;
  int steps = 0;
  while (!r->terminated && !r->truncated) {
    int prim = 0;  // a primitive that is never executable on object 0
    while (r->info.action_mask[static_cast<size_t>(s.flat({prim, 0}))]) ++prim;
    r = &sim->step({prim, 0}, kObsAll);
    total += r->reward;
    ++steps;
  }
  CHECK(r->truncated);
  CHECK(steps == 64);
  CHECK(total == -64.0);
}
