// The BEHAVIOR object taxonomy.
#include <catch2/catch.hpp>

#include "helpers.h"
#include "lithe/activity/catalog.h"
#include "lithe/activity/taxonomy.h"

namespace act = lithe::activity;

namespace {
const act::Taxonomy& owned() {
  static const act::Taxonomy t = act::Taxonomy::load(act::default_taxonomy_file());
  return t;
}
}  // namespace

TEST_CASE("taxonomy: synsets, abilities and their parameters", "[activity][taxonomy]") {
  const act::Taxonomy& t = owned();
  REQUIRE(t.size() == 756);
  REQUIRE(t.root() == "entity.n.01");
  REQUIRE(t.abilities("cabinet.n.01") ==
          (LITHE_ABILITY_DUSTYABLE | LITHE_ABILITY_OPENABLE | LITHE_ABILITY_STAINABLE));
  REQUIRE(t.find("cabinet.n.01")->igibson_categories ==
          std::vector<std::string>{"bottom_cabinet", "bottom_cabinet_no_top", "top_cabinet"});
  const auto* heat = t.ability_parameters("microwave.n.02", LITHE_ABILITY_HEAT_SOURCE);
  REQUIRE(heat != nullptr);
  REQUIRE(heat->at("temperature") == 1000);
  REQUIRE(heat->at("requires_closed") == 1);
  REQUIRE(t.ability_parameters("microwave.n.02", LITHE_ABILITY_LIQUID) == nullptr);
  REQUIRE(t.abilities("agent.n.01") == 0);
  REQUIRE_FALSE(t.contains("agent.n.01"));
}

TEST_CASE("taxonomy: parents, ancestors and subtrees", "[activity][taxonomy]") {
  const act::Taxonomy& t = owned();
  const auto* pot = t.find("pot.n.01");
  REQUIRE(pot->parents.size() == 2);  // listed under two parents, one node
  const auto up = t.ancestors("pot.n.01");
  REQUIRE(up.back() == "entity.n.01");
  REQUIRE(std::find(up.begin(), up.end(), pot->parents[0]) != up.end());
  REQUIRE(std::find(up.begin(), up.end(), pot->parents[1]) != up.end());
  REQUIRE(t.is_a("cabinet.n.01", "entity.n.01"));
  REQUIRE(t.is_a("cabinet.n.01", "cabinet.n.01"));
  REQUIRE_FALSE(t.is_a("entity.n.01", "cabinet.n.01"));
  const auto cats = t.subtree_igibson_categories("cabinet.n.01");
  REQUIRE(std::find(cats.begin(), cats.end(), "top_cabinet") != cats.end());
  // Inner nodes carry the abilities all their descendants share.
  for (const auto& child : t.find("cabinet.n.01")->children)
    REQUIRE((t.abilities(child) & t.abilities("cabinet.n.01")) == t.abilities("cabinet.n.01"));
}

TEST_CASE("taxonomy: every category of the BEHAVIOR-100 activities but the agent is known",
          "[activity][taxonomy]") {
  for (const auto& f : act::find_bddl_files({lithe::test::behavior100("activities")})) {
    for (const auto& c : act::load_problem(f.file).categories()) {
      INFO(f.activity << ": " << c);
      REQUIRE((owned().contains(c) || c == "agent.n.01"));
    }
  }
}

TEST_CASE("taxonomy: hierarchy_all loads too and bad files are refused", "[activity][taxonomy]") {
  const act::Taxonomy all = act::Taxonomy::load(lithe::test::behavior100("hierarchy_all.json"));
  REQUIRE(all.size() == 1822);
  // The larger hierarchy annotates more: its cabinet is also burnable.
  REQUIRE(all.abilities("cabinet.n.01") ==
          (owned().abilities("cabinet.n.01") | LITHE_ABILITY_BURNABLE));
  REQUIRE_THROWS_WITH(act::Taxonomy::parse("{\"name\": ", "t.json"),
                      Catch::StartsWith("t.json: expected a JSON taxonomy"));
  REQUIRE_THROWS_WITH(
      act::Taxonomy::parse(R"({"name": "x", "abilities": {"flying": {}}})", "t.json"),
      "t.json: unknown ability 'flying' for 'x'");
  REQUIRE_THROWS_WITH(act::Taxonomy::parse(R"({"children": []})", "t.json"),
                      Catch::Contains("\"name\" string"));
  REQUIRE_THROWS_WITH(act::Taxonomy::load("/nonexistent.json"), Catch::Contains("cannot read"));
}
