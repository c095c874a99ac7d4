// Test helpers for the ppo learner: a bag-of-words encoder with a sparse form, tiny tasks with
// known answers, and callbacks that record episodes and update metrics.
#ifndef LITHE_PLUGINS_LEARNER_PPO_PPO_TEST_SUPPORT_H_
#define LITHE_PLUGINS_LEARNER_PPO_PPO_TEST_SUPPORT_H_

#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "lithe/sdk/encoder.h"
#include "lithe/sdk/learner.h"
#include "lithe/sdk/simulator.h"
#include "ppo_learner.h"

namespace lithe::ppo_test {

// Counts words hashed into 64 buckets (no collision among the test words); dense and sparse forms
// agree.
class WordEncoder : public Encoder {
 public:
  explicit WordEncoder(size_t dim = 64) : dim_(dim) {}
  size_t dim() const override { return dim_; }
  void encode(const std::string_view* texts, size_t n, float* out) override {
    for (size_t i = 0; i < n; ++i) {
      std::fill(out + i * dim_, out + (i + 1) * dim_, 0.f);
      const SparseVector s = encode_sparse(texts[i]);
      for (size_t k = 0; k < s.indices.size(); ++k) out[i * dim_ + s.indices[k]] = s.values[k];
    }
  }
  bool has_sparse() const override { return true; }
  SparseVector encode_sparse(std::string_view text) override {
    std::map<uint32_t, float> counts;
    size_t i = 0;
    while (i < text.size()) {
      while (i < text.size() && text[i] == ' ') ++i;
      uint64_t h = 0xcbf29ce484222325ull;
      bool any = false;
      while (i < text.size() && text[i] != ' ') {
        h = (h ^ static_cast<unsigned char>(text[i++])) * 0x100000001b3ull;
        any = true;
      }
      if (any) counts[static_cast<uint32_t>(h % dim_)] += 1.f;
    }
    SparseVector s;
    for (const auto& [k, v] : counts) {
      s.indices.push_back(k);
      s.values.push_back(v);
    }
    return s;
  }

 private:
  size_t dim_;
};

enum class Task {
  Bandit,    // one step, one observation: (primitive 3, object 0) pays 1, anything else 0
  Identity,  // one step: the text names one of 4 objects; (TOGGLE_ON, it) pays 1, else 0
  Chain,     // 4 links: (GRASP, k) at link k advances (+50), anything else -1; 10 steps at most
};

class Tiny : public Simulator {
 public:
  explicit Tiny(Task task) : task_(task) {
    spaces_.n_objects = task == Task::Bandit ? 1 : 4;
    for (int p = 0; p < kNumPrimitives; ++p)
      spaces_.primitive_names.emplace_back(primitive_name(static_cast<Primitive>(p)));
    for (int i = 0; i < spaces_.n_objects; ++i) {
      spaces_.object_names.push_back(kWords[i] + std::string("_1"));
      spaces_.activity_object.push_back(i);
    }
    spaces_.max_episode_steps = task == Task::Chain ? 10 : 1;
  }
  const Spaces& spaces() const override { return spaces_; }
  const StepResult& reset(uint64_t seed, const Params&, uint32_t) override {
    state_ = task_ == Task::Identity ? static_cast<int>(seed * 0x9E3779B97F4A7C15ull >> 62) : 0;
    t_ = 0;
    res_ = StepResult{};
    fill();
    return res_;
  }
  const StepResult& step(Action a, uint32_t) override {
    ++t_;
    bool ok = false;
    switch (task_) {
      case Task::Bandit:
        ok = a == Action{3, 0};
        break;
      case Task::Identity:
        ok = a == Action{LITHE_PRIM_TOGGLE_ON, state_};
        break;
      case Task::Chain:
        ok = a == Action{LITHE_PRIM_GRASP, state_};
        break;
    }
    if (task_ == Task::Chain) {
      res_.reward = ok ? 50.0 : -1.0;
      if (ok) ++state_;
      res_.terminated = state_ == 4;
    } else {
      res_.reward = ok ? 1.0 : 0.0;
      res_.terminated = true;
    }
    res_.truncated = !res_.terminated && t_ >= spaces_.max_episode_steps;
    res_.info.action_executable = task_ != Task::Chain || ok;
    fill();
    return res_;
  }

 private:
  static constexpr const char* kWords[4] = {"alpha", "bravo", "charlie", "delta"};
  void fill() {
    res_.observation.state_text =
        task_ == Task::Bandit ? "a room" : std::string("at ") + kWords[state_ % 4];
    res_.observation.goal_text = task_ == Task::Chain ? "reach the end" : "win";
    res_.info.action_mask.assign(static_cast<size_t>(spaces_.n_actions()), 1);
    res_.info.subgoals_satisfied = task_ == Task::Chain ? state_ : 0;
    res_.info.subgoals_total = task_ == Task::Chain ? 4 : 1;
    res_.info.success = res_.terminated && res_.reward > 0;
  }
  Task task_;
  Spaces spaces_;
  int state_ = 0, t_ = 0;
  StepResult res_;
};

class TinySource : public EnvSource {
 public:
  explicit TinySource(Task task) : task_(task) {}
  std::unique_ptr<Simulator> make() override { return std::make_unique<Tiny>(task_); }

 private:
  Task task_;
};

struct Collect : TrainCallbacks {
  std::vector<EpisodeSummary> episodes;
  std::vector<std::map<std::string, double>> updates;
  uint64_t stop_after = 0;
  bool on_episode(const EpisodeSummary& e) override {
    episodes.push_back(e);
    return stop_after == 0 || episodes.size() < stop_after;
  }
  void on_update(const std::vector<Metric>& metrics) override {
    std::map<std::string, double> m;
    for (const auto& x : metrics) m[x.key] = x.value;
    updates.push_back(std::move(m));
  }
  std::vector<double> rewards() const {
    std::vector<double> r;
    for (const auto& e : episodes) r.push_back(e.reward);
    return r;
  }
  double mean_reward_last(size_t n) const {
    n = std::min(n, episodes.size());
    double s = 0;
    for (size_t i = episodes.size() - n; i < episodes.size(); ++i) s += episodes[i].reward;
    return n ? s / static_cast<double>(n) : 0;
  }
};

inline std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline Params ppo_params(std::vector<std::pair<std::string, ParamValue>> given = {}) {
  Params p;
  for (auto& [k, v] : given) p.set(k, v);
  return Params::with_defaults(plugins::PpoLearner::info().params, p);
}

// Small rollouts and a larger step size, so tiny tasks learn in a few thousand steps.
inline Params fast_params(std::vector<std::pair<std::string, ParamValue>> given = {}) {
  std::vector<std::pair<std::string, ParamValue>> all = {
      {"n_steps", int64_t{128}}, {"batch_size", int64_t{32}}, {"learning_rate", 1e-3}};
  for (auto& g : given) all.push_back(g);
  Params p;
  for (auto& [k, v] : all) p.set(k, v);
  return Params::with_defaults(plugins::PpoLearner::info().params, p);
}

}  // namespace lithe::ppo_test

#endif  // LITHE_PLUGINS_LEARNER_PPO_PPO_TEST_SUPPORT_H_
