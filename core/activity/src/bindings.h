// What a quantifier ranges over, in one place for the evaluator (goal.cpp) and the grounding
// (grounding.cpp), which must expand every quantifier the same way (upstream bddl 1.0.1):
//  - forall / exists / forn: the objects declared with exactly the quantified category, in
//    declaration order;
//  - forpairs / fornpairs: category1 x category2 row by row, a pair of an object with itself
//    skipped (so with equal categories every row has one entry fewer and columns are
//    positions, not objects).
// Private to lithe_activity.
#ifndef LITHE_ACTIVITY_SRC_BINDINGS_H_
#define LITHE_ACTIVITY_SRC_BINDINGS_H_

#include <cstddef>
#include <cstdint>
#include <vector>

#include "lithe/sdk/activity.h"

namespace lithe::activity {

// The objects bound to the activity's variables while its goal is expanded.
class Bindings {
 public:
  explicit Bindings(const ActivityData& activity)
      : a_(activity), value_(activity.variables.size(), -1) {}

  // The object a term names: itself, or what its variable is bound to.
  int32_t resolve(int32_t term) const {
    return is_variable_term(term) ? value_[static_cast<size_t>(term_variable(term))] : term;
  }

  // body() once per instance of the quantifier's category, its variable bound to it.
  template <class F>
  auto per_instance(const Formula& f, F&& body) -> std::vector<decltype(body())> {
    std::vector<decltype(body())> out;
    const auto var = static_cast<size_t>(f.vars[0]);
    for (int32_t obj : a_.objects_of(f.categories[0])) {
      value_[var] = obj;
      out.push_back(body());
    }
    return out;
  }

  // body() once per pair of a pair quantifier, its two variables bound to it: out[i][j] for
  // row i (the i-th object of category1) and column position j.
  template <class F>
  auto per_pair(const Formula& f, F&& body) -> std::vector<std::vector<decltype(body())>> {
    const std::vector<int32_t> rows = a_.objects_of(f.categories[0]);
    const std::vector<int32_t> cols = a_.objects_of(f.categories[1]);
    std::vector<std::vector<decltype(body())>> out(rows.size());
    for (size_t i = 0; i < rows.size(); ++i) {
      value_[static_cast<size_t>(f.vars[0])] = rows[i];
      for (int32_t c : cols) {
        if (c == rows[i]) continue;  // upstream skips an object paired with itself
        value_[static_cast<size_t>(f.vars[1])] = c;
        out[i].push_back(body());
      }
    }
    return out;
  }

 private:
  const ActivityData& a_;
  std::vector<int32_t> value_;  // variable id -> object while its quantifier expands
};

}  // namespace lithe::activity

#endif  // LITHE_ACTIVITY_SRC_BINDINGS_H_
