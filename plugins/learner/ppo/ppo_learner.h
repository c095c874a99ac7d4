// ppo: Stable-Baselines3's PPO (v2.4.1 semantics, names and defaults) on Eigen, for the
// paper's text observations: the encoder's vectors of the state and goal texts in, a
// (primitive, object) action out. docs/ppo.md documents every parameter, the object heads, the
// checkpoint and every transfer option.
//
// The files follow SB3's split: config (the parameters, declared once), policy (the network),
// rollout (collection and GAE), loss and update (the epochs of minibatches), adam (the
// optimiser step), transfer (init_from), state and checkpoint (what is saved, and the file).
// This class only puts them together, in the order of CleanRL's ppo.py.
//
// Version history: 1.0.0 first version. 1.1.0 action_head joint; checkpoints (format 2) carry
// a transfer's phase state and source policy.
#ifndef LITHE_PLUGINS_LEARNER_PPO_PPO_LEARNER_H_
#define LITHE_PLUGINS_LEARNER_PPO_PPO_LEARNER_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "config.h"
#include "lithe/sdk/learner.h"
#include "lithe/sdk/plugin.h"
#include "policy.h"
#include "state.h"

namespace lithe::plugins {

using ppo::TransferOptions;  // the options of init_from, saved in checkpoints

class PpoLearner : public Learner {
 public:
  static PluginInfo info();
  explicit PpoLearner(const Params& params);

  void train(EnvSource& envs, Encoder& encoder, const Budget& budget,
             TrainCallbacks& callbacks) override;
  Action act(const Spaces& spaces, const Observation& observation, const Info& info,
             Encoder& encoder, bool deterministic) override;
  void save(const std::string& path) override;
  void load(const std::string& path) override;
  void init_from(const std::string& path, const Params& options) override;

  // For tests and the bench: the network (null before the first train/act/load) and the value
  // of an observation.
  const ppo::ActorCritic<float>* policy() const {
    return state_.policy ? &*state_.policy : nullptr;
  }
  double value(const Spaces& spaces, const Observation& observation, Encoder& encoder);

 private:
  // Where the time went (`lithe bench learner`), over the learner's life; not saved.
  struct Timings {
    double rollout_seconds = 0, update_seconds = 0, update_flops = 0;
    double rollout_cpu_seconds = 0, update_cpu_seconds = 0;  // this thread's CPU time
  };

  // Builds the policy for these spaces (applying a pending init_from) or checks that the
  // existing one fits them and the encoder.
  void ensure_policy(const Spaces& spaces, Encoder& encoder);
  void create_policy(const Spaces& spaces, Encoder& encoder, uint64_t fingerprint);
  void set_names(const Spaces& spaces, Encoder& encoder);
  ppo::Batch<float> single(const Observation& observation, Encoder& encoder);

  ppo::Config cfg_;
  ppo::LearnerState state_;  // everything save() writes and load() reads
  ppo::Buffer<float> grad_;
  std::vector<std::string> names_for_;  // object names the name vectors were made for
  // init_from: the source waiting for the target's spaces (the next train or act).
  std::optional<ppo::LearnerState> pending_source_;
  std::string pending_path_;
  TransferOptions pending_options_;
  Timings timings_;
};

}  // namespace lithe::plugins

#endif  // LITHE_PLUGINS_LEARNER_PPO_PPO_LEARNER_H_
