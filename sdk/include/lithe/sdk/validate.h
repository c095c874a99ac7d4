// lithe SDK: validating an activity. The structural checks every activity passes before a
// simulator sees it, in the SDK so production code (lithe_activity's complete_activity) and the
// conformance suite (lithe::testing::check_activity, which wraps these) share them.
#ifndef LITHE_SDK_VALIDATE_H_
#define LITHE_SDK_VALIDATE_H_

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "lithe/sdk/activity.h"

namespace lithe {

// Checks made and the ones that failed. (lithe::testing::Report is this class.)
class CheckReport {
 public:
  explicit CheckReport(std::string subject) : subject_(std::move(subject)) {}
  // Records a failure unless `ok`. Returns ok.
  bool expect(bool ok, const std::string& what);
  void fail(const std::string& what) { failures_.push_back(what); }
  void merge(const CheckReport& other);
  bool ok() const { return failures_.empty(); }
  const std::vector<std::string>& failures() const { return failures_; }
  size_t checks() const { return checks_; }
  // "<subject>: N checks, M failures" and one line per failure.
  std::string text() const;

 private:
  std::string subject_;
  std::vector<std::string> failures_;
  size_t checks_ = 0;
};

// What an activity is checked against. (lithe::testing::ActivityCheck is this struct.)
struct ActivityRules {
  // Display names, ground goal options and texts must be present, as they are once the host
  // has completed the activity. A plugin's own data, before completion, passes only with
  // false: check it raw here, and completed with `lithe activity check NAME` (which runs this
  // suite on the completed activity and plays it in a simulator; lithe_add_plugin_test).
  bool expect_completed = true;
  // The categories the household world knows (lithe's table; `lithe activity check` passes
  // it). When non-empty, every object's category must be in it or introduced by the activity.
  std::vector<std::string> known_categories;
};

// Structural checks of an activity as simulators receive it: known predicates and operators,
// goal depth (at most 512), unique names, indices in range, arities, bound variables,
// quantified categories that exist, introduced categories with valid fields, known categories,
// options, texts.
CheckReport check_activity_data(const ActivityData& activity, const ActivityRules& rules);

// The same checks; throws InvalidArgument carrying the report's text when any fails.
void validate_activity(const ActivityData& activity, const ActivityRules& rules);

}  // namespace lithe

#endif  // LITHE_SDK_VALIDATE_H_
