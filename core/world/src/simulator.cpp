#include "lithe/world/simulator.h"

#include "lithe/activity/text.h"
#include "lithe/sdk/error.h"

namespace lithe::world {

HouseholdSimulator::HouseholdSimulator(const ActivityData& activity, const Config& config,
                                       const KinematicsFactory& make_kinematics)
    : model_(activity, config),
      kinematics_(make_kinematics(world_)),
      episode_(world_, *kinematics_),
      goal_(world_.activity(), config.reward_option, config.pairs) {
  spaces_.n_primitives = kNumPrimitives;
  spaces_.n_objects = world_.n_actions_objects();
  for (int p = 0; p < kNumPrimitives; ++p)
    spaces_.primitive_names.emplace_back(primitive_name(Primitive(p)));
  for (int o : world_.action_objects()) {
    spaces_.object_names.push_back(world_.object(o).display);
    spaces_.activity_object.push_back(o);
  }
  spaces_.max_episode_steps = config.max_steps;
}

const StepResult& HouseholdSimulator::reset(uint64_t seed, const Params&, uint32_t parts) {
  episode_.reset(seed);
  active_ = true;
  changed();
  const GoalModel::Progress p = goal_.progress(episode_);
  progress_ = p.fraction();
  result_.reward = 0;
  result_.terminated = result_.truncated = false;
  Info& info = result_.info;
  info.action_executable = info.action_succeeded = true;
  info.feedback.assign("the episode starts");
  info.subgoals_satisfied = p.satisfied;
  info.subgoals_total = p.total;
  info.success = goal_.holds(episode_);
  info.episode_step = 0;
  last_failure_ = Failure::None;
  set_failure_metric(Failure::None);
  observe(parts);
  return result_;
}

const StepResult& HouseholdSimulator::step(Action action, uint32_t parts) {
  if (action.primitive < 0 || action.primitive >= kNumPrimitives || action.object < 0 ||
      action.object >= spaces_.n_objects)
    throw InvalidArgument("action (" + std::to_string(action.primitive) + ", " +
                          std::to_string(action.object) + ") is outside the space of " +
                          std::to_string(kNumPrimitives) + " primitives x " +
                          std::to_string(spaces_.n_objects) + " objects");
  if (!active_)
    throw StateError(result_.info.episode_step > 0 || result_.terminated || result_.truncated
                         ? "the episode has ended; call reset"
                         : "step before reset");
  Info& info = result_.info;
  const int object = world_.action_objects()[static_cast<size_t>(action.object)];
  const Episode::Outcome out = episode_.apply(Primitive(action.primitive), object, info.feedback);
  ++info.episode_step;
  info.action_executable = out.executable;
  info.action_succeeded = out.succeeded;
  last_failure_ = out.failure;
  set_failure_metric(out.failure);
  if (out.executable) {
    changed();
    const GoalModel::Progress p = goal_.progress(episode_);
    const double now = p.fraction();
    result_.reward = world_.config().reward_scale * (now - progress_);
    progress_ = now;
    info.subgoals_satisfied = p.satisfied;
    info.subgoals_total = p.total;
    info.success = goal_.holds(episode_);
  } else {
    result_.reward = -1.0;
  }
  result_.terminated = info.success;
  result_.truncated = !result_.terminated && info.episode_step >= world_.config().max_steps;
  active_ = !result_.terminated && !result_.truncated;
  observe(parts);
  return result_;
}

// Parts are recomputed only when the state changed since they were last made: a
// non-executable action leaves the observation as it was.
void HouseholdSimulator::observe(uint32_t parts) {
  Observation& obs = result_.observation;
  const bool want_facts = parts & kObsFacts, want_text = parts & kObsText;
  if (!want_facts) {
    obs.facts.clear();
    facts_fresh_ = false;
  }
  if ((want_facts && !facts_fresh_) || (want_text && !text_facts_fresh_)) {
    // Facts go straight into the observation; without kObsFacts into scratch.
    episode_.facts(want_facts ? obs.facts : scratch_facts_, want_text ? &text_facts_ : nullptr);
    facts_fresh_ = want_facts;
    text_facts_fresh_ = want_text;
    text_fresh_ = false;
  }
  if (!want_text) {
    obs.state_text.clear();
    obs.goal_text.clear();
    text_fresh_ = false;
  } else {
    if (!text_fresh_) {
      activity::render_facts(text_facts_.data(), text_facts_.size(), spaces_.object_names,
                             obs.state_text);
      facts_text_size_ = obs.state_text.size();
      text_fresh_ = true;
    }
    if (world_.config().feedback_in_state) {
      obs.state_text.resize(facts_text_size_);
      if (last_failure_ != Failure::None)
        obs.state_text.append(obs.state_text.empty() ? "" : " ")
            .append("The last action failed: ")
            .append(result_.info.feedback)
            .append(".");
    }
    // The goal text never changes: copied when text is asked for after it was not.
    if (obs.goal_text.empty()) obs.goal_text = world_.activity().goal_text;
  }
  std::vector<uint8_t>& mask = result_.info.action_mask;
  if (!(parts & kObsMask)) {
    mask.clear();
    mask_fresh_ = false;
  } else if (!mask_fresh_) {
    const ActionSets sets = episode_.executable();
    const auto& act = world_.action_objects();
    const size_t n = act.size();
    mask.resize(static_cast<size_t>(kNumPrimitives) * n);
    for (size_t p = 0; p < static_cast<size_t>(kNumPrimitives); ++p)
      for (size_t j = 0; j < n; ++j) mask[p * n + j] = test(sets[p], act[j]) ? 1 : 0;
    mask_fresh_ = true;
  }
}

// The step's metrics: failure/<code> = 1 for a failure, else none. The key's buffer is kept
// between steps (moved out before the vector is cleared, moved back in), so steps allocate
// nothing once a key of each length has been seen.
void HouseholdSimulator::set_failure_metric(Failure f) {
  std::vector<Metric>& m = result_.info.metrics;
  if (!m.empty()) spare_key_ = std::move(m.front().key);
  m.clear();
  if (f == Failure::None) return;
  spare_key_.assign(failure_metric(f));
  m.push_back(Metric{std::move(spare_key_), 1.0});
}

void HouseholdSimulator::changed() {
  facts_fresh_ = text_facts_fresh_ = text_fresh_ = mask_fresh_ = false;
}

}  // namespace lithe::world
