// Everything the ppo learner carries from one train() to the next: the policy and its Adam
// state, the counters, the random generator, the encoder it was made for and a transfer in
// progress. The learner holds one LearnerState, a checkpoint is one LearnerState
// (checkpoint.h writes and reads it whole through one field list), so a new piece of state is
// one member here and one line in that list.
#ifndef LITHE_PLUGINS_LEARNER_PPO_STATE_H_
#define LITHE_PLUGINS_LEARNER_PPO_STATE_H_

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "lithe/sdk/params.h"
#include "policy.h"

namespace lithe::ppo {

// The transfer options of init_from (docs/ppo.md); specs() declares them, from_params reads them.
struct TransferOptions {
  bool keep_primitive_head = false;
  bool reset_value_head = false;
  int64_t freeze_trunk_updates = 0;
  int64_t critic_warmup_updates = 0;
  double kl_to_source = 0.0;
  double kl_decay = 1.0;
  double learning_rate = 0.0;  // 0: the learner's own
  static std::vector<ParamSpec> specs();
  static TransferOptions from_params(const Params& checked);
};

// Adam's moments and its per-tensor step counts (frozen tensors do not step).
struct AdamState {
  Buffer<float> m, v;
  std::vector<int64_t> steps;
};

struct LearnerState {
  Params hyperparameters;                    // the learner's parameters, every declared one
  std::optional<ActorCritic<float>> policy;  // null before the first train, act or load
  AdamState adam;
  uint64_t num_timesteps = 0, episodes = 0, n_updates = 0, iterations = 0;
  std::mt19937_64 rng;  // sampling and minibatch order; saved in its standard text form
  uint32_t encoder_dim = 0;
  uint64_t encoder_fingerprint = 0;
  // A transfer in progress (format 2 on): its options, the updates since init_from (the phase
  // counters and kl_decay's progress) and the source policy kl_to_source pulls towards.
  bool transferred = false;
  TransferOptions transfer;
  uint64_t updates_since_transfer = 0;
  std::optional<ActorCritic<float>> source;
};

}  // namespace lithe::ppo

#endif  // LITHE_PLUGINS_LEARNER_PPO_STATE_H_
