#include "random_learner.h"

#include <fstream>
#include <sstream>

#include "lithe/sdk/random.h"

namespace lithe::plugins {

namespace {

uint64_t hash_observation(uint64_t seed, const Observation& obs) {
  uint64_t h = splitmix64(seed);
  for (unsigned char c : obs.state_text) h = splitmix64(h ^ c);
  for (unsigned char c : obs.goal_text) h = splitmix64(h ^ c);
  for (const auto& f : obs.facts)
    h = splitmix64(h ^ (static_cast<uint64_t>(f.predicate) << 40) ^
                   (static_cast<uint64_t>(static_cast<uint32_t>(f.a)) << 20) ^
                   static_cast<uint32_t>(f.b + 1));
  return h;
}

}  // namespace

PluginInfo RandomLearner::info() {
  return {/*short_name=*/"random",
          /*long_name=*/"Uniformly random policy",
          /*version=*/"1.0.0",
          /*description=*/"Picks actions uniformly at random: the baseline every study reports.",
          /*params=*/table().specs()};
}

const ParamTable<RandomLearner::Config>& RandomLearner::table() {
  static const ParamTable<Config> declared = [] {
    ParamTable<Config> t;
    t.add(param_int("seed", 0, "seed of the action generator and the episode seeds", 0),
          &Config::seed);
    t.add(param_bool("use_mask", false,
                     "choose among executable actions only (false = among all actions, as in "
                     "the paper)"),
          &Config::use_mask);
    return t;
  }();
  return declared;
}

RandomLearner::RandomLearner(const Params& p) : RandomLearner(table().read(p)) {}

RandomLearner::RandomLearner(const Config& c)
    : seed_(c.seed), use_mask_(c.use_mask), rng_(splitmix64(seed_ ^ 0x5eed)) {}

Action RandomLearner::sample(const Spaces& s, const Info& info, std::mt19937_64& rng) const {
  const auto n = static_cast<uint64_t>(s.n_actions());
  if (use_mask_ && info.action_mask.size() == n) {
    uint64_t count = 0;
    for (uint8_t m : info.action_mask) count += m ? 1 : 0;
    if (count > 0) {
      uint64_t pick = rng() % count;
      for (uint64_t i = 0; i < n; ++i) {
        if (info.action_mask[i] && pick-- == 0) return s.unflat(static_cast<int32_t>(i));
      }
    }
  }
  return s.unflat(static_cast<int32_t>(rng() % n));
}

void RandomLearner::train(EnvSource& envs, Encoder& /*encoder*/, const Budget& budget,
                          TrainCallbacks& callbacks) {
  auto sim = envs.make();
  const Spaces& s = sim->spaces();
  // The policy looks at nothing but the mask, so no text or facts are computed.
  const uint32_t parts = use_mask_ ? kObsMask : 0u;
  uint64_t steps = 0;
  for (uint64_t episode = 0;; ++episode) {
    if (budget.max_episodes && episode >= budget.max_episodes) break;
    if (budget.max_steps && steps >= budget.max_steps) break;
    const StepResult* r = &sim->reset(splitmix64(seed_ + episodes_done_), {}, parts);
    EpisodeSummary e;
    e.episode = episode;
    while (!r->terminated && !r->truncated) {
      Action a = sample(s, r->info, rng_);
      r = &sim->step(a, parts);
      ++steps;
      ++e.length;
      e.reward += r->reward;
      if (!r->info.action_executable) ++e.invalid_actions;
      add_metrics(e.metrics, r->info.metrics);
    }
    ++episodes_done_;
    steps_done_ += static_cast<uint64_t>(e.length);
    e.total_steps = steps;
    e.success = r->info.success;
    e.truncated = r->truncated;
    e.subgoals_satisfied = r->info.subgoals_satisfied;
    e.subgoals_total = r->info.subgoals_total;
    if (!callbacks.on_episode(e)) break;
  }
}

Action RandomLearner::act(const Spaces& spaces, const Observation& observation, const Info& info,
                          Encoder& /*encoder*/, bool deterministic) {
  if (deterministic) {
    std::mt19937_64 rng(hash_observation(seed_, observation));
    return sample(spaces, info, rng);
  }
  return sample(spaces, info, rng_);
}

void RandomLearner::save(const std::string& path) {
  std::ofstream out(path, std::ios::trunc);
  if (!out) throw Error("cannot write " + path);
  out << "lithe-random-policy 1\n"
      << "seed " << seed_ << "\n"
      << "use_mask " << (use_mask_ ? 1 : 0) << "\n"
      << "episodes " << episodes_done_ << "\n"
      << "steps " << steps_done_ << "\n"
      << "rng " << rng_ << "\n";
  out.close();  // the last bytes reach the disk here: a full disk shows only now
  if (!out) throw Error("writing " + path + " failed");
}

void RandomLearner::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InvalidArgument("cannot read " + path);
  std::string magic;
  int version = 0;
  in >> magic >> version;
  if (magic != "lithe-random-policy" || version != 1)
    throw InvalidArgument(path + " is not a random-policy file (version 1)");
  std::string key;
  int use_mask = 0;
  while (in >> key) {
    if (key == "seed") {
      in >> seed_;
    } else if (key == "use_mask") {
      in >> use_mask;
      use_mask_ = use_mask != 0;
    } else if (key == "episodes") {
      in >> episodes_done_;
    } else if (key == "steps") {
      in >> steps_done_;
    } else if (key == "rng") {
      in >> rng_;
    } else {
      throw InvalidArgument(path + ": unknown key '" + key + "'");
    }
    if (!in) throw InvalidArgument(path + ": bad value for '" + key + "'");
  }
}

}  // namespace lithe::plugins

LITHE_LEARNER_PLUGIN(lithe::plugins::RandomLearner)
