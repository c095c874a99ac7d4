// random: the reference learner, and the baseline every study reports next to trained
// policies. It picks actions uniformly at random and learns nothing.
//
// With use_mask false (the default, the paper's setting) it picks among all
// n_primitives * n_objects actions, so most of its actions are not executable and cost -1;
// with use_mask true it picks among the executable ones (the info's action mask). That lower
// bound is what a masked learner must beat.
//
// Episodes: episode k of the learner's life runs with simulator seed
// splitmix64(seed + k), so a run is reproducible from `seed` alone and a second train() call
// continues the sequence.
//
// act(deterministic=true) is a fixed function of (seed, observation): the same observation
// always gets the same action. act(deterministic=false) draws from the learner's generator.
//
// Parameters: declared once in the .cpp (`lithe plugins`, docs/plugins.md's table).
//
// Save format: a small text file ("lithe-random-policy 1", then key value lines).
// Version history: 1.0.0 first version.
#ifndef LITHE_PLUGINS_LEARNER_RANDOM_RANDOM_LEARNER_H_
#define LITHE_PLUGINS_LEARNER_RANDOM_RANDOM_LEARNER_H_

#include <cstdint>
#include <random>
#include <string>

#include "lithe/sdk/learner.h"
#include "lithe/sdk/param_table.h"
#include "lithe/sdk/plugin.h"

namespace lithe::plugins {

class RandomLearner : public Learner {
 public:
  static PluginInfo info();
  explicit RandomLearner(const Params& params);

  void train(EnvSource& envs, Encoder& encoder, const Budget& budget,
             TrainCallbacks& callbacks) override;
  Action act(const Spaces& spaces, const Observation& observation, const Info& info,
             Encoder& encoder, bool deterministic) override;
  void save(const std::string& path) override;
  void load(const std::string& path) override;

 private:
  Action sample(const Spaces& spaces, const Info& info, std::mt19937_64& rng) const;
  struct Config {
    uint64_t seed;
    bool use_mask;
  };
  static const ParamTable<Config>& table();
  explicit RandomLearner(const Config& c);
  uint64_t seed_;
  bool use_mask_;
  uint64_t episodes_done_ = 0;  // over the learner's life, for episode seeds
  uint64_t steps_done_ = 0;
  std::mt19937_64 rng_;
};

}  // namespace lithe::plugins

#endif  // LITHE_PLUGINS_LEARNER_RANDOM_RANDOM_LEARNER_H_
