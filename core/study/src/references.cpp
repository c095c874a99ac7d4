#include "references.h"

#include <cmath>

#include "lithe/host/files.h"
#include "lithe/sdk/error.h"
#include "report_util.h"

namespace lithe::study::detail {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

PlannerOutcome planner_outcome(const nlohmann::json& j) {
  PlannerOutcome p;
  p.result = j.value("result", "none");
  p.plan_found = j.value("plan_found", false);
  p.plan_optimal = j.value("plan_optimal", false);
  p.goal_reached = j.value("goal_reached", false);
  p.full_reward = j.value("full_reward", false);
  p.plan_length = j.value("plan_length", uint64_t{0});
  p.steps = j.value("steps", uint64_t{0});
  p.reward = json_real(j.value("reward", nlohmann::json()));
  p.reason = j.value("reason", j.value("reward_reason", ""));
  return p;
}

ojson planner_record(const PlannerOutcome& p) {
  ojson j{{"result", p.result}, {"plan_found", p.plan_found}};
  if (p.plan_found)
    j.update(ojson{{"plan_optimal", p.plan_optimal},
                   {"plan_length", p.plan_length},
                   {"steps", p.steps},
                   {"reward", json_number(p.reward)},
                   {"goal_reached", p.goal_reached},
                   {"full_reward", p.full_reward}});
  if (!p.reason.empty()) j[p.plan_found ? "reward_reason" : "reason"] = p.reason;
  return j;
}

void write_references(const fs::path& dir, const std::vector<Reference>& refs) {
  if (refs.empty()) {
    fs::remove(dir / "references.json");  // an earlier attempt's
    return;
  }
  ojson list = ojson::array();
  for (const Reference& r : refs)
    list.push_back({{"activity", r.activity},
                    {"seed", r.seed},
                    {"random_reward", r.random_reward},
                    {"random_success", r.random_success},
                    {"planner", planner_record(r.planner)}});
  write_atomically(dir / "references.json", ojson{{"references", list}}.dump(1) + "\n");
}

std::vector<Reference> read_references(const fs::path& dir) {
  const fs::path file = dir / "references.json";
  std::vector<Reference> refs;
  if (!fs::exists(file)) return refs;
  try {
    const auto j = nlohmann::json::parse(host::read_text(file));
    for (const auto& r : j.at("references"))
      refs.push_back({r.at("activity").get<std::string>(), r.at("seed").get<int64_t>(),
                      r.at("random_reward").get<std::vector<double>>(),
                      r.at("random_success").get<std::vector<uint8_t>>(),
                      planner_outcome(r.at("planner"))});
  } catch (const nlohmann::json::exception& e) {
    throw InvalidArgument(file.string() + ": " + e.what());
  }
  return refs;
}

ojson reference_json(const ReferenceResult& r) {
  return {{"seed", r.seed},
          {"random_policy",
           {{"learner", "random"},
            {"use_mask", false},
            {"episodes", r.episodes},
            {"reward", estimate_json(r.random_reward)},
            {"success_rate", json_number(r.random_success)}}},
          {"planner", planner_record(r.planner)}};
}

ReferenceResult reference_from_json(const std::string& activity, const nlohmann::json& j) {
  ReferenceResult r;
  r.activity = activity;
  r.seed = j.value("seed", int64_t{0});
  const nlohmann::json random = j.value("random_policy", nlohmann::json::object());
  r.episodes = random.value("episodes", uint64_t{0});
  r.random_reward = estimate_of(random.value("reward", nlohmann::json::object()));
  r.random_success = json_real(random.value("success_rate", nlohmann::json()));
  r.planner = planner_outcome(j.value("planner", nlohmann::json::object()));
  return r;
}

std::string random_policy_text(const ReferenceResult& r) {
  if (r.episodes == 0) return "–";
  return with_interval(r.random_reward, 1) + ", " + fixed(100 * r.random_success, 0) + "% success";
}

std::string planner_text(const PlannerOutcome& p) {
  if (!p.plan_found) return "– (" + p.result + (p.reason.empty() ? "" : ": " + p.reason) + ")";
  std::string s = std::to_string(p.steps) + " steps (return " + fixed(p.reward, 1) + ")";
  if (!p.plan_optimal) s += ", not proven shortest";
  if (!p.goal_reached) s += ", goal not reached";
  if (p.goal_reached && !p.full_reward) s += ", not the full reward";
  return s;
}

}  // namespace lithe::study::detail
