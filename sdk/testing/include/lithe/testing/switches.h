// Switches: a tiny simulator with a known optimum, for testing learners and the SDK machinery
// without a household world (like SB3's identity environments). n lights; TOGGLE_ON / TOGGLE_OFF
// switch one; every other action is not executable; the goal is all lights on. Seeds vary which
// lights start on. The optimal policy switches on each light that is off, once, and gets 200 for
// the episode minus nothing.
//
// A `Fault` breaks one rule of the simulator contract on purpose, so tests can show that the
// conformance suite catches it.
#ifndef LITHE_TESTING_SWITCHES_H_
#define LITHE_TESTING_SWITCHES_H_

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "lithe/sdk/encoder.h"
#include "lithe/sdk/error.h"
#include "lithe/sdk/learner.h"
#include "lithe/sdk/simulator.h"

namespace lithe::testing {

class Switches : public Simulator {
 public:
  enum class Fault { None, LyingMask, NoStateError, Nondeterministic, IgnoresParts };

  explicit Switches(int n = 4, int max_steps = 12, Fault fault = Fault::None)
      : n_(n), fault_(fault) {
    spaces_.n_objects = n;
    for (int p = 0; p < kNumPrimitives; ++p)
      spaces_.primitive_names.emplace_back(primitive_name(static_cast<Primitive>(p)));
    for (int i = 0; i < n; ++i) {
      spaces_.object_names.push_back("light_" + std::to_string(i + 1));
      spaces_.activity_object.push_back(i);
    }
    spaces_.max_episode_steps = max_steps;
  }

  const Spaces& spaces() const override { return spaces_; }

  const StepResult& reset(uint64_t seed, const Params&, uint32_t parts) override {
    // The Nondeterministic fault leaks state between instances, like a global RNG would.
    static uint64_t noise = 0;
    std::mt19937_64 rng(seed + (fault_ == Fault::Nondeterministic ? noise++ : 0));
    on_.assign(static_cast<size_t>(n_), false);
    for (int i = 0; i < n_; ++i) on_[static_cast<size_t>(i)] = (rng() % 3) == 0;
    if (all_on()) on_[0] = false;
    step_ = 0;
    done_ = false;
    res_ = StepResult{};
    fill(parts, true, true, "");
    return res_;
  }

  const StepResult& step(Action a, uint32_t parts) override {
    if (on_.empty() || (done_ && fault_ != Fault::NoStateError)) throw StateError("reset first");
    if (a.primitive < 0 || a.primitive >= kNumPrimitives || a.object < 0 || a.object >= n_)
      throw InvalidArgument("action out of range");
    const auto i = static_cast<size_t>(a.object);
    const int before = count_on();
    bool ok = executable(a);
    if (ok) on_[i] = a.primitive == LITHE_PRIM_TOGGLE_ON;
    ++step_;
    res_.reward = ok ? 200.0 * (count_on() - before) / n_ : -1.0;
    res_.terminated = all_on();
    res_.truncated = !res_.terminated && step_ >= spaces_.max_episode_steps;
    done_ = res_.terminated || res_.truncated;
    fill(parts, ok, ok, ok ? "" : "nothing to toggle");
    return res_;
  }

 private:
  bool executable(Action a) const {
    const bool on = on_[static_cast<size_t>(a.object)];
    return (a.primitive == LITHE_PRIM_TOGGLE_ON && !on) ||
           (a.primitive == LITHE_PRIM_TOGGLE_OFF && on);
  }
  int count_on() const {
    int c = 0;
    for (bool b : on_) c += b ? 1 : 0;
    return c;
  }
  bool all_on() const { return count_on() == n_; }

  void fill(uint32_t parts, bool executable_, bool succeeded, const std::string& feedback) {
    res_.observation.facts.clear();
    res_.observation.state_text.clear();
    res_.observation.goal_text.clear();
    for (int i = 0; i < n_; ++i) {
      if (!on_[static_cast<size_t>(i)]) continue;
      res_.observation.facts.push_back(Fact{Predicate::ToggledOn, i, -1});
      if ((parts & kObsText) || fault_ == Fault::IgnoresParts)
        res_.observation.state_text +=
            spaces_.object_names[static_cast<size_t>(i)] + " is toggled on. ";
    }
    if ((parts & kObsText) || fault_ == Fault::IgnoresParts) {
      res_.observation.state_text += "the robot is here.";
      res_.observation.goal_text = "For every light, the light is toggled on.";
    }
    res_.info.action_mask.assign(static_cast<size_t>(spaces_.n_actions()), 0);
    for (int p = 0; p < kNumPrimitives; ++p)
      for (int i = 0; i < n_; ++i)
        res_.info.action_mask[static_cast<size_t>(spaces_.flat({p, i}))] =
            executable({p, i}) ? 1 : 0;
    if (fault_ == Fault::LyingMask) res_.info.action_mask[0] = 1;  // GRASP(light_1) never works
    res_.info.action_executable = executable_;
    res_.info.action_succeeded = succeeded;
    res_.info.feedback = feedback;
    res_.info.subgoals_satisfied = count_on();
    res_.info.subgoals_total = n_;
    res_.info.success = all_on();
    res_.info.episode_step = step_;
  }

  int n_;
  Fault fault_;
  Spaces spaces_;
  std::vector<bool> on_;
  int step_ = 0;
  bool done_ = false;
  StepResult res_;
};

// A deterministic 27-dimensional encoder (letter counts a-z plus length) for learner tests
// that need an encoder but not a good one.
class LetterCountEncoder : public Encoder {
 public:
  size_t dim() const override { return 27; }
  void encode(const std::string_view* texts, size_t n, float* out) override {
    for (size_t i = 0; i < n; ++i) {
      float* row = out + 27 * i;
      std::fill(row, row + 27, 0.0f);
      for (char c : texts[i])
        if (c >= 'a' && c <= 'z') row[c - 'a'] += 1.0f;
      row[26] = static_cast<float>(texts[i].size());
    }
  }
};

// Makes Switches simulators for learners.
class SwitchesSource : public EnvSource {
 public:
  std::unique_ptr<Simulator> make() override { return std::make_unique<Switches>(); }
};

}  // namespace lithe::testing

#endif  // LITHE_TESTING_SWITCHES_H_
