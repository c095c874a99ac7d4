#include "bddl_activity.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "lithe/activity/catalog.h"
#include "lithe/activity/errors.h"
#include "lithe/host/test/plugin_under_test.h"
#include "lithe/testing/conformance.h"

using lithe::Params;
using lithe::plugins::BddlActivity;
namespace act = lithe::activity;
namespace fs = std::filesystem;

namespace {

Params params(Params given = {}) {
  return Params::with_defaults(BddlActivity::info().params, given);
}

Params named(const std::string& activity) {
  Params p;
  p.set("activity", activity);
  return params(p);
}

// A folder <root>/<name>/problem0.bddl holding `text`.
void write_activity(const fs::path& root, const std::string& name, const std::string& text) {
  fs::create_directories(root / name);
  std::ofstream(root / name / "problem0.bddl") << text;
}

const char* kTiny = R"((define (problem tiny_0) (:domain igibson)
  (:objects bowl.n.01_1 - bowl.n.01 table.n.02_1 - table.n.02 agent.n.01_1 - agent.n.01)
  (:init (ontop bowl.n.01_1 table.n.02_1) (inroom table.n.02_1 kitchen))
  (:goal (and (not (ontop ?bowl.n.01_1 ?table.n.02_1)))))
)";

}  // namespace

TEST_CASE("bddl plugin: serves every shared activity, each passing the conformance suite",
          "[activity][bddl]") {
  const auto plugin = lithe::host::test::plugin_under_test();
  const auto names = plugin.list_activities("bddl", params());
  REQUIRE(names.size() == 100);
  REQUIRE(std::is_sorted(names.begin(), names.end()));
  for (const auto& name : names) {
    const auto a = plugin.make_activity("bddl", named(name));
    REQUIRE(a->data().name == name);
    const auto report = lithe::testing::check_activity(a->data());
    INFO(report.text());
    REQUIRE(report.ok());
  }
}

TEST_CASE("bddl plugin: abilities come from the configured taxonomy", "[activity][bddl]") {
  BddlActivity with(named("cleaning_kitchen_cupboard"));
  const auto& d = with.data();
  REQUIRE(
      lithe::has_ability(d.objects[static_cast<size_t>(d.find_object("cabinet.n.01_1"))].abilities,
                         LITHE_ABILITY_OPENABLE));
  Params none = named("cleaning_kitchen_cupboard");
  none.set("taxonomy", std::string("none"));
  BddlActivity without(none);
  for (const auto& o : without.data().objects) REQUIRE(o.abilities == 0);
}

TEST_CASE("bddl plugin: an unknown activity names the ones it has", "[activity][bddl]") {
  REQUIRE_THROWS_WITH(
      BddlActivity(named("storing_fod")),
      Catch::Contains("no activity 'storing_fod'") && Catch::Contains("storing_food"));
}

TEST_CASE("bddl plugin: the option cap refuses a goal with more options", "[activity][bddl]") {
  Params p = named("sorting_mail");  // 400 options, 20 per forall
  p.set("option_cap", int64_t{100});
  REQUIRE_THROWS_AS(BddlActivity(p), act::LimitError);
  REQUIRE_THROWS_WITH(BddlActivity(p), Catch::Contains("above lithe's cap of 100"));
  p.set("option_cap", int64_t{400});
  REQUIRE(BddlActivity(p).data().options.size() == 400);
}

TEST_CASE("bddl plugin: folders are searched in order, the first holding a name wins",
          "[activity][bddl]") {
  const fs::path root = fs::temp_directory_path() / "lithe_bddl_plugin_test";
  fs::remove_all(root);
  write_activity(root / "a", "tiny", kTiny);
  std::string other = kTiny;
  other.replace(other.find("tiny_0"), 6, "tiny_1");
  write_activity(root / "b", "tiny", other);
  write_activity(root / "b", "Tiny_Too", kTiny);
  Params p;
  p.set("folders", std::vector<std::string>{(root / "a").string(), (root / "b").string()});
  p.set("activity", std::string("tiny"));
  REQUIRE(BddlActivity::list(params(p)) == std::vector<std::string>{"Tiny_Too", "tiny"});
  BddlActivity tiny(params(p));
  REQUIRE(tiny.data().problem_name == "tiny_0");
  REQUIRE(tiny.data().options.size() == 1);
  p.set("folders", std::vector<std::string>{(root / "missing").string()});
  REQUIRE_THROWS_WITH(BddlActivity::list(params(p)), Catch::Contains("does not exist"));
  fs::remove_all(root);
}

TEST_CASE("bddl plugin: a categories.yaml beside the problem lists the categories it introduces",
          "[activity][bddl]") {
  const fs::path root = fs::temp_directory_path() / "lithe_bddl_plugin_categories_test";
  fs::remove_all(root);
  write_activity(root, "tiny", kTiny);
  Params p;
  p.set("folders", std::vector<std::string>{root.string()});
  p.set("activity", std::string("tiny"));
  CHECK(BddlActivity(params(p)).data().introduced_categories.empty());
  std::ofstream(root / "tiny" / act::kCategoriesFileName)
      << "categories:\n  bowl.n.01: {size: [0.2, 0.2, 0.1], mass: 0.5, container: true}\n";
  const BddlActivity tiny(params(p));
  REQUIRE(tiny.data().introduced_categories.size() == 1);
  CHECK(tiny.data().introduced_categories[0].name == "bowl.n.01");
  CHECK(tiny.data().introduced_categories[0].container);
  CHECK(lithe::testing::check_activity(tiny.data()).ok());
  std::ofstream(root / "tiny" / act::kCategoriesFileName)
      << "categories:\n  bowl.n.01: {size: [0.2, 0.2, 0.1]}\n";
  CHECK_THROWS_WITH(BddlActivity(params(p)), Catch::Contains("categories.yaml") &&
                                                 Catch::Contains("positive size and mass"));
  fs::remove_all(root);
}
