#include "qtable.h"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace {

std::string action_name(const lithe::Spaces& s, int32_t flat) {
  const lithe::Action a = s.unflat(flat);
  return s.primitive_names[static_cast<size_t>(a.primitive)] + "(" +
         s.object_names[static_cast<size_t>(a.object)] + ")";
}

std::string object_name(const lithe::Spaces& s, int32_t i) {
  return i >= 0 && i < s.n_objects ? s.object_names[static_cast<size_t>(i)] : std::string("?");
}

// The state as its true facts, by name (the simulator lists them in a fixed order).
std::string state_key(const lithe::Spaces& s, const lithe::Observation& obs) {
  std::string key;
  for (const lithe::Fact& f : obs.facts) {
    key += std::string(lithe::predicate_name(f.predicate)) + "(" + object_name(s, f.a);
    if (f.b >= 0) key += "," + object_name(s, f.b);
    key += ") ";
  }
  return key;
}

bool allowed(const std::vector<uint8_t>& mask, int32_t flat) {
  return mask.empty() || mask[static_cast<size_t>(flat)] != 0;
}

}  // namespace

lithe::PluginInfo QTableLearner::info() {
  return {/*short_name=*/"qtable",
          /*long_name=*/"Tabular Q-learning (example plugin)",
          /*version=*/"1.0.0",
          /*description=*/"Epsilon-greedy tabular Q-learning over facts; built out of tree.",
          /*params=*/
          {lithe::param_int("seed", 0, "episode seeds and the exploration generator", 0),
           lithe::param_float("learning_rate", 0.5, "step size of the Q update", 0, 1),
           lithe::param_float("gamma", 0.9, "discount", 0, 1),
           lithe::param_float("epsilon", 0.2, "probability of a random action in training", 0, 1),
           lithe::param_bool("use_mask", true, "choose among executable actions only")}};
}

std::vector<lithe::ParamSpec> QTableLearner::init_from_options() {
  return {lithe::param_float("value_scale", 1.0, "the source's values are multiplied by it", 0, 1)};
}

QTableLearner::QTableLearner(const lithe::Params& p)
    : seed_(static_cast<uint64_t>(p.get_int("seed"))),
      learning_rate_(p.get_float("learning_rate")),
      gamma_(p.get_float("gamma")),
      epsilon_(p.get_float("epsilon")),
      use_mask_(p.get_bool("use_mask")),
      rng_(seed_) {}

double QTableLearner::value(const std::string& state, const std::string& action) const {
  const auto it = q_.find(state + "|" + action);
  return it == q_.end() ? 0.0 : it->second;
}

int32_t QTableLearner::choose(const lithe::Spaces& s, const std::string& state,
                              const std::vector<uint8_t>& mask, bool explore) {
  const std::vector<uint8_t> none;
  const std::vector<uint8_t>& m = use_mask_ ? mask : none;
  std::vector<int32_t> options;
  for (int32_t i = 0; i < s.n_actions(); ++i)
    if (allowed(m, i)) options.push_back(i);
  if (options.empty()) return 0;  // nothing executable: any action (it costs the step)
  if (explore && std::uniform_real_distribution<double>(0, 1)(rng_) < epsilon_)
    return options[std::uniform_int_distribution<size_t>(0, options.size() - 1)(rng_)];
  int32_t best = options[0];
  double best_q = value(state, action_name(s, best));
  for (int32_t i : options) {
    const double v = value(state, action_name(s, i));
    if (v > best_q) best = i, best_q = v;
  }
  return best;
}

double QTableLearner::best_value(const lithe::Spaces& s, const std::string& state,
                                 const std::vector<uint8_t>& mask) const {
  bool any = false;
  double best = 0;
  for (int32_t i = 0; i < s.n_actions(); ++i) {
    if (use_mask_ && !allowed(mask, i)) continue;
    const double v = value(state, action_name(s, i));
    if (!any || v > best) best = v, any = true;
  }
  return best;
}

bool QTableLearner::run_episode(lithe::Simulator& sim, const lithe::Budget& budget,
                                uint64_t episode, uint64_t& steps,
                                lithe::TrainCallbacks& callbacks) {
  const lithe::Spaces& s = sim.spaces();
  const lithe::StepResult* r = &sim.reset(seed_ + episodes_done_, {}, lithe::kObsFacts);
  lithe::EpisodeSummary e;
  e.episode = episode;
  std::string state = state_key(s, r->observation);
  while (!r->terminated && !r->truncated) {
    if (budget.max_steps && steps >= budget.max_steps) return false;  // budget ends mid-episode
    const int32_t a = choose(s, state, r->info.action_mask, true);
    const std::string key = state + "|" + action_name(s, a);
    r = &sim.step(s.unflat(a), lithe::kObsFacts);
    ++steps;
    const std::string next = state_key(s, r->observation);
    const double target =
        r->reward + (r->terminated ? 0.0 : gamma_ * best_value(s, next, r->info.action_mask));
    double& q = q_[key];
    q += learning_rate_ * (target - q);
    state = next;
    e.reward += r->reward;
    ++e.length;
    if (!r->info.action_executable) ++e.invalid_actions;
  }
  ++episodes_done_;
  e.total_steps = steps;
  e.success = r->info.success;
  e.truncated = r->truncated;
  e.subgoals_satisfied = r->info.subgoals_satisfied;
  e.subgoals_total = r->info.subgoals_total;
  return callbacks.on_episode(e);
}

void QTableLearner::train(lithe::EnvSource& envs, lithe::Encoder&, const lithe::Budget& budget,
                          lithe::TrainCallbacks& callbacks) {
  auto sim = envs.make();
  uint64_t steps = 0;
  for (uint64_t episode = 0; budget.max_episodes == 0 || episode < budget.max_episodes; ++episode) {
    if (budget.max_steps && steps >= budget.max_steps) break;
    if (budget.max_steps == 0 && budget.max_episodes == 0)
      throw lithe::InvalidArgument("qtable: a budget of neither steps nor episodes never ends");
    if (!run_episode(*sim, budget, episode, steps, callbacks)) break;
  }
}

lithe::Action QTableLearner::act(const lithe::Spaces& spaces, const lithe::Observation& observation,
                                 const lithe::Info& info, lithe::Encoder&, bool deterministic) {
  return spaces.unflat(
      choose(spaces, state_key(spaces, observation), info.action_mask, !deterministic));
}

void QTableLearner::save(const std::string& path) {
  std::ofstream out(path, std::ios::trunc);
  out << "lithe-qtable 1\n" << episodes_done_ << "\n" << q_.size() << "\n";
  char buf[32];
  for (const auto& [key, v] : q_) {
    std::snprintf(buf, sizeof buf, "%.17g", v);
    out << buf << '\t' << key << '\n';
  }
  out.close();
  if (!out) throw lithe::Error("qtable: cannot write the policy to '" + path + "'");
}

void QTableLearner::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw lithe::InvalidArgument("qtable: cannot read the policy '" + path + "'");
  std::string magic;
  uint64_t episodes = 0, n = 0;
  std::getline(in, magic);
  if (magic != "lithe-qtable 1" || !(in >> episodes >> n) || !in.ignore())
    throw lithe::InvalidArgument("qtable: '" + path + "' is not a qtable policy (version 1)");
  std::map<std::string, double> q;
  std::string line;
  for (uint64_t i = 0; i < n; ++i) {
    const bool read = static_cast<bool>(std::getline(in, line));
    const size_t tab = line.find('\t');
    char* end = nullptr;
    const double v = read && tab != std::string::npos ? std::strtod(line.c_str(), &end) : 0;
    if (!read || tab == std::string::npos || end != line.c_str() + tab)
      throw lithe::InvalidArgument("qtable: '" + path + "' line " + std::to_string(i + 4) +
                                   ": expected <value>\\t<state>|<action>");
    q[line.substr(tab + 1)] = v;
  }
  q_ = std::move(q);
  episodes_done_ = episodes;
}

void QTableLearner::init_from(const std::string& path, const lithe::Params& options) {
  const lithe::Params o = lithe::Params::checked(init_from_options(), options, "qtable init_from");
  const uint64_t episodes = episodes_done_;
  load(path);
  episodes_done_ = episodes;  // the target's episodes start from this learner's own count
  const double scale = o.get_float("value_scale");
  for (auto& entry : q_) entry.second *= scale;
  if (scale == 0) q_.clear();
}

LITHE_LEARNER_PLUGIN(QTableLearner)
