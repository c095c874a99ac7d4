#include "lithe/activity/complete.h"

#include "lithe/activity/text.h"
#include "lithe/sdk/error.h"
#include "lithe/testing/conformance.h"

namespace lithe::activity {

namespace {

constexpr size_t kMaxFormulaDepth = 512;

// What the SDK's check_activity cannot catch without crashing: operators and predicates
// outside the enums, and nesting deep enough to overflow its recursion. Iterative.
void check_shape(const ActivityData& a) {
  auto fail = [&](const std::string& what) {
    throw InvalidArgument("activity '" + a.name + "': " + what);
  };
  auto known = [](Predicate p) {
    return static_cast<int32_t>(p) >= 0 && static_cast<int32_t>(p) < kNumPredicates;
  };
  for (const auto& l : a.init)
    if (!known(l.predicate)) fail("an init literal with an unknown predicate");
  for (const auto& option : a.options)
    for (const auto& l : option)
      if (!known(l.predicate)) fail("a ground option literal with an unknown predicate");
  std::vector<std::pair<const Formula*, size_t>> todo{{&a.goal, 1}};
  while (!todo.empty()) {
    auto [f, depth] = todo.back();
    todo.pop_back();
    if (depth > kMaxFormulaDepth)
      fail("the goal is nested deeper than " + std::to_string(kMaxFormulaDepth) + " levels");
    const auto op = static_cast<int32_t>(f->op);
    if (op < static_cast<int32_t>(Op::Atom) || op > static_cast<int32_t>(Op::ForNPairs))
      fail("a goal node with an unknown operator");
    if (f->op == Op::Atom && (!known(f->predicate) || f->predicate == Predicate::InRoom))
      fail("a goal atom whose predicate is not a goal predicate");
    for (const auto& c : f->children) todo.emplace_back(&c, depth + 1);
  }
}

}  // namespace

void validate_activity(const ActivityData& activity) {
  check_shape(activity);
  const testing::Report report = testing::check_activity(activity, /*expect_completed=*/false);
  if (!report.ok()) throw InvalidArgument(report.text());
}

void complete_activity(ActivityData& activity, const Taxonomy* taxonomy,
                       const CompleteOptions& options) {
  validate_activity(activity);
  fill_display_names(activity);
  if (taxonomy) {
    for (auto& o : activity.objects)
      if (o.abilities == 0) o.abilities = taxonomy->abilities(o.category);
  }
  if (activity.options.empty()) activity.options = ground_options(activity, options.limits);
  if (activity.init_text.empty()) activity.init_text = init_text(activity);
  if (activity.goal_text.empty()) activity.goal_text = goal_text(activity);
  if (activity.description_text.empty()) activity.description_text = description_text(activity);
}

}  // namespace lithe::activity
