// proxy: the PPO benchmark's workload, the semantics of SymbolicSubgoalEnv in the reference
// SB3 anchor, as a lithe simulator, so `lithe bench learner` and studies train on exactly the
// task SB3 is measured on. It ignores the activity it is given.
//
// Each object o has a phase 0..n_phases-1 and a fixed type 0..6 drawn from table_seed. A
// primitive is executable on o iff it is o's type or the next one (mod 7) and o's phase is not
// the last; it advances the phase. An episode draws n_subgoals distinct (object, target
// phase >= 1) pairs; a subgoal pays 200 / n_subgoals the first time its object reaches the
// target phase; a non-executable action pays -1. The episode terminates when every subgoal is
// met and is truncated after max_steps steps.
//
// Text: the state is one token per object, "s<o>_<phase>" (e.g. "s3_0 s4_2 ..."), the goal
// one per subgoal, "g<o>_<phase>". The benchmark's table encoder maps the tokens to the
// anchor's fixed random vectors (bias + sum of state vectors, sum of goal vectors); any other
// encoder (hashing) can read them too.
//
// Parameters: declared once in the .cpp (`lithe plugins`, docs/plugins.md's table).
//
// Version history: 1.0.0 first version.
#ifndef LITHE_PLUGINS_SIMULATOR_PROXY_PROXY_SIMULATOR_H_
#define LITHE_PLUGINS_SIMULATOR_PROXY_PROXY_SIMULATOR_H_

#include <cstdint>
#include <vector>

#include "lithe/sdk/param_table.h"
#include "lithe/sdk/plugin.h"
#include "lithe/sdk/simulator.h"

namespace lithe::plugins {

class ProxySimulator : public Simulator {
 public:
  static PluginInfo info();
  ProxySimulator(const ActivityData& activity, const Params& params);

  const Spaces& spaces() const override { return spaces_; }
  const StepResult& reset(uint64_t seed, const Params& options, uint32_t obs_parts) override;
  const StepResult& step(Action action, uint32_t obs_parts) override;

 private:
  bool executable(int32_t primitive, int32_t object) const;
  void fill(uint32_t parts);
  struct Config {
    int32_t n_objects, n_subgoals, n_phases, max_steps;
    uint64_t table_seed;
  };
  static const ParamTable<Config>& table();
  explicit ProxySimulator(const Config& c);
  int32_t n_objects_, n_subgoals_, n_phases_, max_steps_;
  std::vector<int32_t> type_, phase_, goal_object_, goal_phase_;
  std::vector<uint8_t> achieved_;
  int32_t t_ = 0;
  bool started_ = false, done_ = false;
  Spaces spaces_;
  StepResult res_;
};

}  // namespace lithe::plugins

#endif  // LITHE_PLUGINS_SIMULATOR_PROXY_PROXY_SIMULATOR_H_
