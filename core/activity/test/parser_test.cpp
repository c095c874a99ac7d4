// The problem and domain parsers: upstream bddl's reading of a definition, with locations.
#include <catch2/catch.hpp>

#include "helpers.h"
#include "lithe/activity/catalog.h"
#include "lithe/activity/text.h"

using lithe::ActivityData;
using lithe::Formula;
using lithe::Op;
using lithe::Predicate;
using lithe::variable_term;
using lithe::test::parse;
using lithe::test::problem;
namespace act = lithe::activity;

TEST_CASE("parser: everything is lower-cased except the activity name", "[activity][parser]") {
  const ActivityData a = act::parse_problem(
      "(DEFINE (Problem Putting_Away_Halloween_0) (:DOMAIN iGibson)\n"
      " (:objects Bowl.N.01_1 - BOWL.n.01) (:init (DUSTY bowl.n.01_1))\n"
      " (:goal (and (not (Dusty ?BOWL.n.01_1)))))",
      "x.bddl", "Putting_Away_Halloween");
  REQUIRE(a.name == "Putting_Away_Halloween");
  REQUIRE(a.problem_name == "putting_away_halloween_0");
  REQUIRE(a.objects.size() == 1);
  REQUIRE(a.objects[0].name == "bowl.n.01_1");
  REQUIRE(a.objects[0].category == "bowl.n.01");
  REQUIRE(a.init[0] == lithe::Literal{Predicate::Dusty, 0, -1, 0});
  REQUIRE(a.source == "x.bddl");
}

TEST_CASE("parser: comments, tabs, section order and :requirements", "[activity][parser]") {
  const ActivityData a = parse(
      "; a comment (with parentheses\n(define\t(problem p_0) ; trailing comment )\n"
      "\t(:goal (and (dusty ?bowl.n.01_1)))\n (:requirements :strips)\n"
      " (:init)\n (:objects bowl.n.01_1 - bowl.n.01)\n (:domain igibson))");
  REQUIRE(a.problem_name == "p_0");
  REQUIRE(a.init.empty());
  REQUIRE(a.goal.children.size() == 1);
}

TEST_CASE("parser: :objects groups by category in upstream's scope order", "[activity][parser]") {
  // Untyped names go to "object", appended to an explicit object list where it stands.
  const ActivityData a =
      parse(problem("z - object bowl.n.01_1 bowl.n.01_2 - bowl.n.01 x y", "", "(and (dusty ?x))"));
  std::vector<std::string> names, categories;
  for (const auto& o : a.objects) {
    names.push_back(o.name);
    categories.push_back(o.category);
  }
  REQUIRE(names == std::vector<std::string>{"z", "x", "y", "bowl.n.01_1", "bowl.n.01_2"});
  REQUIRE(categories ==
          std::vector<std::string>{"object", "object", "object", "bowl.n.01", "bowl.n.01"});
  REQUIRE(a.categories() == std::vector<std::string>{"object", "bowl.n.01"});
}

TEST_CASE("parser: init literals, inroom rooms and negations", "[activity][parser]") {
  const ActivityData a = parse(problem(
      "rag.n.01_1 - rag.n.01 sink.n.01_1 - sink.n.01 floor.n.01_1 floor.n.01_2 - floor.n.01",
      "(inroom sink.n.01_1 kitchen) (not (soaked rag.n.01_1)) (inroom floor.n.01_2 living_room) "
      "(inroom floor.n.01_1 kitchen) (ontop rag.n.01_1 sink.n.01_1)",
      "(and (soaked ?rag.n.01_1))"));
  REQUIRE(a.rooms == std::vector<std::string>{"kitchen", "living_room"});
  REQUIRE(a.init.size() == 5);
  REQUIRE(a.init[0] == lithe::Literal{Predicate::InRoom, 1, 0, 0});
  REQUIRE(a.init[1] == lithe::Literal{Predicate::Soaked, 0, -1, 1});
  REQUIRE(a.init[4] == lithe::Literal{Predicate::OnTop, 0, 1, 0});
  REQUIRE(a.objects[1].room == 0);
  REQUIRE(a.objects[2].room == 0);
  REQUIRE(a.objects[3].room == 1);
  REQUIRE_FALSE(a.objects[0].fixed());
  REQUIRE(act::literal_sexpr(a, a.init[1]) == "(not (soaked rag.n.01_1))");
  REQUIRE(act::literal_sexpr(a, a.init[2]) == "(inroom floor.n.01_2 living_room)");
}

TEST_CASE("parser: goal terms name the innermost binding, else an instance", "[activity][parser]") {
  ActivityData a = parse(problem(
      "bowl.n.01_1 bowl.n.01_2 - bowl.n.01 table.n.02_1 - table.n.02", "",
      "(and (forall (?x - bowl.n.01) (and (exists (?x - table.n.02) (dusty ?x)) (stained ?x)))"
      " (ontop bowl.n.01_1 ?table.n.02_1)"
      " (forall (?bowl.n.01_1 - bowl.n.01) (dusty ?bowl.n.01_1)))"));
  REQUIRE(a.variables == std::vector<std::string>{"?x", "?x", "?bowl.n.01_1"});
  const Formula& outer = a.goal.children[0];
  REQUIRE(outer.op == Op::ForAll);
  REQUIRE(outer.vars[0] == 0);
  REQUIRE(outer.categories[0] == "bowl.n.01");
  const Formula& inner = outer.children[0].children[0];
  REQUIRE(inner.op == Op::Exists);
  REQUIRE(inner.children[0].args[0] == variable_term(1));              // the inner ?x
  REQUIRE(outer.children[0].children[1].args[0] == variable_term(0));  // the outer ?x again
  // A term without '?' is read like one with it (upstream strips the '?').
  REQUIRE(a.goal.children[1] == Formula::atom(Predicate::OnTop, 0, 2));
  // A variable named like an instance shadows it inside its quantifier.
  REQUIRE(a.goal.children[2].children[0].args[0] == variable_term(2));
  act::complete_activity(a, nullptr);
  REQUIRE(a.options[0].size() == 2 * 2 + 1 + 2);
}

TEST_CASE("parser: formulas keep their source locations", "[activity][parser]") {
  const ActivityData a =
      parse(problem("bowl.n.01_1 - bowl.n.01", "", "(and\n   (not\n      (dusty ?bowl.n.01_1)))"));
  // problem() puts the goal formula on line 4 at column 9.
  REQUIRE(a.goal.line == 4);
  REQUIRE(a.goal.column == 9);
  REQUIRE(a.goal.children[0].line == 5);
  REQUIRE(a.goal.children[0].column == 4);
  REQUIRE(a.goal.children[0].children[0].line == 6);
  REQUIRE(a.goal.children[0].children[0].column == 7);
  const act::ProblemAst ast = act::parse_problem_ast(
      act::read_sexpr(
          problem("bowl.n.01_1 - bowl.n.01", "(dusty bowl.n.01_1)", "(dusty ?bowl.n.01_1)"),
          "t.bddl"),
      "t.bddl");
  REQUIRE(ast.objects[0].where.line == 2);
  REQUIRE(ast.objects[0].where.column == 12);
  REQUIRE(ast.init[0].where.column == 9);
  REQUIRE(ast.goal.op == Op::Atom);
}

TEST_CASE("parser: the domain file, with all its predicates", "[activity][parser]") {
  const act::DomainAst d = act::load_domain(lithe::test::behavior100("domain_igibson.bddl"));
  REQUIRE(d.name == "igibson");
  REQUIRE(d.requirements == std::vector<std::string>{":strips", ":adl"});
  REQUIRE(d.predicates.size() == 17);  // upstream's parser keeps only the first
  REQUIRE(d.predicates[0].name == "inside");
  REQUIRE(d.predicates[0].parameters == std::vector<std::string>{"?obj1", "?obj2"});
  for (const auto& p : d.predicates) {
    INFO(p.name);
    const auto known = lithe::predicate_from_name(p.name);
    REQUIRE(known);
    REQUIRE(lithe::predicate_arity(*known) == static_cast<int>(p.parameters.size()));
  }
  REQUIRE_THROWS_WITH(act::parse_domain(problem("a - b", "", "(dusty ?a)"), "p.bddl"),
                      "p.bddl:1:9: expected (domain NAME), found '(problem ...)': this is a "
                      "problem definition, not a domain");
}

TEST_CASE("parser: every BEHAVIOR-100 activity parses, with its folder's name",
          "[activity][parser]") {
  const auto files = act::find_bddl_files({lithe::test::behavior100("activities")});
  REQUIRE(files.size() == 100);
  for (const auto& f : files) {
    const ActivityData a = act::load_problem(f.file);
    REQUIRE(a.name == f.activity);
    REQUIRE(a.agent() >= 0);
    REQUIRE(a.source == f.file.string());
  }
}
