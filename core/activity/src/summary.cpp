#include "lithe/activity/summary.h"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "lithe/activity/goal.h"
#include "lithe/activity/text.h"

namespace lithe::activity {

ActivitySummary summarize(const ActivityData& a) {
  ActivitySummary s;
  s.activity = a.name;
  s.problem_file = std::filesystem::path(a.source).filename().string();
  s.problem_name = a.problem_name;
  s.n_objects = a.objects.size();
  s.n_categories = a.categories().size();
  s.n_init = a.init.size();
  s.n_goal_conjuncts = a.conjuncts().size();
  const AtomSet init = AtomSet::positive_init(a);
  s.goal_satisfied_at_init = compile_goal(a).holds(init);
  if (!a.options.empty()) s.option0_satisfied_at_init = count_satisfied(a.options[0], init);
  for (const auto& option : a.options) {
    s.option_sizes.push_back(option.size());
    std::vector<std::string> literals;
    literals.reserve(option.size());
    for (const auto& l : option) literals.push_back(literal_sexpr(a, l));
    s.options.push_back(std::move(literals));
  }
  return s;
}

namespace {

std::string quoted(const std::string& s) { return nlohmann::json(s).dump(); }

template <class T, class F>
std::string list(const std::vector<T>& items, F&& f) {
  std::string out = "[";
  for (size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + f(items[i]);
  return out + "]";
}

}  // namespace

std::string to_json_line(const ActivitySummary& s) {
  auto number = [](size_t n) { return std::to_string(n); };
  std::string out = "{";
  auto field = [&](const char* key, const std::string& value) {
    out += (out.size() > 1 ? ", \"" : "\"") + std::string(key) + "\": " + value;
  };
  field("activity", quoted(s.activity));
  field("problem_file", quoted(s.problem_file));
  field("problem_name", quoted(s.problem_name));
  field("n_objects", number(s.n_objects));
  field("n_categories", number(s.n_categories));
  field("n_init", number(s.n_init));
  field("n_goal_conjuncts", number(s.n_goal_conjuncts));
  field("n_options", number(s.options.size()));
  field("option_sizes", list(s.option_sizes, number));
  field("goal_satisfied_at_init", s.goal_satisfied_at_init ? "true" : "false");
  field("option0_satisfied_at_init", std::to_string(s.option0_satisfied_at_init));
  field("options",
        list(s.options, [](const std::vector<std::string>& o) { return list(o, quoted); }));
  return out + "}";
}

}  // namespace lithe::activity
