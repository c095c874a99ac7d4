// One activity as a line of JSON: the keys and spelling of upstream bddl's parity fixture
// (core/activity/test/oracle_ground_options.jsonl), what `lithe activities --jsonl` prints.
#ifndef LITHE_ACTIVITY_SUMMARY_H_
#define LITHE_ACTIVITY_SUMMARY_H_

#include <string>
#include <vector>

#include "lithe/sdk/activity.h"

namespace lithe::activity {

struct ActivitySummary {
  std::string activity;
  std::string problem_file;  // the source's file name, e.g. "problem0.bddl"
  std::string problem_name;
  size_t n_objects = 0;
  size_t n_categories = 0;
  size_t n_init = 0;  // inroom literals included
  size_t n_goal_conjuncts = 0;
  std::vector<size_t> option_sizes;
  // Closed-world evaluation over the positive :init literals (AtomSet::positive_init).
  bool goal_satisfied_at_init = false;
  int option0_satisfied_at_init = 0;              // literals of option 0 that hold
  std::vector<std::vector<std::string>> options;  // literal_sexpr of every literal
};

// Of a completed activity (complete_activity).
ActivitySummary summarize(const ActivityData& activity);

// {"activity": ..., "problem_file": ..., ..., "options": [[...], ...]} on one line, keys in the
// fixture's order, spaced like Python's json.dumps, no trailing newline.
std::string to_json_line(const ActivitySummary& summary);

}  // namespace lithe::activity

#endif  // LITHE_ACTIVITY_SUMMARY_H_
