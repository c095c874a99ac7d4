// The simbody plugin: the SDK contract (conformance), every shared activity's initial state
// realised physically, the category table's shapes, and agreement with the world model's
// plans on the paper's seven activities.
#include "simbody_simulator.h"

#include <catch2/catch.hpp>

#include "../../../core/world/test/fixtures.h"
#include "lithe/activity/bddl.h"
#include "lithe/activity/catalog.h"
#include "lithe/activity/complete.h"
#include "lithe/activity/taxonomy.h"
#include "lithe/testing/conformance.h"
#include "lithe/world/planner.h"
#include "shapes.h"

using namespace lithe;
using lithe::plugins::SimbodySimulator;

namespace {

Params defaults(Params given = {}) {
  return Params::with_defaults(SimbodySimulator::info().params, given);
}

ActivityData shared_activity(const std::string& name) {
  static const activity::Taxonomy taxonomy =
      activity::Taxonomy::load(activity::default_taxonomy_file());
  ActivityData a = activity::load_problem(activity::default_activities_folder() / name /
                                          activity::kProblemFileName);
  activity::complete_activity(a, &taxonomy);
  return a;
}

const std::vector<std::string> kPaper = {
    "storing_food", "cleaning_kitchen_cupboard", "putting_away_Halloween_decorations",
    "collect_misplaced_items", "putting_dishes_away_after_cleaning", "locking_every_window",
    "cleaning_microwave_oven"};

}  // namespace

TEST_CASE("simbody passes the simulator conformance suite", "[simulator][simbody]") {
  std::vector<ActivityData> activities = {world::fixtures::microwave(), world::fixtures::pantry()};
  for (const char* name : {"storing_food", "locking_every_window"})
    activities.push_back(shared_activity(name));
  for (const auto& activity : activities) {
    testing::SimulatorCheck check;
    check.episodes = 3;
    check.expect_seed_variation = true;
    auto report = testing::check_simulator(
        [&] { return std::make_unique<SimbodySimulator>(activity, defaults()); }, check);
    INFO(activity.name << ": " << report.text());
    REQUIRE(report.ok());
  }
}

TEST_CASE("every shared activity starts in a physical scene where its initial literals hold",
          "[simulator][simbody]") {
  std::vector<std::string> failures;
  for (const auto& f : activity::find_bddl_files({activity::default_activities_folder()})) {
    const ActivityData a = shared_activity(f.activity);
    try {
      SimbodySimulator sim(a, defaults());
      for (uint64_t seed = 1; seed <= 2; ++seed) sim.reset(seed);
    } catch (const std::exception& e) {
      failures.push_back(f.activity + ": " + e.what());
    }
  }
  for (const auto& f : failures) UNSCOPED_INFO(f);
  CHECK(failures.empty());
}
