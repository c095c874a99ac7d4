// Upstream bddl 1.0.1's semantics, one quirk at a time, on hand-written definitions
// (docs/bddl.md, shared/research/bddl.md sections 5-6).
#include <catch2/catch.hpp>

#include "helpers.h"
#include "lithe/activity/errors.h"
#include "lithe/activity/goal.h"
#include "lithe/activity/grounding.h"
#include "lithe/activity/pairs_check.h"
#include "lithe/activity/text.h"

using lithe::ActivityData;
using lithe::Literal;
using lithe::Predicate;
using lithe::test::complete;
using lithe::test::problem;
namespace act = lithe::activity;
using Tuples = std::vector<std::vector<size_t>>;

namespace {

// The options as s-expressions.
std::vector<std::vector<std::string>> options(const ActivityData& a) {
  std::vector<std::vector<std::string>> out;
  for (const auto& o : a.options) {
    out.emplace_back();
    for (const auto& l : o) out.back().push_back(act::literal_sexpr(a, l));
  }
  return out;
}

// The state where exactly these atoms hold, written "(pred a [b])" with instance names: parsed
// as the :init of a problem with the same objects, hence the same indices.
act::AtomSet state(const ActivityData& a, const std::vector<std::string>& atoms) {
  std::string init;
  for (const auto& atom : atoms) init += atom + " ";
  const ActivityData parsed = lithe::test::parse(
      problem(act::objects_sexpr(a), init, "(dusty ?" + a.objects[0].name + ")"));
  return act::AtomSet(parsed.init);
}

bool holds(const ActivityData& a, const std::vector<std::string>& atoms) {
  return act::compile_goal(a).holds(state(a, atoms));
}

const std::string kBowls = "bowl.n.01_1 bowl.n.01_2 bowl.n.01_3 - bowl.n.01 ";
const std::string kTables = "table.n.02_1 table.n.02_2 table.n.02_3 - table.n.02 ";

// Two bowls and three tables under (<quantifier> (?bowl.n.01 - bowl.n.01) (?table.n.02 -
// table.n.02) (ontop ?bowl.n.01 ?table.n.02)), e.g. quantifier "forpairs" or "fornpairs (1)".
ActivityData bowls_on_tables(const std::string& quantifier) {
  return complete(problem("bowl.n.01_1 bowl.n.01_2 - bowl.n.01 " + kTables, "",
                          "(and (" + quantifier +
                              " (?bowl.n.01 - bowl.n.01) (?table.n.02 - table.n.02) "
                              "(ontop ?bowl.n.01 ?table.n.02)))"));
}

// Three bowls, three tables, (forpairs (?bowl.n.01 - bowl.n.01) (?table.n.02 - table.n.02)
// (ontop ?bowl.n.01 ?table.n.02)).
ActivityData three_bowls_three_tables() {
  return complete(problem(kBowls + kTables, "",
                          "(and (forpairs (?bowl.n.01 - bowl.n.01) (?table.n.02 - table.n.02) "
                          "(ontop ?bowl.n.01 ?table.n.02)))"));
}

// "(ontop bowl.n.01_<b> table.n.02_<t>)".
std::string on(int b, int t) {
  return "(ontop bowl.n.01_" + std::to_string(b) + " table.n.02_" + std::to_string(t) + ")";
}

}  // namespace

TEST_CASE("truncated_product: budget consumed by out-of-range tuples (bddl.md 6.1)",
          "[activity][semantics]") {
  REQUIRE(act::truncated_product({2, 2, 2, 2, 2}).tuples.size() == 16);
  REQUIRE(act::truncated_product({3, 3, 3}).tuples.size() == 17);
  const auto two_of_four = act::truncated_product({4, 4}).tuples;
  REQUIRE(two_of_four.size() == 15);
  REQUIRE(std::find(two_of_four.begin(), two_of_four.end(), std::vector<size_t>{3, 3}) ==
          two_of_four.end());  // the all-max tuple is lost
  REQUIRE(
      act::truncated_product({2, 2, 2}).tuples ==
      Tuples{
          {0, 0, 0}, {0, 0, 1}, {0, 1, 0}, {1, 0, 0}, {0, 1, 1}, {1, 0, 1}, {1, 1, 0}, {1, 1, 1}});
  // Breadth-first by index sum, then the all-max tuple.
  REQUIRE(act::truncated_product({3, 1}).tuples == Tuples{{0, 0}, {1, 0}, {2, 0}});
  REQUIRE(act::truncated_product({}).tuples == Tuples{{}});
  REQUIRE(act::truncated_product({5}, 3).tuples == Tuples{{0}, {1}, {2}});
  // An empty sequence: upstream's final lookup raises, unless the budget ran out first.
  REQUIRE(act::truncated_product({2, 0}).raises);
  REQUIRE(act::truncated_product({2, 0}).tuples.empty());
  REQUIRE_FALSE(act::truncated_product({30, 0}).raises);
}

TEST_CASE("truncated_permutations: the first 10 in itertools order", "[activity][semantics]") {
  REQUIRE(act::truncated_permutations(4, 2) ==
          Tuples{{0, 1}, {0, 2}, {0, 3}, {1, 0}, {1, 2}, {1, 3}, {2, 0}, {2, 1}, {2, 3}, {3, 0}});
  REQUIRE(act::truncated_permutations(3, 3).size() == 6);
  REQUIRE(act::truncated_permutations(2, 3).empty());
  REQUIRE(act::truncated_permutations(3, 0) == Tuples{{}});
  REQUIRE(act::truncated_permutations(0, 0) == Tuples{{}});
}

TEST_CASE("forall: truncated_product of the instances' options", "[activity][semantics]") {
  const auto goal = [](const std::string& bowls) {
    return problem(bowls + "table.n.02_1 table.n.02_2 - table.n.02", "",
                   "(and (forall (?bowl.n.01 - bowl.n.01) (or (ontop ?bowl.n.01 ?table.n.02_1) "
                   "(ontop ?bowl.n.01 ?table.n.02_2))))");
  };
  const ActivityData three = complete(goal(kBowls));
  REQUIRE(three.options.size() == 8);
  REQUIRE(options(three)[3] == std::vector<std::string>{"(ontop bowl.n.01_1 table.n.02_2)",
                                                        "(ontop bowl.n.01_2 table.n.02_1)",
                                                        "(ontop bowl.n.01_3 table.n.02_1)"});
  const ActivityData five =
      complete(goal("bowl.n.01_1 bowl.n.01_2 bowl.n.01_3 bowl.n.01_4 bowl.n.01_5 - bowl.n.01 "));
  REQUIRE(five.options.size() == 16);  // not 20, not 32
}

TEST_CASE("forn: exactly N, and every N-combination as an option", "[activity][semantics]") {
  const ActivityData a = complete(problem(
      "candle.n.01_1 candle.n.01_2 candle.n.01_3 - candle.n.01 table.n.02_1 - table.n.02", "",
      "(and (forn (2) (?candle.n.01 - candle.n.01) (ontop ?candle.n.01 ?table.n.02_1)))"));
  const std::string c1 = "(ontop candle.n.01_1 table.n.02_1)",
                    c2 = "(ontop candle.n.01_2 table.n.02_1)",
                    c3 = "(ontop candle.n.01_3 table.n.02_1)";
  REQUIRE(holds(a, {c1, c2}));
  REQUIRE(holds(a, {c2, c3}));
  REQUIRE_FALSE(holds(a, {c1, c2, c3}));  // three is not exactly two
  REQUIRE_FALSE(holds(a, {c3}));
  REQUIRE(options(a) == std::vector<std::vector<std::string>>{{c1, c2}, {c1, c3}, {c2, c3}});
}

TEST_CASE("forpairs: the row/column cover test, not a matching", "[activity][semantics]") {
  const ActivityData a = three_bowls_three_tables();
  // Bowl 1 on every table, bowls 2 and 3 on table 1: every row and column covered, though no
  // one-to-one assignment exists.
  REQUIRE(holds(a, {on(1, 1), on(1, 2), on(1, 3), on(2, 1), on(3, 1)}));
  REQUIRE_FALSE(holds(a, {on(1, 1), on(2, 1), on(3, 1)}));  // one column
  REQUIRE(holds(a, {on(1, 2), on(2, 3), on(3, 1)}));
  REQUIRE_FALSE(holds(a, {on(1, 2), on(2, 3)}));  // two rows of three
}

TEST_CASE("forpairs grounding: identity on the smaller side, 10 permutations of the larger",
          "[activity][semantics]") {
  const ActivityData a = bowls_on_tables("forpairs");
  REQUIRE(options(a) ==
          std::vector<std::vector<std::string>>{
              {"(ontop bowl.n.01_1 table.n.02_1)", "(ontop bowl.n.01_2 table.n.02_2)"},
              {"(ontop bowl.n.01_1 table.n.02_1)", "(ontop bowl.n.01_2 table.n.02_3)"},
              {"(ontop bowl.n.01_1 table.n.02_2)", "(ontop bowl.n.01_2 table.n.02_1)"},
              {"(ontop bowl.n.01_1 table.n.02_2)", "(ontop bowl.n.01_2 table.n.02_3)"},
              {"(ontop bowl.n.01_1 table.n.02_3)", "(ontop bowl.n.01_2 table.n.02_1)"},
              {"(ontop bowl.n.01_1 table.n.02_3)", "(ontop bowl.n.01_2 table.n.02_2)"}});
  // Two 4x4 forpairs: 10 options each (not 4! = 24), 100 in the top-level product.
  const std::string four =
      "bowl.n.01_1 bowl.n.01_2 bowl.n.01_3 bowl.n.01_4 - bowl.n.01 "
      "box.n.01_1 box.n.01_2 box.n.01_3 box.n.01_4 - box.n.01";
  const std::string pairs = "(forpairs (?bowl.n.01 - bowl.n.01) (?box.n.01 - box.n.01) ";
  const ActivityData b = complete(problem(four, "",
                                          "(and " + pairs + "(inside ?bowl.n.01 ?box.n.01)) " +
                                              pairs + "(nextto ?bowl.n.01 ?box.n.01)))"));
  REQUIRE(b.options.size() == 100);
}

TEST_CASE("forpairs over one category: self-pairs skipped, columns are positions",
          "[activity][semantics]") {
  const ActivityData a = complete(
      problem(kBowls, "",
              "(and (forpairs (?bowl.n.01 - bowl.n.01) (?x - bowl.n.01) (nextto ?bowl.n.01 ?x)))"));
  // Rows hold the other two bowls in order: row 1 = (2, 3), row 2 = (1, 3), row 3 = (1, 2).
  REQUIRE(options(a)[0] == std::vector<std::string>{"(nextto bowl.n.01_1 bowl.n.01_2)",
                                                    "(nextto bowl.n.01_2 bowl.n.01_3)"});
  REQUIRE(options(a)[1] == std::vector<std::string>{"(nextto bowl.n.01_1 bowl.n.01_2)",
                                                    "(nextto bowl.n.01_3 bowl.n.01_2)"});
  const std::string n12 = "(nextto bowl.n.01_1 bowl.n.01_2)",
                    n21 = "(nextto bowl.n.01_2 bowl.n.01_1)",
                    n13 = "(nextto bowl.n.01_1 bowl.n.01_3)";
  REQUIRE_FALSE(holds(a, {n12}));
  // Two rows, but both hits sit in column position 0.
  REQUIRE_FALSE(holds(a, {n12, n21}));
  REQUIRE(holds(a, {n13, n21}));
}

TEST_CASE("fornpairs: N rows and columns, N identity rows with 10 column permutations",
          "[activity][semantics]") {
  const ActivityData a = bowls_on_tables("fornpairs (1)");
  REQUIRE(options(a) ==
          std::vector<std::vector<std::string>>{{"(ontop bowl.n.01_1 table.n.02_1)"},
                                                {"(ontop bowl.n.01_1 table.n.02_2)"},
                                                {"(ontop bowl.n.01_1 table.n.02_3)"}});
  REQUIRE(holds(a, {"(ontop bowl.n.01_2 table.n.02_3)"}));
  REQUIRE_FALSE(holds(a, {}));
}

TEST_CASE("not: De Morgan over options, nested nots kept", "[activity][semantics]") {
  const std::string bowls = "bowl.n.01_1 bowl.n.01_2 - bowl.n.01";
  const ActivityData de_morgan =
      complete(problem(bowls, "", "(and (not (and (dusty ?bowl.n.01_1) (stained ?bowl.n.01_1))))"));
  REQUIRE(options(de_morgan) ==
          std::vector<std::vector<std::string>>{{"(not (dusty bowl.n.01_1))"},
                                                {"(not (stained bowl.n.01_1))"}});
  const ActivityData over_or =
      complete(problem(bowls, "", "(and (not (or (dusty ?bowl.n.01_1) (stained ?bowl.n.01_2))))"));
  REQUIRE(options(over_or) == std::vector<std::vector<std::string>>{
                                  {"(not (dusty bowl.n.01_1))", "(not (stained bowl.n.01_2))"}});
  const ActivityData twice = complete(problem(bowls, "", "(and (not (not (dusty ?bowl.n.01_1))))"));
  REQUIRE(options(twice) ==
          std::vector<std::vector<std::string>>{{"(not (not (dusty bowl.n.01_1)))"}});
  REQUIRE(twice.options[0][0].negations == 2);
  REQUIRE(holds(twice, {"(dusty bowl.n.01_1)"}));
  REQUIRE_FALSE(holds(twice, {}));
}

TEST_CASE("imply: the options of (not a), then those of b", "[activity][semantics]") {
  const ActivityData a = complete(problem(
      "bowl.n.01_1 - bowl.n.01", "", "(and (imply (dusty ?bowl.n.01_1) (stained ?bowl.n.01_1)))"));
  REQUIRE(options(a) == std::vector<std::vector<std::string>>{{"(not (dusty bowl.n.01_1))"},
                                                              {"(stained bowl.n.01_1)"}});
  REQUIRE(holds(a, {}));
  REQUIRE_FALSE(holds(a, {"(dusty bowl.n.01_1)"}));
  REQUIRE(holds(a, {"(dusty bowl.n.01_1)", "(stained bowl.n.01_1)"}));
}

TEST_CASE("top level: only x / (not x) dropped, duplicates kept, stable sort by length",
          "[activity][semantics]") {
  const std::string bowls = "bowl.n.01_1 bowl.n.01_2 - bowl.n.01";
  const ActivityData dup = complete(
      problem(bowls, "",
              "(and (dusty ?bowl.n.01_1) (or (dusty ?bowl.n.01_1) (not (dusty ?bowl.n.01_1))))"));
  REQUIRE(options(dup) ==
          std::vector<std::vector<std::string>>{{"(dusty bowl.n.01_1)", "(dusty bowl.n.01_1)"}});
  // (not x) contradicts (not (not x)); x does not.
  const ActivityData deeper = complete(problem(bowls, "",
                                               "(and (not (dusty ?bowl.n.01_1)) (or (not (not "
                                               "(dusty ?bowl.n.01_1))) (stained ?bowl.n.01_1)))"));
  REQUIRE(options(deeper) == std::vector<std::vector<std::string>>{
                                 {"(not (dusty bowl.n.01_1))", "(stained bowl.n.01_1)"}});
  const ActivityData kept =
      complete(problem(bowls, "", "(and (dusty ?bowl.n.01_1) (not (not (dusty ?bowl.n.01_1))))"));
  REQUIRE(kept.options.size() == 1);
  REQUIRE(act::contradicts({Predicate::Dusty, 0, -1, 1}, {Predicate::Dusty, 0, -1, 0}));
  REQUIRE_FALSE(act::contradicts({Predicate::Dusty, 0, -1, 2}, {Predicate::Dusty, 0, -1, 0}));
  REQUIRE_FALSE(act::contradicts({Predicate::Dusty, 0, -1, 1}, {Predicate::Dusty, 1, -1, 0}));

  const ActivityData sorted =
      complete(problem(bowls, "",
                       "(or (and (dusty ?bowl.n.01_1) (stained ?bowl.n.01_1)) (dusty ?bowl.n.01_2) "
                       "(and (stained ?bowl.n.01_2) (open ?bowl.n.01_2)) (stained ?bowl.n.01_1))"));
  REQUIRE(sorted.conjuncts().size() == 1);  // not a top-level and: the whole goal
  REQUIRE(options(sorted) ==
          std::vector<std::vector<std::string>>{{"(dusty bowl.n.01_2)"},
                                                {"(stained bowl.n.01_1)"},
                                                {"(dusty bowl.n.01_1)", "(stained bowl.n.01_1)"},
                                                {"(stained bowl.n.01_2)", "(open bowl.n.01_2)"}});
}

TEST_CASE("quantifiers range over exactly the declared category", "[activity][semantics]") {
  const ActivityData a =
      complete(problem("cup.n.01_1 - cup.n.01 mug.n.04_1 - mug.n.04", "",
                       "(and (forall (?cup.n.01 - cup.n.01) (dusty ?cup.n.01)))"));
  REQUIRE(options(a) == std::vector<std::vector<std::string>>{{"(dusty cup.n.01_1)"}});
  REQUIRE(holds(a, {"(dusty cup.n.01_1)"}));
}

TEST_CASE("exists: options of every instance, evaluation any", "[activity][semantics]") {
  const ActivityData a =
      complete(problem(kBowls, "", "(and (exists (?bowl.n.01 - bowl.n.01) (dusty ?bowl.n.01)))"));
  REQUIRE(a.options.size() == 3);
  REQUIRE(holds(a, {"(dusty bowl.n.01_3)"}));
  REQUIRE_FALSE(holds(a, {}));
}

TEST_CASE("the option cap: lithe refuses where upstream would enumerate everything",
          "[activity][semantics]") {
  const std::string bowls =
      "bowl.n.01_1 bowl.n.01_2 bowl.n.01_3 bowl.n.01_4 bowl.n.01_5 - bowl.n.01";
  std::string five = "(or";
  for (int i = 1; i <= 5; ++i) five += " (dusty ?bowl.n.01_" + std::to_string(i) + ")";
  five += ")";
  const std::string text = problem(bowls, "", "(and " + five + " " + five + " " + five + ")");
  act::CompleteOptions capped;
  capped.limits.max_options = 100;
  REQUIRE_THROWS_AS(complete(text, capped), act::LimitError);
  REQUIRE_THROWS_WITH(complete(text, capped),
                      "test.bddl:4:9: the goal's top-level product has 125 ground goal options, "
                      "above lithe's cap of 100 (GroundingLimits::max_options, parameter "
                      "'option_cap'); upstream bddl would enumerate them all");
  capped.limits.max_options = 125;
  REQUIRE(complete(text, capped).options.size() == 125);

  // forn's combinations are counted before they are built: C(20, 10) = 184756.
  std::string twenty;
  for (int i = 1; i <= 20; ++i) twenty += "bowl.n.01_" + std::to_string(i) + " ";
  REQUIRE_THROWS_WITH(
      complete(problem(twenty + "- bowl.n.01", "",
                       "(and (forn (10) (?bowl.n.01 - bowl.n.01) (dusty ?bowl.n.01)))")),
      Catch::Contains("this (forn ...) has 184756 ground goal options"));
}

TEST_CASE("the expanded goal is bounded too", "[activity][semantics]") {
  std::string many;
  for (int i = 1; i <= 40; ++i) many += "bowl.n.01_" + std::to_string(i) + " ";
  const ActivityData a = lithe::test::parse(
      problem(many + "- bowl.n.01", "",
              "(and (forall (?a - bowl.n.01) (forall (?b - bowl.n.01) (forall (?c - bowl.n.01) "
              "(nextto ?a ?b)))))"));
  REQUIRE_THROWS_AS(act::compile_goal(a, 10000), act::LimitError);
  REQUIRE(act::compile_goal(a).atoms().size() == 1600);
}

TEST_CASE("forpairs under PairsSemantics::Matching: disjoint pairs, not a cover",
          "[activity][semantics]") {
  const ActivityData a = three_bowls_three_tables();
  const act::GroundGoal matching = act::compile_goal(a, act::PairsSemantics::Matching);
  auto matches = [&](const std::vector<std::string>& atoms) {
    return matching.holds(state(a, atoms));
  };
  const std::vector<std::string> cover = {on(1, 1), on(1, 2), on(1, 3), on(2, 1), on(3, 1)};
  REQUIRE(holds(a, cover));
  CHECK_FALSE(matches(cover));  // at most two disjoint pairs
  CHECK(matches({on(1, 2), on(2, 3), on(3, 1)}));
  CHECK(matches({on(1, 2), on(2, 3), on(3, 1), on(1, 1), on(2, 1)}));
  CHECK_FALSE(matches({on(1, 2), on(2, 3)}));
  // The augmenting path: 1-1 taken first must be undone for 3, which only fits table 1.
  CHECK(matches({on(1, 1), on(1, 2), on(2, 2), on(2, 3), on(3, 1)}));
  CHECK(act::compile_goal(a).pairs_semantics() == act::PairsSemantics::Cover);
  CHECK(act::pairs_semantics_from_name("matching") == act::PairsSemantics::Matching);
  CHECK_THROWS_WITH(act::pairs_semantics_from_name("strict"),
                    Catch::Contains("upstream, matching"));
}

TEST_CASE("matching over one category pairs objects, not positions", "[activity][semantics]") {
  const ActivityData a = complete(
      problem(kBowls, "",
              "(and (forpairs (?bowl.n.01 - bowl.n.01) (?x - bowl.n.01) (nextto ?bowl.n.01 ?x)))"));
  const std::string n12 = "(nextto bowl.n.01_1 bowl.n.01_2)",
                    n21 = "(nextto bowl.n.01_2 bowl.n.01_1)";
  const act::GroundGoal matching = act::compile_goal(a, act::PairsSemantics::Matching);
  // Upstream refuses it (both hits in column position 0); two disjoint pairs exist.
  REQUIRE_FALSE(holds(a, {n12, n21}));
  CHECK(matching.holds(state(a, {n12, n21})));
  CHECK_FALSE(matching.holds(state(a, {n12})));
}

TEST_CASE("pairs_disagreements lists quantifiers with L >= 3, with a state showing it",
          "[activity][semantics]") {
  const auto goal = [](const std::string& bowls) {
    return complete(problem(bowls + kTables, "",
                            "(and (ontop bowl.n.01_1 table.n.02_1) (forpairs (?bowl.n.01 - "
                            "bowl.n.01) (?table.n.02 - table.n.02) (ontop ?bowl.n.01 "
                            "?table.n.02)))"));
  };
  const ActivityData three = goal(kBowls);
  const auto found = act::pairs_disagreements(three);
  REQUIRE(found.size() == 1);
  CHECK(found[0].conjunct == 1);
  CHECK(found[0].threshold == 3);
  REQUIRE(found[0].state.size() == 4);
  CHECK(found[0].upstream_holds);
  CHECK_FALSE(found[0].matching_holds);
  const act::AtomSet s(found[0].state);
  CHECK(act::compile_goal(three).conjunct_holds(1, s));
  CHECK_FALSE(act::compile_goal(three, act::PairsSemantics::Matching).conjunct_holds(1, s));
  // Two bowls: L = 2, where a cover is always a matching.
  CHECK(act::pairs_disagreements(goal("bowl.n.01_1 bowl.n.01_2 - bowl.n.01 ")).empty());
}
