#include "lithe/activity/grounding.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "bindings.h"
#include "lithe/activity/errors.h"

namespace lithe::activity {

TruncatedProduct truncated_product(const std::vector<size_t>& sizes, size_t max_options) {
  TruncatedProduct out;
  const size_t k = sizes.size();
  long long index_sum = 0;  // sum of the last indices; -1 for an empty sequence, as upstream
  for (size_t s : sizes) index_sum += static_cast<long long>(s) - 1;
  size_t counter = 0;
  std::vector<size_t> bars(k > 0 ? k - 1 : 0), positions(k);
  for (long long i = 0; i < index_sum && counter < max_options; ++i) {
    // Compositions of i into k parts, in the order of combinations(range(i + k - 1), k - 1).
    const auto slots = static_cast<size_t>(i) + k - 1;
    for (size_t j = 0; j < bars.size(); ++j) bars[j] = j;
    for (bool more = true; more;) {
      if (counter >= max_options) break;
      ++counter;            // before the lookup: tuples out of range consume the budget too
      size_t previous = 0;  // one past the previous bar
      bool valid = true;
      for (size_t j = 0; j < k; ++j) {
        const size_t bar = j < bars.size() ? bars[j] : slots;
        positions[j] = bar - previous;
        previous = bar + 1;
        valid = valid && positions[j] < sizes[j];
      }
      if (valid) out.tuples.push_back(positions);
      // Next combination of bars.
      more = false;
      for (size_t j = bars.size(); j-- > 0;) {
        if (bars[j] < slots - bars.size() + j) {
          ++bars[j];
          for (size_t m = j + 1; m < bars.size(); ++m) bars[m] = bars[m - 1] + 1;
          more = true;
          break;
        }
      }
    }
  }
  if (counter < max_options) {
    for (size_t s : sizes) out.raises = out.raises || s == 0;
    if (!out.raises) {
      for (size_t j = 0; j < k; ++j) positions[j] = sizes[j] - 1;
      out.tuples.push_back(positions);
    }
  }
  return out;
}

std::vector<std::vector<size_t>> truncated_permutations(size_t n, size_t r, size_t max) {
  std::vector<std::vector<size_t>> out;
  if (r > n || max == 0) return out;
  // Depth-first over positions in increasing order: itertools' lexicographic order.
  std::vector<size_t> current;
  std::vector<bool> used(n, false);
  auto visit = [&](auto&& self) -> void {
    if (out.size() >= max) return;
    if (current.size() == r) {
      out.push_back(current);
      return;
    }
    for (size_t v = 0; v < n && out.size() < max; ++v) {
      if (used[v]) continue;
      used[v] = true;
      current.push_back(v);
      self(self);
      current.pop_back();
      used[v] = false;
    }
  };
  visit(visit);
  return out;
}

bool contradicts(const Literal& x, const Literal& y) {
  return x.predicate == y.predicate && x.a == y.a && x.b == y.b &&
         (x.negations == y.negations + 1 || y.negations == x.negations + 1);
}

namespace {

using Option = std::vector<Literal>;
using Options = std::vector<Option>;

double literal_count(const Options& options) {
  double n = 0;
  for (const auto& o : options) n += static_cast<double>(o.size());
  return n;
}

std::string count_text(double n) {
  if (n < 1e18) return std::to_string(static_cast<unsigned long long>(n));
  return "more than 10^18";
}

bool consistent(const Option& option) {
  // Sorting by atom then negations puts x next to (not x) when both occur.
  Option sorted = option;
  std::sort(sorted.begin(), sorted.end());
  for (size_t i = 1; i < sorted.size(); ++i)
    if (contradicts(sorted[i - 1], sorted[i])) return false;
  return true;
}

class Grounder {
 public:
  Grounder(const ActivityData& activity, const GroundingLimits& limits)
      : a_(activity), limits_(limits), bindings_(activity) {}

  Options run() {
    std::vector<Options> parts;
    for (const Formula* c : a_.conjuncts()) parts.push_back(ground(*c));
    Options all = product(a_.goal, parts, "the goal's top-level product");
    Options kept;
    for (auto& o : all)
      if (consistent(o)) kept.push_back(std::move(o));
    std::stable_sort(kept.begin(), kept.end(),
                     [](const Option& x, const Option& y) { return x.size() < y.size(); });
    if (kept.empty()) {
      throw BddlError(a_.source, where(a_.goal),
                      "expected at least one consistent ground option for the goal, found none "
                      "(every option contains a literal and its negation; upstream bddl asserts "
                      "there is one)");
    }
    return kept;
  }

 private:
  static Location where(const Formula& f) { return {f.line, f.column}; }

  void check(const Formula& at, const std::string& what, double options, double literals) const {
    if (options > static_cast<double>(limits_.max_options)) {
      throw LimitError(a_.source, where(at),
                       what + " has " + count_text(options) +
                           " ground goal options, above lithe's cap of " +
                           std::to_string(limits_.max_options) +
                           " (GroundingLimits::max_options, parameter 'option_cap'); upstream "
                           "bddl would enumerate them all");
    }
    if (literals > static_cast<double>(limits_.max_literals)) {
      throw LimitError(a_.source, where(at),
                       what + " has " + count_text(literals) +
                           " literals in its ground goal options, above lithe's limit of " +
                           std::to_string(limits_.max_literals) +
                           " (GroundingLimits::max_literals)");
    }
  }

  std::string label(const Formula& f) const {
    return "this (" + std::string(op_name(f.op)) + " ...)";
  }

  // itertools.product over parts (last varying fastest), each combination concatenated.
  Options product(const Formula& at, const std::vector<Options>& parts, const std::string& what) {
    double count = 1, literals = 0;
    for (const auto& p : parts) count *= static_cast<double>(p.size());
    for (const auto& p : parts) {
      if (!p.empty()) literals += literal_count(p) * (count / static_cast<double>(p.size()));
    }
    check(at, what, count, literals);
    Options out;
    if (count == 0) return out;
    std::vector<size_t> pick(parts.size(), 0);
    while (true) {
      Option o;
      for (size_t i = 0; i < parts.size(); ++i) {
        const Option& part = parts[i][pick[i]];
        o.insert(o.end(), part.begin(), part.end());
      }
      out.push_back(std::move(o));
      size_t i = parts.size();
      while (i > 0 && ++pick[i - 1] == parts[i - 1].size()) pick[--i] = 0;
      if (i == 0) break;
    }
    return out;
  }

  // De Morgan: one negated literal from every option of the child.
  Options negation(const Formula& at, const Options& child) {
    std::vector<Options> choices;
    for (const auto& option : child) {
      Options negated;
      for (Literal l : option) {
        ++l.negations;
        negated.push_back({l});
      }
      choices.push_back(std::move(negated));
    }
    return product(at, choices, label(at));
  }

  // upstream's truncated_product over the parts' option lists.
  std::vector<std::vector<size_t>> tuples(const Formula& at,
                                          const std::vector<const Options*>& parts) const {
    std::vector<size_t> sizes;
    sizes.reserve(parts.size());
    for (const auto* p : parts) sizes.push_back(p->size());
    TruncatedProduct tp = truncated_product(sizes);
    if (tp.raises) {
      throw BddlError(a_.source, where(at),
                      "expected every instance under " + label(at) +
                          " to have a ground option, found one with none (upstream bddl fails "
                          "here with an IndexError in truncated_product)");
    }
    return std::move(tp.tuples);
  }

  // One option per truncated_product tuple: the picked parts concatenated.
  Options truncated(const Formula& at, const std::vector<const Options*>& parts) {
    Options out;
    for (const auto& tuple : tuples(at, parts)) {
      Option o;
      for (size_t i = 0; i < parts.size(); ++i) {
        const Option& part = (*parts[i])[tuple[i]];
        o.insert(o.end(), part.begin(), part.end());
      }
      out.push_back(std::move(o));
    }
    check(at, label(at), static_cast<double>(out.size()), literal_count(out));
    return out;
  }

  // out += more, keeping `literals` = the literals in out, within the limits.
  void append(const Formula& at, Options& out, double& literals, Options more) {
    literals += literal_count(more);
    check(at, label(at), static_cast<double>(out.size() + more.size()), literals);
    for (auto& o : more) out.push_back(std::move(o));
  }

  std::vector<Options> per_instance(const Formula& f) {
    return bindings_.per_instance(f, [&] { return ground(f.children[0]); });
  }

  static std::vector<const Options*> pointers(const std::vector<Options>& v) {
    std::vector<const Options*> out;
    out.reserve(v.size());
    for (const auto& o : v) out.push_back(&o);
    return out;
  }

  // Every combination of N of each truncated_product tuple's parts (exactly N hold).
  Options forn(const Formula& f) {
    const std::vector<Options> kids = per_instance(f);
    const auto picked = tuples(f, pointers(kids));
    const size_t n = static_cast<size_t>(f.count), parts = kids.size();
    if (n > parts) return {};
    double per_tuple = 1;  // C(parts, n)
    for (size_t i = 0; i < n; ++i)
      per_tuple = per_tuple * static_cast<double>(parts - i) / static_cast<double>(i + 1);
    check(f, label(f), std::round(per_tuple) * static_cast<double>(picked.size()), 0);
    Options out;
    double literals = 0;
    std::vector<size_t> comb(n);
    for (const auto& tuple : picked) {
      for (size_t i = 0; i < n; ++i) comb[i] = i;
      while (true) {
        Option o;
        for (size_t i : comb) {
          const Option& part = kids[i][tuple[i]];
          o.insert(o.end(), part.begin(), part.end());
        }
        append(f, out, literals, {std::move(o)});
        // Next combination in lexicographic order.
        size_t i = n;
        while (i > 0 && comb[i - 1] == parts - n + i - 1) --i;
        if (i == 0) break;
        ++comb[i - 1];
        for (size_t j = i; j < n; ++j) comb[j] = comb[j - 1] + 1;
      }
    }
    return out;
  }

  Options pairs(const Formula& f) {
    const auto grid = bindings_.per_pair(f, [&] { return ground(f.children[0]); });
    const size_t m = grid.size(), n = grid.empty() ? 0 : grid[0].size();
    std::vector<std::vector<size_t>> choices;  // (row, column) per picked pair, per option group
    if (f.op == Op::ForPairs) {
      // Only the identity permutation of the smaller side: upstream's inner generator is spent
      // after the first outer iteration.
      const size_t small = std::min(m, n), large = std::max(m, n);
      for (const auto& g : truncated_permutations(large, small)) {
        std::vector<size_t> cells;
        for (size_t l = 0; l < small; ++l) {
          cells.push_back(m < n ? l : g[l]);
          cells.push_back(m < n ? g[l] : l);
        }
        choices.push_back(std::move(cells));
      }
    } else {
      const auto count = static_cast<size_t>(f.count);
      if (count > std::min(m, n)) {
        throw BddlError(a_.source, where(f),
                        "expected a fornpairs count of at most " + std::to_string(std::min(m, n)) +
                            " (the smaller side), found " + std::to_string(count) +
                            " (upstream bddl asserts this)");
      }
      for (const auto& q : truncated_permutations(n, count)) {
        std::vector<size_t> cells;
        for (size_t k = 0; k < count; ++k) {
          cells.push_back(k);  // the identity row permutation, as above
          cells.push_back(q[k]);
        }
        choices.push_back(std::move(cells));
      }
    }
    Options out;
    double literals = 0;
    for (const auto& cells : choices) {
      std::vector<const Options*> parts;
      for (size_t k = 0; k + 1 < cells.size(); k += 2)
        parts.push_back(&grid[cells[k]][cells[k + 1]]);
      append(f, out, literals, truncated(f, parts));
    }
    return out;
  }

  Options ground(const Formula& f) {
    switch (f.op) {
      case Op::Atom: {
        Literal l{f.predicate, bindings_.resolve(f.args[0]),
                  f.arity == 2 ? bindings_.resolve(f.args[1]) : -1, 0};
        return {{l}};
      }
      case Op::And: {
        std::vector<Options> parts;
        for (const auto& c : f.children) parts.push_back(ground(c));
        return product(f, parts, label(f));
      }
      case Op::Or: {
        Options out;
        double literals = 0;
        for (const auto& c : f.children) append(f, out, literals, ground(c));
        return out;
      }
      case Op::Not:
        return negation(f, ground(f.children[0]));
      case Op::Imply: {
        Options out = negation(f, ground(f.children[0]));
        double literals = literal_count(out);
        append(f, out, literals, ground(f.children[1]));
        return out;
      }
      case Op::ForAll: {
        const std::vector<Options> kids = per_instance(f);
        return truncated(f, pointers(kids));
      }
      case Op::Exists: {
        Options out;
        double literals = 0;
        for (auto& k : per_instance(f)) append(f, out, literals, std::move(k));
        return out;
      }
      case Op::ForN:
        return forn(f);
      case Op::ForPairs:
      case Op::ForNPairs:
        return pairs(f);
    }
    return {};
  }

  const ActivityData& a_;
  const GroundingLimits& limits_;
  Bindings bindings_;
};

}  // namespace

std::vector<std::vector<Literal>> ground_options(const ActivityData& activity,
                                                 const GroundingLimits& limits) {
  return Grounder(activity, limits).run();
}

}  // namespace lithe::activity
