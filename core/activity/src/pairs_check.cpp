#include "lithe/activity/pairs_check.h"

#include "lithe/activity/goal.h"

namespace lithe::activity {

namespace {

using Kind = GroundGoal::Kind;

// Adds atoms that make node `i` true in a closed world; false when adding atoms cannot.
bool make_true(const GroundGoal& g, uint32_t i, std::vector<Literal>& atoms) {
  const GroundGoal::Node& n = g.nodes()[i];
  const uint32_t* kids = g.child_index().data() + n.first;
  switch (n.kind) {
    case Kind::Atom:
      atoms.push_back(Literal{n.predicate, n.a, n.b, 0});
      return true;
    case Kind::NotAtom:  // absent atoms are false
      return true;
    case Kind::And:
      for (uint32_t k = 0; k < n.n; ++k)
        if (!make_true(g, kids[k], atoms)) return false;
      return true;
    case Kind::Or:
      return n.n > 0 && make_true(g, kids[0], atoms);
    default:
      return false;
  }
}

// The entries (row, column object) of the two-star pattern, or none when the quantifier has
// too few rows or columns for it.
std::vector<std::pair<uint32_t, uint32_t>> two_stars(const GroundGoal::Node& n) {
  const auto need = static_cast<uint32_t>(n.count);
  const uint32_t cols = n.cols + (n.same ? 1 : 0);
  auto exists = [&](uint32_t r, uint32_t c) { return !(n.same && r == c); };
  for (uint32_t r0 = 0; r0 < n.rows; ++r0) {
    for (uint32_t c0 = 0; c0 < cols; ++c0) {
      std::vector<std::pair<uint32_t, uint32_t>> entries;
      for (uint32_t c = 0; c < cols && entries.size() + 1 < need; ++c)
        if (c != c0 && exists(r0, c)) entries.emplace_back(r0, c);
      if (entries.size() + 1 < need) continue;
      for (uint32_t r = 0; r < n.rows && entries.size() + 2 < 2 * need; ++r)
        if (r != r0 && exists(r, c0)) entries.emplace_back(r, c0);
      if (entries.size() + 2 == 2 * need) return entries;
    }
  }
  return {};
}

void find_pairs(const GroundGoal& g, uint32_t i, std::vector<uint32_t>& out) {
  const GroundGoal::Node& n = g.nodes()[i];
  const auto need = static_cast<uint32_t>(n.count);
  if (n.kind == Kind::Pairs && need >= 3 && n.rows >= need && n.cols + (n.same ? 1 : 0) >= need)
    out.push_back(i);
  if (n.kind == Kind::Pairs || n.kind == Kind::Atom || n.kind == Kind::NotAtom) return;
  for (uint32_t k = 0; k < n.n; ++k) find_pairs(g, g.child_index()[n.first + k], out);
}

}  // namespace

std::vector<PairsDisagreement> pairs_disagreements(const ActivityData& activity) {
  const GroundGoal cover = compile_goal(activity, PairsSemantics::Cover);
  const GroundGoal matching = compile_goal(activity, PairsSemantics::Matching);
  std::vector<PairsDisagreement> out;
  for (size_t k = 0; k < cover.num_conjuncts(); ++k) {
    std::vector<uint32_t> found;
    find_pairs(cover, cover.conjunct_roots()[k], found);
    for (uint32_t i : found) {
      const GroundGoal::Node& n = cover.nodes()[i];
      PairsDisagreement d;
      d.conjunct = k;
      d.threshold = n.count;
      const auto entries = two_stars(n);
      bool built = !entries.empty();
      for (const auto& [r, c] : entries) {
        const uint32_t e = n.same && c > r ? c - 1 : c;
        built = built && make_true(cover, cover.child_index()[n.first + r * n.cols + e], d.state);
      }
      if (built) {
        const AtomSet state(d.state);
        d.upstream_holds = cover.conjunct_holds(k, state);
        d.matching_holds = matching.conjunct_holds(k, state);
      }
      if (!built || d.upstream_holds == d.matching_holds) d.state.clear();
      out.push_back(std::move(d));
    }
  }
  return out;
}

}  // namespace lithe::activity
