// Compiled as C++17 (see CMakeLists.txt): every public lithe_activity header.
#include "lithe/activity/bddl.h"
#include "lithe/activity/catalog.h"
#include "lithe/activity/complete.h"
#include "lithe/activity/errors.h"
#include "lithe/activity/goal.h"
#include "lithe/activity/grounding.h"
#include "lithe/activity/sexpr.h"
#include "lithe/activity/summary.h"
#include "lithe/activity/taxonomy.h"
#include "lithe/activity/text.h"

// Instantiates the evaluator templates under C++17.
bool lithe_activity_cxx17_check(const lithe::activity::GroundGoal& goal,
                                const lithe::activity::AtomSet& state) {
  return goal.holds(state) && goal.satisfied_conjuncts(state) >= 0;
}
