#include "lithe/activity/goal.h"

#include <algorithm>

#include "bindings.h"
#include "lithe/activity/errors.h"

namespace lithe::activity {

// Builds the flat structure. Not in an anonymous namespace: GroundGoal befriends it.
class GoalCompiler {
 public:
  using Kind = GroundGoal::Kind;
  using Node = GroundGoal::Node;

  GoalCompiler(const ActivityData& activity, size_t max_nodes, PairsSemantics pairs)
      : a_(activity), max_nodes_(max_nodes), bindings_(activity) {
    g_.pairs_ = pairs;
  }

  GroundGoal run() {
    for (const Formula* c : a_.conjuncts()) g_.conjuncts_.push_back(build(*c));
    for (const Node& n : g_.nodes_) {
      if (n.kind == Kind::Atom || n.kind == Kind::NotAtom)
        g_.atoms_.push_back(Literal{n.predicate, n.a, n.b, 0});
    }
    std::sort(g_.atoms_.begin(), g_.atoms_.end());
    g_.atoms_.erase(std::unique(g_.atoms_.begin(), g_.atoms_.end()), g_.atoms_.end());
    return std::move(g_);
  }

 private:
  uint32_t add(const Formula& at, Node n, const std::vector<uint32_t>& kids) {
    if (g_.nodes_.size() + kids.size() >= max_nodes_) {
      throw LimitError(a_.source, {at.line, at.column},
                       "expanding the goal over the declared instances needs more than " +
                           std::to_string(max_nodes_) + " nodes (lithe's limit)");
    }
    n.first = static_cast<uint32_t>(g_.children_.size());
    n.n = static_cast<uint32_t>(kids.size());
    g_.children_.insert(g_.children_.end(), kids.begin(), kids.end());
    g_.nodes_.push_back(n);
    return static_cast<uint32_t>(g_.nodes_.size() - 1);
  }

  // not x, folding nots into atoms: nodes returned by build() are referenced by nobody else,
  // so they can be rewritten in place.
  uint32_t negate(const Formula& at, uint32_t k) {
    Node& n = g_.nodes_[k];
    if (n.kind == Kind::Atom || n.kind == Kind::NotAtom) {
      n.kind = n.kind == Kind::Atom ? Kind::NotAtom : Kind::Atom;
      return k;
    }
    if (n.kind == Kind::Not) return g_.children_[n.first];
    Node not_node;
    not_node.kind = Kind::Not;
    return add(at, not_node, {k});
  }

  // and / or over `kids`, splicing children of the same kind into this node.
  uint32_t junction(const Formula& at, Kind kind, const std::vector<uint32_t>& kids) {
    std::vector<uint32_t> flat;
    for (uint32_t k : kids) {
      const Node& n = g_.nodes_[k];
      if (n.kind == kind) {
        flat.insert(flat.end(), g_.children_.begin() + n.first,
                    g_.children_.begin() + n.first + n.n);
      } else {
        flat.push_back(k);
      }
    }
    if (flat.size() == 1) return flat[0];
    Node n;
    n.kind = kind;
    return add(at, n, flat);
  }

  // The body once per instance of the quantified category.
  std::vector<uint32_t> instances(const Formula& f) {
    return bindings_.per_instance(f, [&] { return build(f.children[0]); });
  }

  uint32_t build(const Formula& f) {
    switch (f.op) {
      case Op::Atom: {
        Node n;
        n.kind = Kind::Atom;
        n.predicate = f.predicate;
        n.a = bindings_.resolve(f.args[0]);
        n.b = f.arity == 2 ? bindings_.resolve(f.args[1]) : -1;
        return add(f, n, {});
      }
      case Op::And:
      case Op::Or: {
        std::vector<uint32_t> kids;
        for (const Formula& c : f.children) kids.push_back(build(c));
        return junction(f, f.op == Op::And ? Kind::And : Kind::Or, kids);
      }
      case Op::Not:
        return negate(f, build(f.children[0]));
      case Op::Imply: {
        const uint32_t antecedent = negate(f, build(f.children[0]));
        return junction(f, Kind::Or, {antecedent, build(f.children[1])});
      }
      case Op::ForAll:
        return junction(f, Kind::And, instances(f));
      case Op::Exists:
        return junction(f, Kind::Or, instances(f));
      case Op::ForN: {
        Node n;
        n.kind = Kind::Count;
        n.count = f.count;
        return add(f, n, instances(f));
      }
      case Op::ForPairs:
      case Op::ForNPairs:
        return pairs(f);
    }
    return 0;
  }

  uint32_t pairs(const Formula& f) {
    const auto grid = bindings_.per_pair(f, [&] { return build(f.children[0]); });
    std::vector<uint32_t> kids;  // row-major
    for (const auto& row : grid) kids.insert(kids.end(), row.begin(), row.end());
    Node n;
    n.kind = Kind::Pairs;
    n.rows = static_cast<uint32_t>(grid.size());
    n.cols = grid.empty() ? 0 : static_cast<uint32_t>(grid[0].size());
    n.same = f.categories[0] == f.categories[1];
    if (g_.pairs_ == PairsSemantics::Matching &&
        std::max(n.rows, n.cols + (n.same ? 1 : 0)) > kMaxMatchingSide)
      throw LimitError(a_.source, {f.line, f.column},
                       "a matching over more than " + std::to_string(kMaxMatchingSide) +
                           " instances a side (lithe's limit for goal_semantics matching)");
    n.count = f.op == Op::ForPairs ? static_cast<int32_t>(std::min(n.rows, n.cols)) : f.count;
    return add(f, n, kids);
  }

  const ActivityData& a_;
  size_t max_nodes_;
  Bindings bindings_;
  GroundGoal g_;
};

GroundGoal compile_goal(const ActivityData& activity, size_t max_nodes, PairsSemantics pairs) {
  return GoalCompiler(activity, max_nodes, pairs).run();
}

PairsSemantics pairs_semantics_from_name(const std::string& name) {
  if (name == "upstream") return PairsSemantics::Cover;
  if (name == "matching") return PairsSemantics::Matching;
  throw InvalidArgument("unknown goal semantics '" + name + "' (known: upstream, matching)");
}

namespace {
uint64_t pack(Predicate p, int32_t a, int32_t b) {
  return (static_cast<uint64_t>(p) << 56) |
         (static_cast<uint64_t>(static_cast<uint32_t>(a)) << 28) |
         static_cast<uint64_t>(static_cast<uint32_t>(b + 1) & 0x0fffffffu);
}
}  // namespace

AtomSet::AtomSet(const std::vector<Literal>& literals) {
  for (const Literal& l : literals)
    if (l.negations == 0) keys_.push_back(pack(l.predicate, l.a, l.b));
  std::sort(keys_.begin(), keys_.end());
  keys_.erase(std::unique(keys_.begin(), keys_.end()), keys_.end());
}

bool AtomSet::contains(Predicate p, int32_t a, int32_t b) const {
  return std::binary_search(keys_.begin(), keys_.end(), pack(p, a, b));
}

}  // namespace lithe::activity
