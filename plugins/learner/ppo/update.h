// The update (SB3's PPO.train, CleanRL's "optimizing the policy and value network"): n_epochs
// passes of shuffled minibatches over the rollout, each the loss (loss.h), its gradient through
// the network (policy.h) and an Adam step (adam.h).
#ifndef LITHE_PLUGINS_LEARNER_PPO_UPDATE_H_
#define LITHE_PLUGINS_LEARNER_PPO_UPDATE_H_

#include <cstdint>
#include <vector>

#include "config.h"
#include "lithe/sdk/types.h"
#include "rollout.h"
#include "state.h"

namespace lithe::ppo {

// What changes from one update to the next: the schedules' values and a transfer's phase.
struct UpdatePlan {
  double learning_rate = 0, clip_range = 0;
  double kl_coef = 0;           // > 0: KL(source || policy) on the primitive head
  std::vector<uint8_t> frozen;  // per tensor: fixed in this update
};

// The plan of the next update: SB3's schedules at `progress_remaining`, and while a transfer
// is in progress its learning rate, its frozen tensors (freeze_trunk_updates,
// critic_warmup_updates) and kl_to_source decayed by kl_decay per update.
UpdatePlan plan_update(const Config& cfg, const LearnerState& state, double progress_remaining);

// One update of state.policy on the rollout `r` (GAE done); `source` is the policy kl_coef pulls
// towards. Counts the epochs in state.n_updates and the floating-point operations in `flops`,
// and appends SB3's train/ metrics.
void update(const Config& cfg, const UpdatePlan& plan, RolloutBuffer& r, LearnerState& state,
            Buffer<float>& grad, double& flops, std::vector<Metric>& metrics);

}  // namespace lithe::ppo

#endif  // LITHE_PLUGINS_LEARNER_PPO_UPDATE_H_
