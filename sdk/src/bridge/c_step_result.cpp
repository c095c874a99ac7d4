// Simulator results across the boundary: spaces, observations, infos and step results.
#include <cstddef>
#include <string>
#include <type_traits>

#include "lithe/sdk/detail/c_views.h"
#include "sizes.h"

namespace lithe::bridge {

// Actions and facts cross as arrays of the C structs: the C++ structs must keep their layouts.
static_assert(sizeof(Action) == sizeof(lithe_action) && std::is_standard_layout_v<Action>);
static_assert(sizeof(Fact) == sizeof(lithe_fact) && std::is_standard_layout_v<Fact>);
static_assert(offsetof(Fact, b) == offsetof(lithe_fact, b));

void CSpaces::assign(const Spaces& s) {
  primitive_names_.clear();
  object_names_.clear();
  for (const auto& n : s.primitive_names) primitive_names_.push_back(to_c(n));
  for (const auto& n : s.object_names) object_names_.push_back(to_c(n));
  c_.struct_size = sizeof(lithe_spaces);
  c_.autoreset_mode = static_cast<uint32_t>(s.autoreset);
  c_.n_primitives = s.n_primitives;
  c_.n_objects = s.n_objects;
  c_.primitive_names = primitive_names_.data();
  c_.object_names = object_names_.data();
  c_.activity_object = s.activity_object.data();
  c_.max_episode_steps = s.max_episode_steps;
}

Spaces from_c(const lithe_spaces& c) {
  check_struct_size("spaces", c.struct_size, sizeof(lithe_spaces));
  Spaces s;
  s.autoreset = static_cast<AutoReset>(c.autoreset_mode);
  s.n_primitives = c.n_primitives;
  s.n_objects = c.n_objects;
  for (int32_t i = 0; c.primitive_names && i < c.n_primitives; ++i)
    s.primitive_names.emplace_back(from_c(c.primitive_names[i]));
  for (int32_t i = 0; c.object_names && i < c.n_objects; ++i)
    s.object_names.emplace_back(from_c(c.object_names[i]));
  if (c.activity_object)
    s.activity_object.assign(c.activity_object, c.activity_object + c.n_objects);
  s.max_episode_steps = c.max_episode_steps;
  return s;
}

void observation_to_c(const Observation& o, lithe_observation& c) {
  c.state_text = to_c(o.state_text);
  c.goal_text = to_c(o.goal_text);
  c.facts = reinterpret_cast<const lithe_fact*>(o.facts.data());
  c.n_facts = o.facts.size();
}

void info_to_c(const Info& i, std::vector<lithe_metric>& metrics, lithe_info& c) {
  c.action_mask = i.action_mask.data();
  c.n_actions = i.action_mask.size();
  c.action_executable = i.action_executable ? 1 : 0;
  c.action_succeeded = i.action_succeeded ? 1 : 0;
  c.feedback = to_c(i.feedback);
  c.subgoals_satisfied = i.subgoals_satisfied;
  c.subgoals_total = i.subgoals_total;
  c.success = i.success ? 1 : 0;
  c.episode_step = i.episode_step;
  metrics.clear();
  for (const auto& m : i.metrics) metrics.push_back(lithe_metric{m.key.c_str(), m.value});
  c.metrics = metrics.data();
  c.n_metrics = metrics.size();
}

void observation_from_c(const lithe_observation& c, Observation& o) {
  o.state_text.assign(from_c(c.state_text));
  o.goal_text.assign(from_c(c.goal_text));
  const auto* f = reinterpret_cast<const Fact*>(c.facts);
  o.facts.assign(f, f + (f ? c.n_facts : 0));
}

void info_from_c(const lithe_info& c, Info& i) {
  i.action_mask.assign(c.action_mask, c.action_mask + (c.action_mask ? c.n_actions : 0));
  i.action_executable = c.action_executable != 0;
  i.action_succeeded = c.action_succeeded != 0;
  i.feedback.assign(from_c(c.feedback));
  i.subgoals_satisfied = c.subgoals_satisfied;
  i.subgoals_total = c.subgoals_total;
  i.success = c.success != 0;
  i.episode_step = c.episode_step;
  i.metrics.resize(c.metrics ? c.n_metrics : 0);
  for (size_t k = 0; k < i.metrics.size(); ++k) {
    i.metrics[k].key.assign(c.metrics[k].key ? c.metrics[k].key : "");
    i.metrics[k].value = c.metrics[k].value;
  }
}

void CStepResult::assign(const StepResult& r) {
  observation_to_c(r.observation, c_.observation);
  c_.reward = r.reward;
  c_.terminated = r.terminated ? 1 : 0;
  c_.truncated = r.truncated ? 1 : 0;
  info_to_c(r.info, metrics_, c_.info);
}

void from_c(const lithe_step_result& c, StepResult& r) {
  observation_from_c(c.observation, r.observation);
  r.reward = c.reward;
  r.terminated = c.terminated != 0;
  r.truncated = c.truncated != 0;
  info_from_c(c.info, r.info);
}

}  // namespace lithe::bridge
