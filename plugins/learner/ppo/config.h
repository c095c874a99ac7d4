// The ppo learner's parameters, declared once (config.cpp): the table gives info()'s list,
// the typed Config below, `lithe plugins` and through it the tables of docs/ppo.md and
// docs/plugins.md.
#ifndef LITHE_PLUGINS_LEARNER_PPO_CONFIG_H_
#define LITHE_PLUGINS_LEARNER_PPO_CONFIG_H_

#include <cstdint>
#include <string>
#include <vector>

#include "lithe/sdk/param_table.h"
#include "policy.h"

namespace lithe::ppo {

enum class Schedule { Constant, Linear };  // SB3's constant or linear schedule
enum class Input { Auto, Dense, Sparse };  // the first layer's input form
enum class Observe { Concat, Sum };        // how the state and goal vectors are combined

struct Config {
  double learning_rate, clip_range, clip_range_vf, ent_coef, vf_coef, max_grad_norm, target_kl,
      gamma, gae_lambda;
  Schedule lr_schedule, clip_range_schedule;
  bool normalize_advantage, use_mask, share_features, joint_action;
  int64_t n_steps, batch_size, n_epochs, n_envs, stats_window_size;
  Input input;
  Observe observation;
  std::vector<int32_t> net_arch, net_arch_pi, net_arch_vf;
  Activation activation;
  ObjectHead object_head;
  uint64_t seed;

  // The declaration of every parameter.
  static const ParamTable<Config>& table();
  // Read and checked for what single parameters cannot say (throws lithe::InvalidArgument).
  explicit Config(const Params& p);
  Config() = default;

  // The hidden widths after net_arch's override.
  const std::vector<int32_t>& pi() const { return net_arch.empty() ? net_arch_pi : net_arch; }
  const std::vector<int32_t>& vf() const { return net_arch.empty() ? net_arch_vf : net_arch; }
  bool sum_texts() const { return observation == Observe::Sum; }
  bool sparse_input(bool encoder_has_sparse) const {
    return input == Input::Sparse || (input == Input::Auto && encoder_has_sparse);
  }
};

}  // namespace lithe::ppo

#endif  // LITHE_PLUGINS_LEARNER_PPO_CONFIG_H_
