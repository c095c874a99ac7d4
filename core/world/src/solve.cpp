#include "lithe/world/solve.h"

namespace lithe::world {

Config household_config(const Params& simulator_params) {
  const auto& specs = Config::table().specs();
  Params shared;
  for (const auto& spec : specs)
    if (simulator_params.has(spec.name)) shared.set(spec.name, simulator_params.at(spec.name));
  return Config::table().read(Params::with_defaults(specs, shared));
}

bool declares_world(const std::vector<ParamSpec>& simulator_params) {
  for (const auto& spec : Config::table().specs()) {
    bool found = false;
    for (const auto& p : simulator_params) found = found || p.name == spec.name;
    if (!found) return false;
  }
  return true;
}

std::string hosting_problem(const ActivityData& activity, const Config& config,
                            std::vector<std::string>* notes) {
  try {
    const CategoryTable table = CategoryTable::for_activity(activity, config.categories);
    if (notes) *notes = table.overrides();
    return unhostable_reason(activity, table);
  } catch (const Error& e) {  // a bad categories file: the activity cannot run either
    return e.what();
  }
}

std::string Solution::result() const {
  if (!unsupported.empty()) return "unsupported";
  if (plan.found) return run.success ? "solved" : "unsolved";
  return plan.reason.rfind(kUnsolvable, 0) == 0 ? "unsolvable" : "unsolved";
}

std::string Solution::action_text(Action a) const {
  return spaces.primitive_names.at(static_cast<size_t>(a.primitive)) + "(" +
         spaces.object_names.at(static_cast<size_t>(a.object)) + ")";
}

Solution solve(const ActivityData& activity, const Config& config, const SimulatorMaker& make,
               uint64_t seed, const PlanOptions& options) {
  Solution s;
  s.seed = seed;
  s.unsupported = hosting_problem(activity, config, &s.notes);
  if (!s.unsupported.empty()) return s;
  const ConfiguredWorld model(activity, config);
  s.plan = plan(model.world(), seed, options);
  if (!s.plan.found) return s;
  auto sim = make();
  s.spaces = sim->spaces();
  s.run = execute(*sim, seed, s.plan.actions);
  return s;
}

namespace {

nlohmann::json executed_json(const Solution& s) {
  nlohmann::json j;
  j["executed"] = nlohmann::json::array();
  for (const Action& a : s.run.actions) j["executed"].push_back(s.action_text(a));
  j["steps"] = s.run.actions.size();
  j["failures"] = s.run.failures;
  j["diverged"] = s.run.diverged;
  j["truncated"] = s.run.truncated;
  j["goal_reached"] = s.run.success;
  j["reward"] = s.run.reward;
  j["full_reward"] = s.plan.full_reward;
  if (!s.plan.full_reward) j["reward_reason"] = s.plan.reward_reason;
  j["failed_steps"] = nlohmann::json::array();
  nlohmann::json counts = nlohmann::json::object();
  for (const FailedStep& f : s.run.failed) {
    j["failed_steps"].push_back({{"step", f.step},
                                 {"action", s.action_text(f.action)},
                                 {"reason", f.code},
                                 {"feedback", f.feedback}});
    counts[f.code] = counts.value(f.code, 0) + 1;
  }
  j["failure_counts"] = counts;
  return j;
}

}  // namespace

nlohmann::json solution_json(const Solution& s) {
  if (!s.unsupported.empty())
    return {{"result", "unsupported"},
            {"plan_found", false},
            {"reason", "unsupported: " + s.unsupported},
            {"goal_reached", false}};
  nlohmann::json j{{"result", s.result()},
                   {"plan_found", s.plan.found},
                   {"plan_optimal", s.plan.optimal},
                   {"expanded", s.plan.expanded},
                   {"plan", nlohmann::json::array()},
                   {"plan_length", s.plan.actions.size()}};
  for (const Action& a : s.plan.actions) j["plan"].push_back(s.action_text(a));
  if (s.plan.found) {
    j.update(executed_json(s));
  } else {
    j["reason"] = s.plan.reason;
    j["goal_reached"] = false;
  }
  return j;
}

}  // namespace lithe::world
