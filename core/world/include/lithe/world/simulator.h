// HouseholdSimulator: a lithe::Simulator over the shared episode logic and any backend's
// Kinematics. The symbolic plugin is this class with SymbolicKinematics; the Simbody plugin is
// this class with its physics Kinematics. It owns the reward (the paper's), termination,
// truncation, observation parts and the action mask.
//
// Reward: -1 for a non-executable action; otherwise c * (g(s') - g(s)) / |subgoals|, where g
// counts satisfied literals of the grounded subgoals (upstream's option 0, or the option with
// the largest satisfied fraction). Terminated when the full goal formula holds; truncated after
// max_steps steps. A failed step's reason is its metric failure/<code> = 1 (failure.h).
#ifndef LITHE_WORLD_SIMULATOR_H_
#define LITHE_WORLD_SIMULATOR_H_

#include <memory>
#include <string>
#include <vector>

#include "lithe/sdk/simulator.h"
#include "lithe/world/episode.h"
#include "lithe/world/goal.h"
#include "lithe/world/kinematics.h"
#include "lithe/world/world.h"

namespace lithe::world {

class HouseholdSimulator : public Simulator {
 public:
  // Categories come from config.categories (the built-in table when empty).
  HouseholdSimulator(const ActivityData& activity, const Config& config,
                     const KinematicsFactory& make_kinematics);

  const Spaces& spaces() const override { return spaces_; }
  const StepResult& reset(uint64_t seed, const Params& options = {},
                          uint32_t obs_parts = kObsAll) override;
  const StepResult& step(Action action, uint32_t obs_parts = kObsAll) override;

  const World& world() const { return world_; }
  const Episode& episode() const { return episode_; }
  Kinematics& kinematics() { return *kinematics_; }

 private:
  void observe(uint32_t parts);
  void changed();  // the state changed: every observation part is stale
  void set_failure_metric(Failure f);
  std::string spare_key_;
  ConfiguredWorld model_;
  const World& world_ = model_.world();
  std::unique_ptr<Kinematics> kinematics_;
  Episode episode_;
  GoalModel goal_;
  Spaces spaces_;
  StepResult result_;
  std::vector<Fact> scratch_facts_, text_facts_;
  // Which observation parts describe the current state (a non-executable step keeps them).
  bool facts_fresh_ = false, text_facts_fresh_ = false, text_fresh_ = false, mask_fresh_ = false;
  size_t facts_text_size_ = 0;  // state_text's length without the feedback sentence
  Failure last_failure_ = Failure::None;
  bool active_ = false;
  double progress_ = 0;  // g(s) / |subgoals|
};

}  // namespace lithe::world

#endif  // LITHE_WORLD_SIMULATOR_H_
