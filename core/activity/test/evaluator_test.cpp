// The compiled evaluator against a straightforward recursive reference of upstream's evaluate()
// (condition_evaluation.py), on random states: every BEHAVIOR-100 activity, and random goals using
// every operator.
#include <catch2/catch.hpp>
#include <random>

#include "helpers.h"
#include "lithe/activity/catalog.h"
#include "lithe/activity/goal.h"

using lithe::ActivityData;
using lithe::Formula;
using lithe::Literal;
using lithe::Op;
using lithe::Predicate;
namespace act = lithe::activity;

namespace {

// Upstream's evaluate(), written the obvious way: recursion over the formula with a binding.
class Reference {
 public:
  Reference(const ActivityData& a, const act::AtomSet& state)
      : a_(a), state_(state), binding_(a.variables.size(), -1) {}

  bool eval(const Formula& f) {
    switch (f.op) {
      case Op::Atom:
        return state_(f.predicate, term(f.args[0]), f.arity == 2 ? term(f.args[1]) : -1);
      case Op::And: {
        bool all = true;
        for (const auto& c : f.children) all = eval(c) && all;
        return all;
      }
      case Op::Or: {
        bool any = false;
        for (const auto& c : f.children) any = eval(c) || any;
        return any;
      }
      case Op::Not:
        return !eval(f.children[0]);
      case Op::Imply:
        return !eval(f.children[0]) || eval(f.children[1]);
      case Op::ForAll:
      case Op::Exists:
      case Op::ForN: {
        int hits = 0, n = 0;
        for (int32_t obj : a_.objects_of(f.categories[0])) {
          binding_[static_cast<size_t>(f.vars[0])] = obj;
          hits += eval(f.children[0]);
          ++n;
        }
        if (f.op == Op::ForAll) return hits == n;
        if (f.op == Op::Exists) return hits > 0;
        return hits == f.count;
      }
      case Op::ForPairs:
      case Op::ForNPairs: {
        std::vector<std::vector<bool>> v;
        for (int32_t x : a_.objects_of(f.categories[0])) {
          v.emplace_back();
          for (int32_t y : a_.objects_of(f.categories[1])) {
            if (x == y) continue;
            binding_[static_cast<size_t>(f.vars[0])] = x;
            binding_[static_cast<size_t>(f.vars[1])] = y;
            v.back().push_back(eval(f.children[0]));
          }
        }
        const size_t cols = v[0].size();
        size_t rows_hit = 0, cols_hit = 0;
        for (const auto& row : v) rows_hit += std::find(row.begin(), row.end(), true) != row.end();
        for (size_t j = 0; j < cols; ++j) {
          bool any = false;
          for (const auto& row : v) any = any || row[j];
          cols_hit += any;
        }
        const size_t need =
            f.op == Op::ForPairs ? std::min(v.size(), cols) : static_cast<size_t>(f.count);
        return rows_hit >= need && cols_hit >= need;
      }
    }
    return false;
  }

 private:
  int32_t term(int32_t t) const {
    return lithe::is_variable_term(t) ? binding_[static_cast<size_t>(lithe::term_variable(t))] : t;
  }
  const ActivityData& a_;
  const act::AtomSet& state_;
  std::vector<int32_t> binding_;
};

// A random state over the atoms the goal reads: each holds with probability p.
act::AtomSet random_state(const act::GroundGoal& g, std::mt19937_64& rng, double p) {
  std::bernoulli_distribution coin(p);
  std::vector<Literal> atoms;
  for (const auto& atom : g.atoms())
    if (coin(rng)) atoms.push_back(atom);
  return act::AtomSet(atoms);
}

void agree(const ActivityData& a, std::mt19937_64& rng, int states) {
  const act::GroundGoal g = act::compile_goal(a);
  const auto conjuncts = a.conjuncts();
  REQUIRE(g.num_conjuncts() == conjuncts.size());
  for (int s = 0; s < states; ++s) {
    const act::AtomSet state = random_state(g, rng, s % 2 ? 0.5 : 0.85);
    bool all = true;
    std::vector<uint8_t> which;
    const int satisfied = g.satisfied_conjuncts(state, &which);
    int expected = 0;
    for (size_t c = 0; c < conjuncts.size(); ++c) {
      const bool ref = Reference(a, state).eval(*conjuncts[c]);
      REQUIRE(g.conjunct_holds(c, state) == ref);
      REQUIRE(static_cast<bool>(which[c]) == ref);
      all = all && ref;
      expected += ref;
    }
    REQUIRE(satisfied == expected);
    REQUIRE(g.holds(state) == all);
  }
}

// Random goals over three categories of 1, 2 and 3 objects, using every operator.
class RandomGoal {
 public:
  explicit RandomGoal(std::mt19937_64& rng) : rng_(rng) {}

  ActivityData make() {
    ActivityData a;
    a.name = "random";
    for (int c = 0; c < 3; ++c) {
      for (int k = 1; k <= c + 1; ++k) {
        lithe::ObjectInfo o;
        o.category = kCategories[c];
        o.name = o.category + "_" + std::to_string(k);
        a.objects.push_back(o);
      }
    }
    std::vector<Formula> conjuncts;
    for (int i = 0; i < 3; ++i) conjuncts.push_back(formula(a, {}, 3));
    a.goal = Formula::make(Op::And, std::move(conjuncts));
    return a;
  }

 private:
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

  int32_t term(const ActivityData& a, const std::vector<int32_t>& bound) {
    if (!bound.empty() && pick(3) > 0)
      return lithe::variable_term(bound[static_cast<size_t>(pick(static_cast<int>(bound.size())))]);
    return pick(static_cast<int>(a.objects.size()));
  }

  Formula formula(ActivityData& a, std::vector<int32_t> bound, int depth) {
    const int op = depth == 0 ? 0 : pick(10);
    auto var = [&]() {
      a.variables.push_back("?v" + std::to_string(a.variables.size()));
      const auto id = static_cast<int32_t>(a.variables.size() - 1);
      bound.push_back(id);
      return id;
    };
    auto cat = [&]() { return std::string(kCategories[pick(3)]); };
    switch (op) {
      case 0: {
        static constexpr Predicate kPreds[] = {Predicate::OnTop, Predicate::NextTo,
                                               Predicate::Dusty, Predicate::Open};
        const Predicate p = kPreds[pick(4)];
        const int32_t x = term(a, bound);
        return Formula::atom(p, x, lithe::predicate_arity(p) == 2 ? term(a, bound) : -1);
      }
      case 1:
      case 2: {
        std::vector<Formula> kids;
        for (int k = pick(3); k >= 0; --k) kids.push_back(formula(a, bound, depth - 1));
        return Formula::make(op == 1 ? Op::And : Op::Or, std::move(kids));
      }
      case 3:
        return Formula::negate(formula(a, bound, depth - 1));
      case 4: {
        std::vector<Formula> kids;
        kids.push_back(formula(a, bound, depth - 1));
        kids.push_back(formula(a, bound, depth - 1));
        return Formula::make(Op::Imply, std::move(kids));
      }
      case 5:
      case 6:
      case 7: {
        const std::string c = cat();
        const int32_t v = var();
        const Op q = op == 5 ? Op::ForAll : op == 6 ? Op::Exists : Op::ForN;
        return Formula::quantifier(q, v, c, formula(a, bound, depth - 1), pick(4));
      }
      default: {
        const std::string c0 = cat(), c1 = cat();
        const int32_t v0 = var(), v1 = var();
        const Op q = op == 8 ? Op::ForPairs : Op::ForNPairs;
        return Formula::pair_quantifier(q, v0, c0, v1, c1, formula(a, bound, depth - 1), pick(3));
      }
    }
  }

  static constexpr const char* kCategories[3] = {"sink.n.01", "bowl.n.01", "cup.n.01"};
  std::mt19937_64& rng_;
};

}  // namespace

TEST_CASE("evaluator: agrees with the reference on every BEHAVIOR-100 activity",
          "[activity][evaluator]") {
  std::mt19937_64 rng(7);
  for (const auto& f : act::find_bddl_files({lithe::test::behavior100("activities")})) {
    INFO(f.activity);
    agree(act::load_problem(f.file), rng, 200);
  }
}

TEST_CASE("evaluator: agrees with the reference on random goals with every operator",
          "[activity][evaluator]") {
  std::mt19937_64 rng(11);
  RandomGoal gen(rng);
  for (int i = 0; i < 400; ++i) {
    const ActivityData a = gen.make();
    INFO("goal " << i);
    act::validate_activity(a);
    agree(a, rng, 20);
  }
}

TEST_CASE("evaluator: literals and option counts follow their nots", "[activity][evaluator]") {
  const act::AtomSet state(std::vector<Literal>{{Predicate::Dusty, 0, -1, 0}});
  REQUIRE(act::literal_holds({Predicate::Dusty, 0, -1, 0}, state));
  REQUIRE_FALSE(act::literal_holds({Predicate::Dusty, 0, -1, 1}, state));
  REQUIRE(act::literal_holds({Predicate::Dusty, 0, -1, 2}, state));
  REQUIRE(act::literal_holds({Predicate::Dusty, 1, -1, 1}, state));
  // A duplicated literal counts twice, as in iGibson's potential.
  const std::vector<Literal> option{
      {Predicate::Dusty, 0, -1, 0}, {Predicate::Dusty, 0, -1, 0}, {Predicate::Open, 0, -1, 0}};
  REQUIRE(act::count_satisfied(option, state) == 2);
  REQUIRE(
      act::AtomSet::positive_init(
          lithe::test::parse(lithe::test::problem(
              "a.n.01_1 - a.n.01", "(dusty a.n.01_1) (not (open a.n.01_1))", "(dusty ?a.n.01_1)")))
          .size() == 1);
}

TEST_CASE("evaluator: each BEHAVIOR-100 activity's ground options, made true alone, reach the goal",
          "[activity][evaluator]") {
  // Options are DNF alternatives of the goal: the state holding exactly an option's positive
  // literals satisfies the goal (true of BEHAVIOR-100; forn over atoms shared between
  // instances would be an exception).
  for (const auto& f : act::find_bddl_files({lithe::test::behavior100("activities")})) {
    INFO(f.activity);
    ActivityData a = act::load_problem(f.file);
    act::complete_activity(a, nullptr);
    const act::GroundGoal goal = act::compile_goal(a);
    for (size_t i = 0; i < a.options.size(); ++i) {
      INFO("option " << i);
      std::vector<Literal> positive;
      for (const auto& l : a.options[i])
        if (l.negations % 2 == 0) positive.push_back(l.atom());
      const act::AtomSet state(positive);
      REQUIRE(act::count_satisfied(a.options[i], state) == static_cast<int>(a.options[i].size()));
      REQUIRE(goal.holds(state));
    }
  }
}
