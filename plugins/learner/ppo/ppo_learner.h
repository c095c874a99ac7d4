// ppo: Stable-Baselines3's PPO (v2.4.1 semantics, names and defaults) on Eigen, for the
// paper's text observations: the encoder's vectors of the state and goal texts in, a
// (primitive, object) action out. docs/ppo.md documents every parameter, the object heads, the
// checkpoint and every transfer option.
//
// Version history: 1.0.0 first version. 1.1.0 action_head joint; checkpoints (format 2) carry
// a transfer's phase state and source policy.
#ifndef LITHE_PLUGINS_LEARNER_PPO_PPO_LEARNER_H_
#define LITHE_PLUGINS_LEARNER_PPO_PPO_LEARNER_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "checkpoint.h"
#include "lithe/sdk/learner.h"
#include "lithe/sdk/plugin.h"
#include "loss.h"
#include "policy.h"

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
  const ppo::ActorCritic<float>* policy() const { return policy_ ? &*policy_ : nullptr; }
  double value(const Spaces& spaces, const Observation& observation, Encoder& encoder);

 private:
  struct Config;
  struct Rollout;
  struct EnvSlot;

  void ensure_policy(const Spaces& spaces, Encoder& encoder);
  ppo::Architecture architecture_for(const Spaces& spaces, Encoder& encoder) const;
  void apply_transfer(const ppo::Checkpoint& source);
  void set_names(const Spaces& spaces, Encoder& encoder);
  void encode(const Observation& obs, Encoder& encoder, EnvSlot& slot);
  // One SB3 train(): n_epochs over the rollout; appends the train/ metrics.
  void update(Rollout& r, double progress_remaining, std::vector<Metric>& metrics);
  ppo::Batch<float> single(const Observation& observation, Encoder& encoder);
  void adam_step(double lr, const std::vector<uint8_t>& frozen);
  void load_state(const ppo::Checkpoint& c);
  void set_source(const ppo::Architecture& arch, const ppo::Buffer<float>& params);

  Params params_;
  std::shared_ptr<const Config> cfg_;
  std::optional<ppo::ActorCritic<float>> policy_;
  ppo::Buffer<float> grad_, adam_m_, adam_v_;
  std::vector<int64_t> adam_steps_;
  std::mt19937_64 rng_;
  uint64_t num_timesteps_ = 0, episodes_ = 0, n_updates_ = 0, iterations_ = 0;
  uint64_t encoder_fingerprint_ = 0;
  std::vector<std::string> names_for_;  // object names the name vectors were made for
  // Transfer: the source waiting for the target's spaces, then the phase counters.
  std::optional<ppo::Checkpoint> pending_source_;
  std::string pending_path_;
  TransferOptions transfer_;
  bool transferred_ = false;
  uint64_t updates_since_transfer_ = 0;
  std::optional<ppo::ActorCritic<float>> source_policy_;  // for kl_to_source
  double rollout_seconds_ = 0, update_seconds_ = 0, update_flops_ = 0;
  double rollout_cpu_seconds_ = 0, update_cpu_seconds_ = 0;  // this thread's CPU time
};

}  // namespace lithe::plugins

#endif  // LITHE_PLUGINS_LEARNER_PPO_PPO_LEARNER_H_
