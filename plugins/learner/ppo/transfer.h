// Transfer (init_from, docs/ppo.md): the paper's rule (every weight but the actor's output
// layer copied from a source policy) and the options that change what is copied and how the
// first updates after it run.
#ifndef LITHE_PLUGINS_LEARNER_PPO_TRANSFER_H_
#define LITHE_PLUGINS_LEARNER_PPO_TRANSFER_H_

#include <cstdint>
#include <string>

#include "config.h"
#include "lithe/sdk/params.h"
#include "state.h"

namespace lithe::ppo {

// init_from's options checked against their declaration and against the learner's config
// (throws lithe::InvalidArgument naming the option).
TransferOptions transfer_options(const Params& options, const Config& cfg);

// Copies the source state's weights into `target` (built for the target's spaces) as the
// options say, after checking that the two networks agree where they must; `path` names the
// source in errors. Sets target_state's transfer fields (phase counters at 0, the source policy
// when kl_to_source needs it).
void apply_transfer(const LearnerState& source, const std::string& path,
                    const TransferOptions& options, LearnerState& target_state);

// A source policy ready for forward passes: only its primitive head is read (kl_to_source), so
// a name head gets placeholder name vectors.
void ready_source(ActorCritic<float>& source);

}  // namespace lithe::ppo

#endif  // LITHE_PLUGINS_LEARNER_PPO_TRANSFER_H_
