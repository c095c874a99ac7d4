// Goal semantics: the one implementation of BDDL goal evaluation that every simulator calls,
// typically every step. Exactly upstream bddl 1.0.1 (condition_evaluation.py):
//  - forall / exists range over the objects declared with exactly the quantified category, in
//    declaration order (no subclasses);
//  - forn (N) holds when EXACTLY N instances satisfy the body (upstream's docs say "at least");
//  - forpairs / fornpairs build the matrix V[i][j] over the instances of category1 x
//    category2 (a pair of one object with itself is skipped, so with equal categories each
//    row has one entry fewer and columns are positions, not objects) and hold when at least L
//    rows and at least L columns contain a true entry, L = min(#rows, #entries of row 0) for
//    forpairs and L = N for fornpairs. A cover test, not a matching: a->x,y,z; b->x; c->x
//    passes with L = 3 though no three disjoint pairs exist (BEHAVIOR-1K #2333).
//    PairsSemantics::Matching (not upstream; off unless asked for) reads them as a one-to-one
//    pairing instead: at least L disjoint (row, column) pairs whose body holds, a maximum
//    bipartite matching. That is what the ground goal options (and so the reward) count.
//  - imply a b = (not a) or b.
//
// Usage: compile once per activity, then evaluate against any state through a callable
//   bool atom(lithe::Predicate p, int32_t a, int32_t b)   // activity object indices, b = -1
//                                                          // for unary predicates
//
//   const GroundGoal goal = compile_goal(activity);
//   bool done = goal.holds([&](Predicate p, int32_t a, int32_t b) { return world.test(p, a, b); });
//
// holds() walks a flat array with and/or short-circuits and never allocates; a typical
// BEHAVIOR goal takes ~10-100 ns plus the atom calls. A GroundGoal is immutable and safe to
// share between threads.
#ifndef LITHE_ACTIVITY_GOAL_H_
#define LITHE_ACTIVITY_GOAL_H_

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "lithe/sdk/activity.h"

namespace lithe::activity {

// How forpairs / fornpairs are read (above): upstream's cover test, or a bipartite matching.
enum class PairsSemantics : uint8_t { Cover, Matching };

// Most instances of either category of a forpairs / fornpairs under PairsSemantics::Matching.
constexpr uint32_t kMaxMatchingSide = 64;

class GroundGoal {
 public:
  enum class Kind : uint8_t {
    Atom,     // atom(predicate, a, b)
    NotAtom,  // !atom(predicate, a, b)
    And,      // every child (forall; true with no children)
    Or,       // some child (exists, imply; false with no children)
    Not,      // !child
    Count,    // exactly `count` children (forn)
    Pairs,    // rows x cols children, row-major; the cover test (or matching) of size `count`
  };
  struct Node {
    Kind kind = Kind::And;
    Predicate predicate = Predicate::Inside;
    int32_t a = 0, b = -1;
    int32_t count = 0;
    uint32_t first = 0;  // index of the first child in child_index()
    uint32_t n = 0;      // number of children
    uint32_t rows = 0, cols = 0;
    bool same = false;  // Pairs over one category: row i's entries skip column object i
  };

  PairsSemantics pairs_semantics() const { return pairs_; }

  // True iff every top-level conjunct holds (the full goal; iGibson's success).
  template <class AtomFn>
  bool holds(AtomFn&& atom) const {
    for (uint32_t root : conjuncts_)
      if (!eval(root, atom)) return false;
    return true;
  }

  // The goal's top-level conjuncts (the children of a top-level and, else the whole goal).
  size_t num_conjuncts() const { return conjuncts_.size(); }
  template <class AtomFn>
  bool conjunct_holds(size_t i, AtomFn&& atom) const {
    return eval(conjuncts_[i], atom);
  }
  // How many conjuncts hold; if `which` is given it receives 1/0 per conjunct (upstream's
  // evaluate_state "satisfied" / "unsatisfied" lists).
  template <class AtomFn>
  int satisfied_conjuncts(AtomFn&& atom, std::vector<uint8_t>* which = nullptr) const {
    if (which) which->assign(conjuncts_.size(), 0);
    int n = 0;
    for (size_t i = 0; i < conjuncts_.size(); ++i) {
      const bool ok = eval(conjuncts_[i], atom);
      n += ok;
      if (which) (*which)[i] = ok;
    }
    return n;
  }

  // The expanded structure, for inspection and tests.
  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<uint32_t>& child_index() const { return children_; }
  const std::vector<uint32_t>& conjunct_roots() const { return conjuncts_; }
  // Every distinct ground atom the goal can read (negations stripped), sorted: what a
  // simulator must be able to decide.
  const std::vector<Literal>& atoms() const { return atoms_; }

 private:
  friend class GoalCompiler;

  template <class AtomFn>
  bool eval(uint32_t i, AtomFn& atom) const {
    const Node& n = nodes_[i];
    const uint32_t* kids = children_.data() + n.first;
    switch (n.kind) {
      case Kind::Atom:
        return static_cast<bool>(atom(n.predicate, n.a, n.b));
      case Kind::NotAtom:
        return !static_cast<bool>(atom(n.predicate, n.a, n.b));
      case Kind::And:
        for (uint32_t k = 0; k < n.n; ++k)
          if (!eval(kids[k], atom)) return false;
        return true;
      case Kind::Or:
        for (uint32_t k = 0; k < n.n; ++k)
          if (eval(kids[k], atom)) return true;
        return false;
      case Kind::Not:
        return !eval(kids[0], atom);
      case Kind::Count: {
        int32_t hits = 0;
        for (uint32_t k = 0; k < n.n; ++k) {
          hits += eval(kids[k], atom);
          const auto left = static_cast<int32_t>(n.n - k - 1);
          if (hits > n.count || hits + left < n.count) return false;
        }
        return hits == n.count;
      }
      case Kind::Pairs:
        return pairs_ == PairsSemantics::Cover ? cover(n, kids, atom) : matching(n, kids, atom);
    }
    return false;
  }

  // At least `count` rows with a true entry and at least `count` columns with one.
  template <class AtomFn>
  bool cover(const Node& n, const uint32_t* kids, AtomFn& atom) const {
    const auto need = static_cast<uint32_t>(n.count);
    return lines_hit(n.rows, n.cols, n.cols, 1, need, kids, atom) >= need &&
           lines_hit(n.cols, n.rows, 1, n.cols, need, kids, atom) >= need;
  }

  // A matching of at least `count` (row, column object) pairs whose entry holds (Kuhn's
  // augmenting paths over bit rows; both sides at most kMaxMatchingSide, checked at compile).
  template <class AtomFn>
  bool matching(const Node& n, const uint32_t* kids, AtomFn& atom) const {
    const auto need = static_cast<uint32_t>(n.count);
    if (need == 0) return true;
    uint64_t adj[kMaxMatchingSide] = {};
    for (uint32_t r = 0; r < n.rows; ++r)
      for (uint32_t e = 0; e < n.cols; ++e)
        if (eval(kids[r * n.cols + e], atom))
          adj[r] |= uint64_t{1} << (n.same && e >= r ? e + 1 : e);
    int32_t owner[kMaxMatchingSide + 1];
    for (int32_t& o : owner) o = -1;
    uint32_t size = 0;
    for (uint32_t r = 0; r < n.rows && size + (n.rows - r) >= need; ++r) {
      uint64_t seen = 0;
      if (augment(r, adj, owner, seen) && ++size >= need) return true;
    }
    return false;
  }
  static bool augment(uint32_t r, const uint64_t* adj, int32_t* owner, uint64_t& seen) {
    for (uint64_t free = adj[r] & ~seen; free; free = adj[r] & ~seen) {
      const int c = __builtin_ctzll(free);
      seen |= uint64_t{1} << c;
      if (owner[c] < 0 || augment(static_cast<uint32_t>(owner[c]), adj, owner, seen)) {
        owner[c] = static_cast<int32_t>(r);
        return true;
      }
    }
    return false;
  }

  // How many of `lines` lines (each `len` entries; entry (l, e) at kids[l * line_step +
  // e * entry_step]) hold a true entry, counting no further than `need`.
  template <class AtomFn>
  uint32_t lines_hit(uint32_t lines, uint32_t len, uint32_t line_step, uint32_t entry_step,
                     uint32_t need, const uint32_t* kids, AtomFn& atom) const {
    uint32_t hit = 0;
    for (uint32_t l = 0; l < lines && hit < need; ++l) {
      if (hit + (lines - l) < need) return hit;
      for (uint32_t e = 0; e < len; ++e) {
        if (eval(kids[l * line_step + e * entry_step], atom)) {
          ++hit;
          break;
        }
      }
    }
    return hit;
  }

  std::vector<Node> nodes_;
  std::vector<uint32_t> children_;
  std::vector<uint32_t> conjuncts_;
  std::vector<Literal> atoms_;
  PairsSemantics pairs_ = PairsSemantics::Cover;
};

// Default bound on the expanded goal's size (nodes). BEHAVIOR goals expand to < 1000.
constexpr size_t kDefaultMaxGoalNodes = size_t{1} << 20;

// Expands every quantifier over the declared instances. The activity must be structurally
// valid (validate_activity, complete.h). Throws LimitError if the expansion would exceed
// `max_nodes` nodes.
// Under PairsSemantics::Matching a forpairs / fornpairs over more than kMaxMatchingSide
// instances on a side is a LimitError.
GroundGoal compile_goal(const ActivityData& activity, size_t max_nodes = kDefaultMaxGoalNodes,
                        PairsSemantics pairs = PairsSemantics::Cover);
inline GroundGoal compile_goal(const ActivityData& activity, PairsSemantics pairs) {
  return compile_goal(activity, kDefaultMaxGoalNodes, pairs);
}

// "upstream" / "matching": the names a simulator's goal_semantics parameter takes.
PairsSemantics pairs_semantics_from_name(const std::string& name);

// One ground literal under its nots: atom(p, a, b), negated when `negations` is odd.
template <class AtomFn>
bool literal_holds(const Literal& literal, AtomFn&& atom) {
  const bool v = static_cast<bool>(atom(literal.predicate, literal.a, literal.b));
  return (literal.negations & 1) ? !v : v;
}

// How many literals of a ground goal option hold; a literal listed twice counts twice, as in
// iGibson's potential (-satisfied / size of option 0).
template <class AtomFn>
int count_satisfied(const std::vector<Literal>& option, AtomFn&& atom) {
  int n = 0;
  for (const Literal& l : option) n += literal_holds(l, atom);
  return n;
}

// A closed-world state: the atoms listed hold, every other atom is false. Callable as an atom
// function. Lookup is a binary search over packed keys.
class AtomSet {
 public:
  AtomSet() = default;
  // The positive literals of `literals` (negated ones are ignored).
  explicit AtomSet(const std::vector<Literal>& literals);
  // The state upstream's fixture assumes at the start: the positive :init literals.
  static AtomSet positive_init(const ActivityData& activity) { return AtomSet(activity.init); }
  bool contains(Predicate p, int32_t a, int32_t b) const;
  bool operator()(Predicate p, int32_t a, int32_t b) const { return contains(p, a, b); }
  size_t size() const { return keys_.size(); }

 private:
  std::vector<uint64_t> keys_;
};

}  // namespace lithe::activity

#endif  // LITHE_ACTIVITY_GOAL_H_
