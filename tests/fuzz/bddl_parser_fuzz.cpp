// libFuzzer target for the BDDL reader and everything behind it (scripts/fuzz.sh runs it).
// Any input must either be refused with BddlError / LimitError or load completely; anything
// else escaping (another exception, a crash, a sanitizer report) is a finding. A loaded goal
// must also print as BDDL that reads back as the same activity.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "lithe/activity/bddl.h"
#include "lithe/activity/complete.h"
#include "lithe/activity/errors.h"
#include "lithe/activity/goal.h"
#include "lithe/activity/summary.h"
#include "lithe/activity/text.h"

namespace act = lithe::activity;

namespace {

// The activity printed as BDDL reads back as the same activity.
void check_round_trip(const lithe::ActivityData& a) {
  const lithe::ActivityData back =
      act::parse_problem(act::problem_sexpr(a), "round_trip.bddl", a.name);
  if (back.goal != a.goal || back.variables != a.variables || back.init != a.init ||
      back.rooms != a.rooms || back.objects.size() != a.objects.size())
    std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    lithe::ActivityData a = act::parse_problem(text, "fuzz.bddl", "fuzz");
    check_round_trip(a);
    act::CompleteOptions options;  // small limits keep every run fast
    options.limits.max_options = 2000;
    options.limits.max_literals = 200000;
    act::complete_activity(a, nullptr, options);
    const act::GroundGoal goal = act::compile_goal(a, 200000);
    const act::AtomSet init = act::AtomSet::positive_init(a);
    const bool holds = goal.holds(init);
    if (holds != (goal.satisfied_conjuncts(init) == static_cast<int>(goal.num_conjuncts())))
      std::abort();
    (void)act::to_json_line(act::summarize(a));
  } catch (const act::BddlError&) {
  } catch (const act::LimitError&) {
  }
  return 0;
}
