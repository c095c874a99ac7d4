// The ppo learner's checkpoint file: a versioned, checksummed binary record of everything
// training needs to continue or transfer (weights, Adam state, counters, hyperparameters, the
// spaces' sizes, the encoder's dimension and fingerprint).
//
// Layout: "LITHEPPO" (8 bytes), format version (u32), payload length (u64), payload,
// FNV-1a-64 of the payload (u64). Numbers are little-endian; the payload is a sequence of
// typed fields written and read in the same order (Writer / Reader below).
#ifndef LITHE_PLUGINS_LEARNER_PPO_CHECKPOINT_H_
#define LITHE_PLUGINS_LEARNER_PPO_CHECKPOINT_H_

#include <cstdint>
#include <string>
#include <vector>

#include "lithe/sdk/params.h"
#include "policy.h"

namespace lithe::ppo {

constexpr uint32_t kCheckpointVersion = 1;

struct Checkpoint {
  Architecture arch;
  Params hyperparameters;  // the learner's parameters when saved
  std::vector<float> params, adam_m, adam_v;
  std::vector<int64_t> adam_steps;  // per tensor (frozen tensors do not step)
  uint64_t num_timesteps = 0, episodes = 0, n_updates = 0, iterations = 0;
  std::string rng_state;  // std::mt19937_64 in its standard text form
  uint32_t encoder_dim = 0;
  uint64_t encoder_fingerprint = 0;
};

// Throws lithe::Error naming the file on any I/O failure.
void save_checkpoint(const std::string& path, const Checkpoint& c);
// Throws lithe::InvalidArgument naming the file and what is wrong: not a ppo checkpoint,
// another format version, truncated, checksum mismatch, inconsistent sizes.
Checkpoint load_checkpoint(const std::string& path);

}  // namespace lithe::ppo

#endif  // LITHE_PLUGINS_LEARNER_PPO_CHECKPOINT_H_
