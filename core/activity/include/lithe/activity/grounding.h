// Ground goal options exactly as upstream bddl 1.0.1 computes them
// (condition_evaluation.py get_ground_options / get_ground_state_options, utils.py):
// a DNF of the goal in which each option is a list of ground literals, with upstream's
// truncations and quirks kept because rewards and the parity fixture depend on them:
//  - atom: one option, one literal;
//  - and: the full product of the children's options (last child varying fastest), each
//    combination concatenated; or / exists: the children's options concatenated;
//  - forall: truncated_product of the per-instance options (at most 20 tuples, budget quirk);
//  - forn (N): truncated_product, then every combination of N of each tuple's parts;
//  - forpairs: only the identity permutation of the smaller side is used (upstream's generator
//    is exhausted after it), combined with at most 10 permutations of the larger side, each
//    through truncated_product; fornpairs (N) likewise with N-permutations;
//  - not: De Morgan: pick one negated literal from every option of the child (product);
//    (not (not x)) is kept as is; imply a b: the options of (not a), then those of b;
//  - top level: the product of the conjuncts' options, concatenated; options with a literal and
//    its negation (x and (not x)) are dropped, nothing else (duplicates stay); then a stable
//    sort by length.
// Upstream leaves the top-level, and, not and imply products uncapped, so a large goal can
// exhaust memory. lithe bounds every option list: more than GroundingLimits::max_options
// options (or max_literals literals) anywhere throws LimitError naming the place, instead of
// silently truncating. The defaults are far above BEHAVIOR-100's largest goal (10,000 options).
#ifndef LITHE_ACTIVITY_GROUNDING_H_
#define LITHE_ACTIVITY_GROUNDING_H_

#include <cstddef>
#include <vector>

#include "lithe/sdk/activity.h"

namespace lithe::activity {

constexpr size_t kUpstreamMaxOptions = 20;       // bddl config.GROUND_GOALS_MAX_OPTIONS
constexpr size_t kUpstreamMaxPermutations = 10;  // bddl config.GROUND_GOALS_MAX_PERMUTATIONS

struct GroundingLimits {
  size_t max_options = 100000;    // options in any one option list (the cap)
  size_t max_literals = 5000000;  // literals summed over one option list
};

// The activity's ground goal options, in upstream order. The activity must be structurally
// valid (validate_activity). Throws LimitError past the limits, BddlError where upstream
// bddl itself fails (fornpairs asking for more pairs than there are, an IndexError inside
// truncated_product) and when no consistent option is left (upstream asserts one).
std::vector<std::vector<Literal>> ground_options(const ActivityData& activity,
                                                 const GroundingLimits& limits = {});

// upstream's truncated_product over sequences of these sizes: index tuples in its order
// (breadth-first by index sum, stars-and-bars order within a sum, then the all-last tuple),
// at most `max_options`, where out-of-range tuples consume the budget too. `raises` is set
// when upstream raises IndexError (its final lookup into an empty sequence).
struct TruncatedProduct {
  std::vector<std::vector<size_t>> tuples;
  bool raises = false;
};
TruncatedProduct truncated_product(const std::vector<size_t>& sizes,
                                   size_t max_options = kUpstreamMaxOptions);

// The first `max` r-permutations of 0..n-1 in itertools.permutations order (none if r > n).
std::vector<std::vector<size_t>> truncated_permutations(size_t n, size_t r,
                                                        size_t max = kUpstreamMaxPermutations);

// True if one literal is the other under one more not: x and (not x), (not x) and
// (not (not x)). The only inconsistency upstream removes.
bool contradicts(const Literal& x, const Literal& y);

}  // namespace lithe::activity

#endif  // LITHE_ACTIVITY_GROUNDING_H_
