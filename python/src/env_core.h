// One environment of the Python module, without Python: an activity in a simulator made
// through the plugin registry (as `lithe run` makes them), an optional encoder (made by the
// registry, so cached as the CLI's are) turning each observation into a float vector, and the
// episode seeds. VectorEnv steps many of these on its own threads with the GIL released.
#ifndef LITHE_PYTHON_ENV_CORE_H_
#define LITHE_PYTHON_ENV_CORE_H_

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lithe/host/registry.h"
#include "lithe/sdk/encoder.h"
#include "lithe/sdk/simulator.h"

namespace lithe::python {

// What an environment is made of; the parameters as given (the registry checks and completes
// them with the CLI's messages).
struct EnvConfig {
  std::string activity;
  std::string simulator = "simbody";
  Params simulator_params;
  std::string encoder;  // "" = no encoder: observations are texts and facts
  Params encoder_params;
  std::vector<std::string> bddl;         // folders read before the activity plugins
  std::vector<std::string> plugin_path;  // searched after the built-in plugin folder
  uint32_t parts = kObsAll;              // kObs* bits the simulator computes
  bool sum_texts = false;                // encoder: state + goal (dim) instead of both (2 dim)
};

class EnvCore {
 public:
  explicit EnvCore(const EnvConfig& config);

  const Spaces& spaces() const { return simulator_->spaces(); }
  const ActivityData& activity() const { return activity_; }
  const EnvConfig& config() const { return config_; }
  // Length of the observation vector: 0 without an encoder.
  size_t obs_dim() const;

  // Starts an episode. With a seed, the episodes from here on use splitmix64(seed + k), k = 0,
  // 1, ... (as the `random` and `ppo` learners seed theirs); without one the sequence goes on
  // (started from std::random_device if no seed was ever given).
  const StepResult& reset(std::optional<uint64_t> seed, const Params& options = {});
  // Throws InvalidArgument naming the space for an action outside it.
  const StepResult& step(Action action);
  const StepResult& last() const;
  // The current observation's vector into out[obs_dim()] (the goal's vector is cached while
  // the goal text stays the same).
  void encode(float* out);

 private:
  EnvConfig config_;
  std::shared_ptr<const host::Registry> registry_;
  ActivityData activity_;
  std::unique_ptr<Simulator> simulator_;
  std::unique_ptr<Encoder> encoder_;
  const StepResult* last_ = nullptr;
  uint64_t seed_base_ = 0, episode_ = 0;
  bool seeded_ = false;
  std::string goal_text_;
  std::vector<float> goal_vector_, state_vector_;
  bool goal_ready_ = false;
};

// The activity `config` names, completed as every simulator receives it: from its BDDL
// folders first, else from the activity plugin serving the name.
ActivityData load_config_activity(const host::Registry& registry, const EnvConfig& config);

}  // namespace lithe::python

#endif  // LITHE_PYTHON_ENV_CORE_H_
