// lithe SDK: learners.
//
// A learner trains a policy on simulators the host makes for it (one activity, one parameter
// set), with an encoder turning observation text into vectors. It reports every finished
// episode through callbacks, which can stop training; it saves and loads its policy; and for
// transfer it initialises itself from a policy saved by the same learner kind on another
// activity (whose action space may differ in size).
//
// Writing a learner plugin: derive from lithe::Learner with a constructor
// `MyLearner(const lithe::Params&)` and a static info(), then LITHE_LEARNER_PLUGIN(MyLearner).
#ifndef LITHE_SDK_LEARNER_H_
#define LITHE_SDK_LEARNER_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "lithe/sdk/encoder.h"
#include "lithe/sdk/error.h"
#include "lithe/sdk/params.h"
#include "lithe/sdk/simulator.h"
#include "lithe/sdk/types.h"

namespace lithe {

struct EpisodeSummary {
  int32_t env_index = 0;
  uint64_t episode = 0;      // 0-based count of episodes finished in this train() call
  uint64_t total_steps = 0;  // environment steps so far (all envs, this train() call)
  double reward = 0.0;       // undiscounted return
  int32_t length = 0;
  bool success = false;
  bool truncated = false;
  int32_t invalid_actions = 0;
  int32_t subgoals_satisfied = 0;
  int32_t subgoals_total = 0;
  // The episode's step metrics (Info::metrics), each key summed over its steps: a household
  // simulator's failure/<code> counts (docs/world.md "Why an action failed").
  std::vector<Metric> metrics;
};

// Adds a step's metrics to an episode's sums, key by key (EpisodeSummary::metrics). Steps
// carry few metrics, usually none, so a linear search is the fastest.
inline void add_metrics(std::vector<Metric>& sums, const std::vector<Metric>& step) {
  for (const Metric& m : step) {
    auto it = sums.begin();
    while (it != sums.end() && it->key != m.key) ++it;
    if (it == sums.end()) {
      sums.push_back(m);
    } else {
      it->value += m.value;
    }
  }
}

struct Budget {
  uint64_t max_steps = 0;     // 0 = no step limit
  uint64_t max_episodes = 0;  // 0 = no episode limit
};

class TrainCallbacks {
 public:
  virtual ~TrainCallbacks() = default;
  // After every finished episode. Return false to stop training.
  virtual bool on_episode(const EpisodeSummary& /*episode*/) { return true; }
  // After each policy update, with namespaced metrics ("train/approx_kl", ...).
  virtual void on_update(const std::vector<Metric>& /*metrics*/) {}
};

// Makes simulators for training. Each one made is released by destroying it.
class EnvSource {
 public:
  virtual ~EnvSource() = default;
  virtual std::unique_ptr<Simulator> make() = 0;
};

class Learner {
 public:
  virtual ~Learner() = default;

  // Trains until the budget is spent or a callback returns false. A second call continues
  // where the first ended (steps, episodes, optimiser state).
  virtual void train(EnvSource& envs, Encoder& encoder, const Budget& budget,
                     TrainCallbacks& callbacks) = 0;

  // The policy's action for one observation; `info` carries the action mask.
  virtual Action act(const Spaces& spaces, const Observation& observation, const Info& info,
                     Encoder& encoder, bool deterministic) = 0;

  // Writes the policy to `path`, a file or a folder; the host fsyncs and checksums it, and a
  // run whose policy is missing afterwards is a failed run.
  virtual void save(const std::string& path) = 0;
  virtual void load(const std::string& path) = 0;

  // Transfer: start from a policy this learner kind saved, perhaps on another activity.
  // `options` choose what is copied and what is reset (documented by each learner).
  virtual void init_from(const std::string& /*path*/, const Params& /*options*/) {
    throw Unsupported("this learner does not support transfer");
  }
};

}  // namespace lithe

#endif  // LITHE_SDK_LEARNER_H_
