// Texts in the paper's style, readable names, and the s-expression spellings.
#include <catch2/catch.hpp>

#include "helpers.h"
#include "lithe/activity/catalog.h"
#include "lithe/activity/text.h"

using lithe::ActivityData;
using lithe::Fact;
using lithe::Literal;
using lithe::Predicate;
using lithe::test::complete;
using lithe::test::problem;
namespace act = lithe::activity;

namespace {
ActivityData shared_activity(const std::string& name) {
  ActivityData a =
      act::load_problem(lithe::test::behavior100("activities/" + name + "/problem0.bddl"));
  act::complete_activity(a, nullptr);
  return a;
}
}  // namespace

TEST_CASE("text: display names drop the synset's sense", "[activity][text]") {
  REQUIRE(act::display_name("cabinet.n.01_1", "cabinet.n.01") == "cabinet_1");
  REQUIRE(act::display_name("vegetable_oil.n.01_2", "vegetable_oil.n.01") == "vegetable_oil_2");
  REQUIRE(act::display_name("cabinet.n.01", "cabinet.n.01") == "cabinet");
  REQUIRE(act::display_name("bowl.n.01_1", "cup.n.01") == "bowl_n_01_1");
  REQUIRE(act::display_name("x", "object") == "x");

  // Two senses of one word in an activity keep the sense; names given are kept.
  ActivityData a = lithe::test::parse(
      problem("food.n.01_1 - food.n.01 food.n.02_1 - food.n.02 bowl.n.01_1 bowl.n.01_2 - bowl.n.01",
              "", "(dusty ?bowl.n.01_1)"));
  a.objects[3].display_name = "blue_bowl";
  act::fill_display_names(a);
  std::vector<std::string> shown;
  for (const auto& o : a.objects) shown.push_back(o.display_name);
  REQUIRE(shown == std::vector<std::string>{"food_n01_1", "food_n02_1", "bowl_1", "blue_bowl"});
  a.objects[0].display_name = "blue_bowl";
  REQUIRE_THROWS_WITH(act::fill_display_names(a), Catch::Contains("'blue_bowl' is given to two"));
}

TEST_CASE("text: names are the same in every BEHAVIOR-100 activity", "[activity][text]") {
  for (const auto& f : act::find_bddl_files({lithe::test::behavior100("activities")})) {
    ActivityData a = act::load_problem(f.file);
    act::fill_display_names(a);
    for (const auto& o : a.objects)
      REQUIRE(o.display_name == act::display_name(o.name, o.category));
  }
}

TEST_CASE("text: facts render as Fig. 1 sentences", "[activity][text]") {
  const std::vector<std::string> names{"top_cabinet_47", "cup_1", "countertop_26"};
  const std::vector<Fact> facts{
      {Predicate::Dusty, 0, -1},        {Predicate::NextTo, 0, 1},
      {Predicate::OnTop, 1, 2},         {Predicate::InReachOfRobot, 2, -1},
      {Predicate::InFovOfRobot, 2, -1}, {Predicate::ToggledOn, 2, -1}};
  REQUIRE(act::render_facts(facts, names) ==
          "top_cabinet_47 is dusty. top_cabinet_47 is next to cup_1. cup_1 is on top of "
          "countertop_26. countertop_26 is in reach of robot. countertop_26 is in field of view "
          "of robot. countertop_26 is toggled on.");
  std::string out = "stale";
  act::render_facts(nullptr, 0, names, out);
  REQUIRE(out.empty());
  act::render_facts(facts.data(), 2, names, out);
  const auto capacity = out.capacity();
  act::render_facts(facts.data(), 2, names, out);  // reuses the buffer
  REQUIRE(out == "top_cabinet_47 is dusty. top_cabinet_47 is next to cup_1.");
  REQUIRE(out.capacity() == capacity);
  const std::vector<Fact> bad{{Predicate::Inside, 0, 3}};
  REQUIRE_THROWS_WITH(act::render_facts(bad, names), Catch::Contains("outside the 3 names"));
}

TEST_CASE("text: the goal of cleaning_kitchen_cupboard reads as the paper's Fig. 2",
          "[activity][text]") {
  const ActivityData a = shared_activity("cleaning_kitchen_cupboard");
  REQUIRE(a.goal_text ==
          "For every cabinet, the following is NOT true: the cabinet is dusty. "
          "For at least one cabinet, for every bowl, the bowl is inside the cabinet, and the "
          "following is NOT true: cup_1 is inside the cabinet. "
          "For at least one cabinet, for every cup, the cup is inside the cabinet, and the "
          "following is NOT true: bowl_1 is inside the cabinet.");
  REQUIRE(a.init_text.rfind("cabinet_1 is dusty. cabinet_2 is dusty. piece_of_cloth_1 is on top "
                            "of countertop_1.",
                            0) == 0);
  REQUIRE_THAT(a.init_text,
               Catch::EndsWith("countertop_1 is in the kitchen. agent_1 is on floor_1."));
  REQUIRE(a.description_text == a.init_text + "\n" + a.goal_text);
}

TEST_CASE("text: every operator's template", "[activity][text]") {
  const ActivityData a = complete(problem(
      "candle.n.01_1 candle.n.01_2 - candle.n.01 table.n.02_1 table.n.02_2 - table.n.02 "
      "living_room_floor.n.01_1 - living_room_floor.n.01",
      "(inroom table.n.02_1 living_room) (not (open table.n.02_2))",
      "(and (forn (1) (?candle.n.01 - candle.n.01) (ontop ?candle.n.01 ?table.n.02_1))"
      " (forpairs (?candle.n.01 - candle.n.01) (?table.n.02 - table.n.02) (nextto ?candle.n.01 "
      "?table.n.02))"
      " (fornpairs (1) (?candle.n.01 - candle.n.01) (?table.n.02 - table.n.02) (under "
      "?candle.n.01 ?table.n.02))"
      " (imply (open ?table.n.02_1) (toggled_on ?candle.n.01_1))"
      " (or (onfloor ?candle.n.01_2 ?living_room_floor.n.01_1) (touching ?candle.n.01_2 "
      "?candle.n.01_1))"
      " (exists (?table.n.02 - table.n.02) (not (not (stained ?table.n.02))))"
      " (sliced ?candle.n.01_1))"));
  REQUIRE(a.goal_text ==
          "For exactly 1 candle(s), the candle is on top of table_1. "
          "For pairs of candles and tables, the candle is next to the table. "
          "For exactly 1 pairs of candles and tables, the candle is under the table. "
          "If table_1 is open, then candle_1 is toggled on, but if not it doesn't matter. "
          "candle_2 is on living_room_floor_1, or candle_2 is touching candle_1, or any "
          "combination of these. "
          "For at least one table, the following is NOT true: the following is NOT true: the "
          "table is stained. "
          "candle_1 is sliced.");
  REQUIRE(a.init_text == "table_1 is in the living room. table_2 is not open.");
  REQUIRE(act::literal_sentence(a, Literal{Predicate::Dusty, 0, -1, 2}) ==
          "the following is NOT true: candle_1 is not dusty.");
}

TEST_CASE("text: problem_sexpr reads back as the same activity", "[activity][text]") {
  for (const auto& f : act::find_bddl_files({lithe::test::behavior100("activities")})) {
    INFO(f.activity);
    const ActivityData a = act::load_problem(f.file);
    const ActivityData back = act::parse_problem(act::problem_sexpr(a), "back.bddl", a.name);
    REQUIRE(back.problem_name == a.problem_name);
    REQUIRE(back.objects.size() == a.objects.size());
    for (size_t i = 0; i < a.objects.size(); ++i) {
      REQUIRE(back.objects[i].name == a.objects[i].name);
      REQUIRE(back.objects[i].category == a.objects[i].category);
      REQUIRE(back.objects[i].room == a.objects[i].room);
    }
    REQUIRE(back.rooms == a.rooms);
    REQUIRE(back.init == a.init);
    REQUIRE(back.goal == a.goal);
    REQUIRE(back.variables == a.variables);
  }
  const ActivityData a = lithe::test::parse(problem(
      "bowl.n.01_1 - bowl.n.01", "(dusty bowl.n.01_1)", "(forall (?b - bowl.n.01) (open ?b))"));
  REQUIRE(
      act::problem_sexpr(a) ==
      "(define (problem test_0)\n    (:domain igibson)\n    (:objects bowl.n.01_1 - bowl.n.01)\n"
      "    (:init\n        (dusty bowl.n.01_1))\n    (:goal (forall (?b - bowl.n.01) (open "
      "?b))))\n");
}
