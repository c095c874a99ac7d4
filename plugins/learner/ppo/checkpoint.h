// The ppo learner's checkpoint file: a versioned, checksummed binary record of everything
// training needs to continue or transfer (weights, Adam state, counters, hyperparameters, the
// spaces' sizes, the encoder's dimension and fingerprint, and a transfer's phase state).
//
// Layout: "LITHEPPO" (8 bytes), format version (u32), payload length (u64), payload,
// FNV-1a-64 of the payload (u64). Numbers are little-endian; the payload is a sequence of
// typed fields written and read in the same order (Writer / Reader below). Version 2 added the
// joint action head flag (after the architecture's other fields) and the transfer state (at the
// end); version 1 files still load, as factored policies with no transfer in progress.
#ifndef LITHE_PLUGINS_LEARNER_PPO_CHECKPOINT_H_
#define LITHE_PLUGINS_LEARNER_PPO_CHECKPOINT_H_

#include <cstdint>
#include <string>
#include <vector>

#include "lithe/sdk/params.h"
#include "policy.h"

namespace lithe::ppo {

constexpr uint32_t kCheckpointVersion = 2;

// The transfer options of init_from (docs/ppo.md).
struct TransferOptions {
  bool keep_primitive_head = false;
  bool reset_value_head = false;
  int64_t freeze_trunk_updates = 0;
  int64_t critic_warmup_updates = 0;
  double kl_to_source = 0.0;
  double kl_decay = 1.0;
  double learning_rate = 0.0;  // 0: the learner's own
  static std::vector<ParamSpec> specs();
};

struct Checkpoint {
  Architecture arch;
  Params hyperparameters;  // the learner's parameters when saved
  Buffer<float> params, adam_m, adam_v;
  std::vector<int64_t> adam_steps;  // per tensor (frozen tensors do not step)
  uint64_t num_timesteps = 0, episodes = 0, n_updates = 0, iterations = 0;
  std::string rng_state;  // std::mt19937_64 in its standard text form
  uint32_t encoder_dim = 0;
  uint64_t encoder_fingerprint = 0;
  // A transfer in progress (version 2 on): its options, the updates since init_from (the phase
  // counters and kl_decay's progress) and the source policy kl_to_source pulls towards.
  bool transferred = false;
  TransferOptions transfer;
  uint64_t updates_since_transfer = 0;
  bool has_source = false;
  Architecture source_arch;
  Buffer<float> source_params;
};

// Throws lithe::Error naming the file on any I/O failure. `version` 1 writes the old layout (for
// the tests of reading old files); it refuses what version 1 cannot hold.
void save_checkpoint(const std::string& path, const Checkpoint& c,
                     uint32_t version = kCheckpointVersion);
// Throws lithe::InvalidArgument naming the file and what is wrong: not a ppo checkpoint,
// another format version, truncated, checksum mismatch, inconsistent sizes.
Checkpoint load_checkpoint(const std::string& path);

}  // namespace lithe::ppo

#endif  // LITHE_PLUGINS_LEARNER_PPO_CHECKPOINT_H_
