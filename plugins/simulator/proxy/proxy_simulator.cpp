#include "proxy_simulator.h"

#include <random>
#include <string>

namespace lithe::plugins {

PluginInfo ProxySimulator::info() {
  return {/*short_name=*/"proxy",
          /*long_name=*/"PPO benchmark proxy workload",
          /*version=*/"1.0.0",
          /*description=*/
          "The tiny symbolic subgoal world SB3's PPO is measured on (objects with phases, three "
          "subgoals, 64 steps); ignores the activity.",
          /*params=*/table().specs()};
}

const ParamTable<ProxySimulator::Config>& ProxySimulator::table() {
  static const ParamTable<Config> declared = [] {
    ParamTable<Config> t;
    t.add(param_int("n_objects", 20, "objects", 1, 1000), &Config::n_objects);
    t.add(param_int("n_subgoals", 3, "subgoals per episode", 1, 1000), &Config::n_subgoals);
    t.add(param_int("n_phases", 4, "phases per object", 2, 100), &Config::n_phases);
    t.add(param_int("max_steps", 64, "steps after which an episode is truncated", 1),
          &Config::max_steps);
    t.add(param_int("table_seed", 0, "seed of the object types", 0), &Config::table_seed);
    return t;
  }();
  return declared;
}

ProxySimulator::ProxySimulator(const ActivityData& /*activity*/, const Params& p)
    : ProxySimulator(table().read(p)) {}

ProxySimulator::ProxySimulator(const Config& c)
    : n_objects_(c.n_objects),
      n_subgoals_(c.n_subgoals),
      n_phases_(c.n_phases),
      max_steps_(c.max_steps) {
  if (n_subgoals_ > n_objects_)
    throw InvalidArgument("proxy: n_subgoals (" + std::to_string(n_subgoals_) +
                          ") exceeds n_objects (" + std::to_string(n_objects_) + ")");
  std::mt19937_64 rng(c.table_seed);
  for (int32_t o = 0; o < n_objects_; ++o)
    type_.push_back(static_cast<int32_t>(rng() % kNumPrimitives));
  spaces_.n_objects = n_objects_;
  for (int i = 0; i < kNumPrimitives; ++i)
    spaces_.primitive_names.emplace_back(primitive_name(static_cast<Primitive>(i)));
  for (int32_t o = 0; o < n_objects_; ++o) {
    spaces_.object_names.push_back("object_" + std::to_string(o));
    spaces_.activity_object.push_back(o);
  }
  spaces_.max_episode_steps = max_steps_;
}

bool ProxySimulator::executable(int32_t prim, int32_t obj) const {
  const int32_t typ = type_[static_cast<size_t>(obj)];
  return (prim == typ || prim == (typ + 1) % kNumPrimitives) &&
         phase_[static_cast<size_t>(obj)] < n_phases_ - 1;
}

const StepResult& ProxySimulator::reset(uint64_t seed, const Params&, uint32_t parts) {
  std::mt19937_64 rng(seed);
  t_ = 0;
  phase_.assign(static_cast<size_t>(n_objects_), 0);
  std::vector<int32_t> objects(static_cast<size_t>(n_objects_));
  for (int32_t o = 0; o < n_objects_; ++o) objects[static_cast<size_t>(o)] = o;
  goal_object_.clear();
  goal_phase_.clear();
  for (int32_t k = 0; k < n_subgoals_; ++k) {  // distinct objects: a partial Fisher-Yates
    const auto j = static_cast<size_t>(k) + rng() % static_cast<uint64_t>(n_objects_ - k);
    std::swap(objects[static_cast<size_t>(k)], objects[j]);
    goal_object_.push_back(objects[static_cast<size_t>(k)]);
    goal_phase_.push_back(1 + static_cast<int32_t>(rng() % static_cast<uint64_t>(n_phases_ - 1)));
  }
  achieved_.assign(static_cast<size_t>(n_subgoals_), 0);
  started_ = true;
  done_ = false;
  res_ = StepResult{};
  res_.info.action_executable = true;
  fill(parts);
  return res_;
}

const StepResult& ProxySimulator::step(Action a, uint32_t parts) {
  if (!started_ || done_) throw StateError("proxy: reset first");
  if (a.primitive < 0 || a.primitive >= kNumPrimitives || a.object < 0 || a.object >= n_objects_)
    throw InvalidArgument("proxy: action (" + std::to_string(a.primitive) + ", " +
                          std::to_string(a.object) + ") outside 7 x " + std::to_string(n_objects_));
  ++t_;
  const bool valid = executable(a.primitive, a.object);
  double reward = 0;
  if (valid) {
    const int32_t ph = ++phase_[static_cast<size_t>(a.object)];
    for (size_t k = 0; k < goal_object_.size(); ++k)
      if (!achieved_[k] && goal_object_[k] == a.object && ph >= goal_phase_[k]) {
        achieved_[k] = 1;
        reward += 200.0 / n_subgoals_;
      }
  } else {
    reward = -1.0;
  }
  int32_t met = 0;
  for (uint8_t x : achieved_) met += x;
  res_.reward = reward;
  res_.terminated = met == n_subgoals_;
  res_.truncated = !res_.terminated && t_ >= max_steps_;
  done_ = res_.terminated || res_.truncated;
  res_.info.action_executable = valid;
  res_.info.action_succeeded = valid;
  res_.info.feedback = valid ? "" : "not executable";
  fill(parts);
  return res_;
}

void ProxySimulator::fill(uint32_t parts) {
  Observation& obs = res_.observation;
  obs.state_text.clear();
  obs.goal_text.clear();
  obs.facts.clear();
  if (parts & kObsText) {
    for (int32_t o = 0; o < n_objects_; ++o)
      obs.state_text += (o ? " s" : "s") + std::to_string(o) + "_" +
                        std::to_string(phase_[static_cast<size_t>(o)]);
    for (size_t k = 0; k < goal_object_.size(); ++k)
      obs.goal_text +=
          (k ? " g" : "g") + std::to_string(goal_object_[k]) + "_" + std::to_string(goal_phase_[k]);
  }
  res_.info.action_mask.clear();
  if (parts & kObsMask) {
    res_.info.action_mask.resize(static_cast<size_t>(kNumPrimitives * n_objects_));
    for (int32_t p = 0; p < kNumPrimitives; ++p)
      for (int32_t o = 0; o < n_objects_; ++o)
        res_.info.action_mask[static_cast<size_t>(p * n_objects_ + o)] = executable(p, o) ? 1 : 0;
  }
  int32_t met = 0;
  for (uint8_t x : achieved_) met += x;
  res_.info.subgoals_satisfied = met;
  res_.info.subgoals_total = n_subgoals_;
  res_.info.success = met == n_subgoals_;
  res_.info.episode_step = t_;
}

}  // namespace lithe::plugins

LITHE_SIMULATOR_PLUGIN(lithe::plugins::ProxySimulator)
