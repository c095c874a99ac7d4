// Rollout collection (SB3's collect_rollouts and RolloutBuffer, CleanRL's rollout loop): the
// n_envs simulators stepped in lock-step with actions sampled from the policy, the transitions
// stored column by column, and the advantages by GAE.
#ifndef LITHE_PLUGINS_LEARNER_PPO_ROLLOUT_H_
#define LITHE_PLUGINS_LEARNER_PPO_ROLLOUT_H_

#include <cstdint>
#include <deque>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "config.h"
#include "lithe/sdk/encoder.h"
#include "lithe/sdk/learner.h"
#include "lithe/sdk/simulator.h"
#include "policy.h"
#include "state.h"

namespace lithe::ppo {

// One environment: its simulator, its current observation as the network's input (dense, or
// sparse indices and values) and the running episode's tallies.
struct EnvSlot {
  std::unique_ptr<Simulator> sim;
  Buffer<float> dense;
  std::vector<uint32_t> index;
  Buffer<float> value;
  std::string goal_text;  // the goal's encoding is cached: goals rarely change in an episode
  bool goal_ready = false;
  Buffer<float> goal_dense;
  SparseVector goal_sparse;
  std::vector<uint8_t> mask;
  double reward = 0;
  int32_t length = 0, invalid = 0;
  std::vector<Metric> metrics;  // the episode's step metrics, summed
  bool sparse = false;
};

// The observation's state and goal texts as the network's input in `slot` (concatenated, or
// summed with `sum_texts`), in the slot's form (dense or sparse).
void encode_observation(const Observation& obs, Encoder& encoder, bool sum_texts, EnvSlot& slot);
// Appends a slot's input as one column of `batch` (dense batches must be sized already).
void append_column(const EnvSlot& slot, Batch<float>& batch, Eigen::Index col);

// Samples from log-probabilities (masked entries are -inf); the most probable entry.
int32_t sample(const float* logp, int32_t n, std::mt19937_64& rng);
int32_t argmax(const float* logp, int32_t n);
// The primitive mask (executable on some object) from the simulator's flat (primitive, object)
// mask.
void primitive_mask(const std::vector<uint8_t>& flat, int32_t np, int32_t no, uint8_t* out);

// The transitions of one rollout, index t * n_envs + e.
struct RolloutBuffer {
  size_t n = 0, used = 0;
  int32_t np = 0, no = 0;  // logits of the first head; objects (0 with a joint head)
  bool sparse = false, masked = false;
  Batch<float> obs;  // dense D x n, or sparse
  std::vector<int32_t> primitive, object;
  Buffer<float> log_prob, value, reward, advantage, returns;
  std::vector<uint8_t> episode_start, primitive_mask, object_mask;
  Buffer<float> source_log_prob;  // kl_to_source: the source's primitive log-probabilities

  void reset(size_t size, int32_t dim, int32_t first_head, int32_t objects, bool sparse_input,
             bool use_mask);
  // Columns idx[first], ..., idx[last - 1] of the observations as a batch.
  void gather(const std::vector<size_t>& idx, size_t first, size_t last, Batch<float>& out) const;
  // GAE(gamma, lambda) over (n_steps, n_envs) with the values of the states after the rollout
  // and whether each environment's last step ended its episode; returns = advantage + value.
  void compute_returns_and_advantage(const Row<float>& last_values,
                                     const std::vector<uint8_t>& last_done, size_t n_envs,
                                     double gamma, double gae_lambda);
};

// The lock-step environments of one train() call, with its step and episode counts and the
// window of recent episodes for rollout/ep_rew_mean.
class RolloutCollector {
 public:
  RolloutCollector(const Config& cfg, EnvSource& envs, Encoder& encoder, LearnerState& state,
                   TrainCallbacks& callbacks, const Budget& budget);
  const Spaces& spaces() const { return spaces_; }
  // Resets every environment for the policy's input form; call once the policy exists.
  void start(bool sparse_input);
  bool budget_left() const;
  // Fills `buf` with n_steps steps of every environment. False when a callback or the budget
  // stopped the rollout early: SB3 does not train on a rollout cut short.
  bool collect(const ActorCritic<float>& net, RolloutBuffer& buf);
  // GAE with the policy's values of the environments' current states.
  void finish(const ActorCritic<float>& net, RolloutBuffer& buf);
  // SB3's progress_remaining: 1 at the start of the budget, 0 at its end.
  double progress_remaining() const;
  uint64_t steps() const { return steps_; }
  // rollout/ep_rew_mean and rollout/ep_len_mean over the window (none before an episode ends).
  std::vector<Metric> episode_metrics() const;

 private:
  void reset(EnvSlot& slot);
  void sample_action(const Forward<float>& fw, size_t e, RolloutBuffer& buf, size_t i,
                     Action& action);
  // Steps environment `e`; false when a callback or the budget says stop.
  bool step(size_t e, const Action& action, RolloutBuffer& buf, size_t i);
  void current_batch(int32_t input_dim, Batch<float>& batch) const;
  float value_of(const ActorCritic<float>& net, const EnvSlot& slot) const;

  const Config& cfg_;
  Encoder& encoder_;
  LearnerState& state_;
  TrainCallbacks& callbacks_;
  const Budget& budget_;
  std::vector<EnvSlot> slots_;
  Spaces spaces_;
  uint32_t parts_;
  uint64_t steps_ = 0, episodes_ = 0;
  std::deque<std::pair<double, int32_t>> window_;  // (reward, length) of the last episodes
  std::vector<uint8_t> last_done_;                 // SB3's _last_episode_starts
  const ActorCritic<float>* net_ = nullptr;        // during collect(): for value_of
  Batch<float> cur_;
  Forward<float> fw_;
  Buffer<float> lp_, lo_;
};

}  // namespace lithe::ppo

#endif  // LITHE_PLUGINS_LEARNER_PPO_ROLLOUT_H_
