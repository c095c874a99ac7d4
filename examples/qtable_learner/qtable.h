// qtable: a tabular Q-learning learner with epsilon-greedy exploration, built out of tree
// against the installed lithe SDK (the example a third-party learner author starts from).
//
// The table maps (state, action) to a value. A state is the set of true facts with object
// names ("toggled_on(light_1) ..."), an action its primitive and object names, so a table
// learned on one activity applies by name to another whose action space has another size: that
// is its transfer (init_from).
//
// Parameters:
//   seed           int    episode seeds (seed + k for episode k of the learner's life) and
//                         the exploration generator (default 0)
//   learning_rate  float  step size of the Q update, in [0, 1] (default 0.5)
//   gamma          float  discount, in [0, 1] (default 0.9)
//   epsilon        float  probability of a random action while training, in [0, 1] (default 0.2)
//   use_mask       bool   choose among executable actions only (default true)
// init_from options:
//   value_scale    float  the source's values are multiplied by it, in [0, 1] (default 1;
//                         0 starts from an empty table)
//
// Save format: text, "lithe-qtable 1", the episode count, the entry count, then one
// "<value>\t<state>|<action>" line per entry (values with 17 digits, so a load is exact).
#ifndef QTABLE_LEARNER_QTABLE_H_
#define QTABLE_LEARNER_QTABLE_H_

#include <cstdint>
#include <map>
#include <random>
#include <string>
#include <vector>

#include <lithe/sdk/learner.h>
#include <lithe/sdk/plugin.h>

class QTableLearner : public lithe::Learner {
 public:
  static lithe::PluginInfo info();
  static std::vector<lithe::ParamSpec> init_from_options();
  explicit QTableLearner(const lithe::Params& params);

  void train(lithe::EnvSource& envs, lithe::Encoder& encoder, const lithe::Budget& budget,
             lithe::TrainCallbacks& callbacks) override;
  lithe::Action act(const lithe::Spaces& spaces, const lithe::Observation& observation,
                    const lithe::Info& info, lithe::Encoder& encoder, bool deterministic) override;
  void save(const std::string& path) override;
  void load(const std::string& path) override;
  void init_from(const std::string& path, const lithe::Params& options) override;

  size_t table_size() const { return q_.size(); }

 private:
  // The best allowed action's flat index (lowest index among ties), or a random allowed one.
  int32_t choose(const lithe::Spaces& spaces, const std::string& state,
                 const std::vector<uint8_t>& mask, bool explore);
  double best_value(const lithe::Spaces& spaces, const std::string& state,
                    const std::vector<uint8_t>& mask) const;
  double value(const std::string& state, const std::string& action) const;
  // One episode; false when a callback asked to stop.
  bool run_episode(lithe::Simulator& sim, const lithe::Budget& budget, uint64_t episode,
                   uint64_t& steps, lithe::TrainCallbacks& callbacks);

  uint64_t seed_;
  double learning_rate_, gamma_, epsilon_;
  bool use_mask_;
  uint64_t episodes_done_ = 0;  // over the learner's life, for episode seeds
  std::mt19937_64 rng_;
  std::map<std::string, double> q_;  // "<state>|<action>" -> value; ordered, so saves are stable
};

#endif  // QTABLE_LEARNER_QTABLE_H_
