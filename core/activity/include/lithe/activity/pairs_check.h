// Where upstream's forpairs / fornpairs cover test and the matching reading (goal.h,
// PairsSemantics) can disagree, with a state showing it: `lithe activities --check-semantics`.
//
// A cover that is not a matching needs a threshold L >= 3 (with L = 2, two rows and two
// columns hit always hold two disjoint pairs), so only such quantifiers are listed. The state
// built for each is "row r0 paired with L-1 columns, L-1 other rows paired with column c0":
// L rows and L columns are hit, but no more than two disjoint pairs exist. It is checked by
// evaluating the conjunct under both semantics; a quantifier whose body cannot be made true
// by adding atoms (negations, counts) is listed without a state.
#ifndef LITHE_ACTIVITY_PAIRS_CHECK_H_
#define LITHE_ACTIVITY_PAIRS_CHECK_H_

#include <cstddef>
#include <vector>

#include "lithe/sdk/activity.h"

namespace lithe::activity {

struct PairsDisagreement {
  size_t conjunct = 0;          // the top-level conjunct holding the quantifier
  int32_t threshold = 0;        // L
  std::vector<Literal> state;   // the atoms that hold (every other is false); empty: none built
  bool upstream_holds = false;  // the conjunct in that state, under each semantics
  bool matching_holds = false;
};

// One entry per forpairs / fornpairs of the goal whose two readings can differ.
std::vector<PairsDisagreement> pairs_disagreements(const ActivityData& activity);

}  // namespace lithe::activity

#endif  // LITHE_ACTIVITY_PAIRS_CHECK_H_
