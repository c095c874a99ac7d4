// The ppo learner's checkpoint file: its whole LearnerState (state.h) in a versioned,
// checksummed binary record (weights, Adam state, counters, hyperparameters, the spaces'
// sizes, the encoder's dimension and fingerprint, and a transfer's phase state).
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

#include "state.h"

namespace lithe::ppo {

constexpr uint32_t kCheckpointVersion = 2;

// Throws lithe::Error naming the file on any I/O failure. `version` 1 writes the old layout (for
// the tests of reading old files); it refuses what version 1 cannot hold.
void save_checkpoint(const std::string& path, const LearnerState& s,
                     uint32_t version = kCheckpointVersion);
// Throws lithe::InvalidArgument naming the file and what is wrong: not a ppo checkpoint,
// another format version, truncated, checksum mismatch, inconsistent sizes, an architecture
// larger than the file holds (checked before anything that size is allocated).
LearnerState load_checkpoint(const std::string& path);

}  // namespace lithe::ppo

#endif  // LITHE_PLUGINS_LEARNER_PPO_CHECKPOINT_H_
