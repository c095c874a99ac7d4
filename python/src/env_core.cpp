#include "env_core.h"

#include <algorithm>
#include <random>

#include "lithe/activity/catalog.h"
#include "lithe/sdk/random.h"
#include "lithe/sdk/suggest.h"
#include "lithe/study/run.h"
#include "session.h"

namespace lithe::python {

ActivityData load_config_activity(const host::Registry& registry, const EnvConfig& config) {
  if (!config.bddl.empty()) {
    const std::vector<std::filesystem::path> folders(config.bddl.begin(), config.bddl.end());
    for (const auto& f : activity::find_bddl_files(folders)) {
      if (f.activity != config.activity) continue;
      study::ActivityChoice choice;  // the bddl plugin reads the folders, as `--bddl` does
      choice.label = config.activity;
      choice.plugin.name = "bddl";
      choice.plugin.params.set("folders", config.bddl);
      choice.plugin.params.set("activity", config.activity);
      return study::load_activity(registry, choice);
    }
    try {
      return study::load_activity(registry, config.activity);
    } catch (const InvalidArgument& e) {
      throw InvalidArgument("no folder of bddl=" + join(config.bddl) + " holds '" +
                            config.activity + "/problem0.bddl', and " + e.what());
    }
  }
  return study::load_activity(registry, config.activity);
}

EnvCore::EnvCore(const EnvConfig& config)
    : config_(config),
      registry_(registry_for(config.plugin_path)),
      activity_(load_config_activity(*registry_, config)),
      simulator_(registry_->make_simulator(config.simulator, config.simulator_params, activity_)) {
  if (!config.encoder.empty())
    encoder_ = registry_->make_encoder(config.encoder, config.encoder_params);
}

size_t EnvCore::obs_dim() const {
  if (!encoder_) return 0;
  return encoder_->dim() * (config_.sum_texts ? 1 : 2);
}

const StepResult& EnvCore::reset(std::optional<uint64_t> seed, const Params& options) {
  if (seed) {
    seed_base_ = *seed;
    episode_ = 0;
    seeded_ = true;
  } else if (!seeded_) {
    std::random_device entropy;
    seed_base_ = (static_cast<uint64_t>(entropy()) << 32) ^ entropy();
    seeded_ = true;
  }
  last_ = &simulator_->reset(splitmix64(seed_base_ + episode_++), options, config_.parts);
  return *last_;
}

const StepResult& EnvCore::step(Action action) {
  if (last_ == nullptr) throw StateError("step before reset: call reset() first");
  const Spaces& s = spaces();
  if (action.primitive < 0 || action.primitive >= s.n_primitives || action.object < 0 ||
      action.object >= s.n_objects)
    throw InvalidArgument("action (" + std::to_string(action.primitive) + ", " +
                          std::to_string(action.object) + ") is outside the action space " +
                          "MultiDiscrete([" + std::to_string(s.n_primitives) + ", " +
                          std::to_string(s.n_objects) + "])");
  last_ = &simulator_->step(action, config_.parts);
  return *last_;
}

const StepResult& EnvCore::last() const {
  if (last_ == nullptr) throw StateError("no observation yet: call reset() first");
  return *last_;
}

void EnvCore::encode(float* out) {
  const Observation& obs = last().observation;
  const size_t dim = encoder_->dim();
  if (!goal_ready_ || goal_text_ != obs.goal_text) {
    goal_text_ = obs.goal_text;
    goal_vector_.resize(dim);
    const std::string_view g = goal_text_;
    encoder_->encode(&g, 1, goal_vector_.data());
    goal_ready_ = true;
  }
  const std::string_view st = obs.state_text;
  if (config_.sum_texts) {
    state_vector_.resize(dim);
    encoder_->encode(&st, 1, state_vector_.data());
    for (size_t i = 0; i < dim; ++i) out[i] = state_vector_[i] + goal_vector_[i];
  } else {
    encoder_->encode(&st, 1, out);
    std::copy(goal_vector_.begin(), goal_vector_.end(), out + dim);
  }
}

}  // namespace lithe::python
