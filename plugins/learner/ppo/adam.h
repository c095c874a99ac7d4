// The optimiser step (torch's clip_grad_norm_ and Adam, as SB3's PPO uses them).
#ifndef LITHE_PLUGINS_LEARNER_PPO_ADAM_H_
#define LITHE_PLUGINS_LEARNER_PPO_ADAM_H_

#include <cstdint>
#include <vector>

#include "policy.h"
#include "state.h"

namespace lithe::ppo {

// Zeroed Adam state for a network.
AdamState fresh_adam(const ActorCritic<float>& net);

// Clips `grad` to a global norm of max_grad_norm (0 = no clipping) over the tensors that are not
// frozen, then one Adam step of those tensors (frozen[k] != 0: tensor k stays fixed and does
// not count a step).
void adam_step(ActorCritic<float>& net, Buffer<float>& grad, AdamState& adam, double lr,
               double max_grad_norm, const std::vector<uint8_t>& frozen);

}  // namespace lithe::ppo

#endif  // LITHE_PLUGINS_LEARNER_PPO_ADAM_H_
