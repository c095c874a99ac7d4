// Small helpers shared by the lithe_activity tests.
#ifndef LITHE_TESTS_ACTIVITY_HELPERS_H_
#define LITHE_TESTS_ACTIVITY_HELPERS_H_

#include <string>

#include "lithe/activity/bddl.h"
#include "lithe/activity/catalog.h"
#include "lithe/activity/complete.h"

namespace lithe::test {

// A problem file with the given :objects, :init and :goal bodies.
inline std::string problem(const std::string& objects, const std::string& init,
                           const std::string& goal) {
  return "(define (problem test_0) (:domain igibson)\n (:objects " + objects + ")\n (:init " +
         init + ")\n (:goal " + goal + "))\n";
}

inline ActivityData parse(const std::string& text) {
  return activity::parse_problem(text, "test.bddl", "test");
}

// Parsed and completed without a taxonomy.
inline ActivityData complete(const std::string& text, activity::CompleteOptions options = {}) {
  ActivityData a = parse(text);
  activity::complete_activity(a, nullptr, options);
  return a;
}

// A file of the BEHAVIOR-100 data shipped with lithe, found as every binary finds it.
inline std::string behavior100(const std::string& relative) {
  return (activity::data_folder() / "behavior100" / relative).string();
}

}  // namespace lithe::test

#endif  // LITHE_TESTS_ACTIVITY_HELPERS_H_
