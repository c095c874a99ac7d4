#include "lithe/testing/conformance.h"

#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <optional>
#include <random>
#include <set>
#include <sstream>

#include "lithe/sdk/error.h"
#include "lithe/testing/switches.h"

namespace lithe::testing {

namespace {

std::string action_str(const Spaces& s, Action a) {
  std::string prim = a.primitive >= 0 && a.primitive < static_cast<int>(s.primitive_names.size())
                         ? s.primitive_names[static_cast<size_t>(a.primitive)]
                         : std::to_string(a.primitive);
  std::string obj = a.object >= 0 && a.object < static_cast<int>(s.object_names.size())
                        ? s.object_names[static_cast<size_t>(a.object)]
                        : std::to_string(a.object);
  return prim + "(" + obj + ")";
}

// Compares everything observable of two step results.
bool same_result(const StepResult& x, const StepResult& y) {
  return x.observation.state_text == y.observation.state_text &&
         x.observation.goal_text == y.observation.goal_text &&
         x.observation.facts == y.observation.facts && x.reward == y.reward &&
         x.terminated == y.terminated && x.truncated == y.truncated &&
         x.info.action_mask == y.info.action_mask &&
         x.info.action_executable == y.info.action_executable &&
         x.info.action_succeeded == y.info.action_succeeded && x.info.feedback == y.info.feedback &&
         x.info.subgoals_satisfied == y.info.subgoals_satisfied && x.info.success == y.info.success;
}

template <class E, class F>
bool throws(F&& f) {
  try {
    f();
  } catch (const E&) {
    return true;
  } catch (const PluginError& e) {
    // Through a plugin boundary the type becomes PluginError; the status code survives.
    if constexpr (std::is_same_v<E, StateError>) return e.code() == LITHE_ERROR_STATE;
    if constexpr (std::is_same_v<E, InvalidArgument>)
      return e.code() == LITHE_ERROR_INVALID_ARGUMENT;
    return false;
  } catch (...) {
    return false;
  }
  return false;
}

void check_result(Report& r, const Spaces& s, const StepResult& res, uint32_t parts,
                  bool expect_text, const std::string& where) {
  r.expect(std::isfinite(res.reward), where + ": reward is not finite");
  if (parts & kObsMask) {
    r.expect(res.info.action_mask.size() == static_cast<size_t>(s.n_actions()),
             where + ": action mask has " + std::to_string(res.info.action_mask.size()) +
                 " entries, expected " + std::to_string(s.n_actions()));
  }
  if ((parts & kObsText) && expect_text) {
    r.expect(!res.observation.state_text.empty(), where + ": empty state text");
    r.expect(!res.observation.goal_text.empty(), where + ": empty goal text");
  }
  if (!(parts & kObsText)) {
    r.expect(res.observation.state_text.empty() && res.observation.goal_text.empty(),
             where + ": text computed although not asked for");
  }
  for (const auto& f : res.observation.facts) {
    bool ok = f.a >= 0 && f.a < s.n_objects && f.b >= -1 && f.b < s.n_objects &&
              static_cast<int>(f.predicate) >= 0 && static_cast<int>(f.predicate) < kNumPredicates;
    if (!r.expect(ok, where + ": fact with an index out of range")) break;
  }
  r.expect(
      res.info.subgoals_satisfied >= 0 && res.info.subgoals_satisfied <= res.info.subgoals_total,
      where + ": subgoals_satisfied outside [0, subgoals_total]");
}

void check_spaces(Report& r, const Spaces& s) {
  r.expect(s.n_primitives > 0, "no primitives");
  r.expect(s.n_objects > 0, "no action objects");
  r.expect(s.primitive_names.size() == static_cast<size_t>(s.n_primitives),
           "primitive_names size differs from n_primitives");
  r.expect(s.object_names.size() == static_cast<size_t>(s.n_objects),
           "object_names size differs from n_objects");
  r.expect(s.activity_object.size() == static_cast<size_t>(s.n_objects),
           "activity_object size differs from n_objects");
  r.expect(s.max_episode_steps > 0, "max_episode_steps must be positive");
  r.expect(s.autoreset == AutoReset::Disabled, "auto-reset must be disabled");
  r.expect(std::set<std::string>(s.object_names.begin(), s.object_names.end()).size() ==
               s.object_names.size(),
           "object names are not unique");
}

// Half the time an executable action (by the mask), otherwise anything.
Action random_action(const Spaces& s, const StepResult& res, std::mt19937_64& rng) {
  std::vector<int32_t> executable;
  for (int32_t i = 0; i < s.n_actions(); ++i)
    if (res.info.action_mask[static_cast<size_t>(i)]) executable.push_back(i);
  if (!executable.empty() && (rng() & 1u)) return s.unflat(executable[rng() % executable.size()]);
  return s.unflat(static_cast<int32_t>(rng() % static_cast<uint64_t>(s.n_actions())));
}

// The contract of one step taken from `before`.
void check_step(Report& r, const Spaces& s, const SimulatorCheck& opt, const StepResult& before,
                Action a, const StepResult& res, int t, const std::string& where) {
  const bool masked_ok = before.info.action_mask[static_cast<size_t>(s.flat(a))] != 0;
  check_result(r, s, res, kObsAll, opt.expect_text, where);
  r.expect(res.info.action_executable == masked_ok,
           where + ": mask said " + (masked_ok ? "executable" : "not executable") +
               " but the step said otherwise");
  if (!res.info.action_executable) {
    r.expect(res.observation.facts == before.observation.facts,
             where + ": a non-executable action changed the state");
    r.expect(res.reward <= 0.0, where + ": a non-executable action was rewarded");
  }
  r.expect(res.info.episode_step == t + 1, where + ": episode_step did not advance by one");
  r.expect(!(res.terminated && !res.info.success), where + ": terminated without success");
}

// One episode of random play, checked at every step; its actions and results (reset first).
void play_episode(Report& r, Simulator& sim, const Spaces& s, const SimulatorCheck& opt, int ep,
                  std::mt19937_64& rng, std::vector<Action>& actions,
                  std::vector<StepResult>& results) {
  const uint64_t seed = opt.seed + static_cast<uint64_t>(ep);
  StepResult res = sim.reset(seed, {}, kObsAll);
  std::string where = "episode " + std::to_string(ep) + " reset";
  check_result(r, s, res, kObsAll, opt.expect_text, where);
  r.expect(!res.terminated && !res.truncated, where + ": reset returned a finished episode");
  r.expect(res.info.episode_step == 0, where + ": episode_step is not 0");
  results.push_back(res);
  for (int t = 0; t < s.max_episode_steps + 1; ++t) {
    const Action a = random_action(s, res, rng);
    where = "episode " + std::to_string(ep) + " step " + std::to_string(t) + " " + action_str(s, a);
    StepResult next = sim.step(a, kObsAll);
    actions.push_back(a);
    results.push_back(next);
    check_step(r, s, opt, res, a, next, t, where);
    res = std::move(next);
    if (res.terminated || res.truncated) break;
    if (!r.expect(t + 1 < s.max_episode_steps, where + ": not truncated at max_episode_steps"))
      break;
  }
  if (res.terminated || res.truncated) {
    r.expect(throws<StateError>([&] { sim.step(actions.back()); }),
             "episode " + std::to_string(ep) + ": step after the end must throw StateError");
  }
}

void check_bad_actions(Report& r, Simulator& sim, const Spaces& s, const SimulatorCheck& opt) {
  sim.reset(opt.seed, {}, kObsAll);
  r.expect(throws<InvalidArgument>([&] {
             sim.step(Action{s.n_primitives, 0});
           }),
           "a primitive outside the space must throw InvalidArgument");
  r.expect(throws<InvalidArgument>([&] {
             sim.step(Action{0, s.n_objects});
           }),
           "an object outside the space must throw InvalidArgument");
  r.expect(throws<InvalidArgument>([&] {
             sim.step(Action{-1, 0});
           }),
           "a negative primitive must throw InvalidArgument");
}

// Observation parts: facts alone equal the facts of a full request.
void check_parts(Report& r, Simulator& sim, const SimulatorCheck& opt) {
  StepResult full = sim.reset(opt.seed, {}, kObsAll);
  StepResult facts = sim.reset(opt.seed, {}, kObsFacts);
  r.expect(facts.observation.facts == full.observation.facts,
           "facts differ between a full and a facts-only reset");
  r.expect(facts.observation.state_text.empty(), "facts-only reset rendered text");
}

// Determinism on a fresh instance, and reset reproducing the same episode.
void check_replay(Report& r, const std::function<std::unique_ptr<Simulator>()>& make,
                  const SimulatorCheck& opt, const std::vector<std::vector<Action>>& played,
                  const std::vector<std::vector<StepResult>>& seen) {
  try {
    auto again = make();
    for (size_t ep = 0; ep < played.size(); ++ep) {
      StepResult res = again->reset(opt.seed + ep, {}, kObsAll);
      bool same = same_result(res, seen[ep][0]);
      for (size_t t = 0; same && t < played[ep].size(); ++t) {
        res = again->step(played[ep][t], kObsAll);
        same = same_result(res, seen[ep][t + 1]);
      }
      r.expect(same, "episode " + std::to_string(ep) +
                         ": same seed and actions gave a different trajectory");
    }
  } catch (const std::exception& e) {
    r.fail(std::string("replay failed: ") + e.what());
  }
}

void check_seed_variation(Report& r, const std::vector<std::vector<StepResult>>& seen) {
  if (seen.size() < 2) return;
  bool varied = false;
  for (size_t ep = 1; ep < seen.size(); ++ep)
    varied = varied || seen[ep][0].observation.facts != seen[0][0].observation.facts ||
             seen[ep][0].observation.state_text != seen[0][0].observation.state_text;
  r.expect(varied, "different seeds all gave the same first state");
}

}  // namespace

// The simulator contract, one check after another.
Report check_simulator(const std::function<std::unique_ptr<Simulator>()>& make,
                       const SimulatorCheck& opt) {
  Report r("simulator");
  std::unique_ptr<Simulator> sim;
  try {
    sim = make();
  } catch (const std::exception& e) {
    r.fail(std::string("could not create: ") + e.what());
    return r;
  }
  const Spaces s = sim->spaces();
  check_spaces(r, s);
  if (!r.ok()) return r;

  r.expect(throws<StateError>([&] {
             sim->step(Action{0, 0});
           }),
           "step before reset must throw StateError");

  std::mt19937_64 rng(opt.seed);
  std::vector<std::vector<Action>> played(static_cast<size_t>(std::max(opt.episodes, 0)));
  std::vector<std::vector<StepResult>> seen(played.size());
  for (int ep = 0; ep < opt.episodes; ++ep)
    play_episode(r, *sim, s, opt, ep, rng, played[static_cast<size_t>(ep)],
                 seen[static_cast<size_t>(ep)]);
  check_bad_actions(r, *sim, s, opt);
  check_parts(r, *sim, opt);
  check_replay(r, make, opt, played, seen);
  if (opt.expect_seed_variation) check_seed_variation(r, seen);
  return r;
}

Report check_activity(const ActivityData& a, bool expect_completed) {
  ActivityCheck options;
  options.expect_completed = expect_completed;
  return check_activity(a, options);
}

Report check_activity(const ActivityData& a, const ActivityCheck& options) {
  return check_activity_data(a, options);
}

Report check_encoder(Encoder& enc, const std::vector<std::string>& corpus_in) {
  Report r("encoder");
  std::vector<std::string> corpus = corpus_in;
  if (corpus.empty()) {
    corpus = {"cabinet_1 is dusty. bowl_1 is inside cabinet_2.",
              "countertop_1 is in reach of robot.",
              "For every cabinet, the following is NOT true: the cabinet is dusty.", "",
              "window_1 is open. window_2 is open."};
  }
  std::vector<std::string_view> views(corpus.begin(), corpus.end());
  try {
    if (enc.needs_fit()) enc.fit(views.data(), views.size());
    const size_t d = enc.dim();
    if (!r.expect(d > 0, "dimension is 0")) return r;
    std::vector<float> batch(views.size() * d, std::nanf(""));
    enc.encode(views.data(), views.size(), batch.data());
    for (float x : batch)
      if (!r.expect(std::isfinite(x), "non-finite value in an encoding")) break;
    auto row = [&](size_t i) { return batch.begin() + static_cast<long>(i * d); };
    for (size_t i = 0; i < views.size(); ++i) {
      std::vector<float> one = enc.encode_one(views[i]);
      std::vector<float> twice = enc.encode_one(views[i]);
      r.expect(one == twice, "encoding text " + std::to_string(i) + " twice differs");
      r.expect(std::equal(one.begin(), one.end(), row(i)),
               "batch row " + std::to_string(i) + " differs from a single call");
      // Every pair of different texts: one constant vector for all (even of unit length) fails.
      for (size_t j = 0; j < i; ++j)
        if (corpus[i] != corpus[j])
          r.expect(!std::equal(row(j), row(j) + static_cast<long>(d), row(i)),
                   "different texts " + std::to_string(j) + " and " + std::to_string(i) +
                       " gave identical encodings");
      if (enc.has_sparse()) {
        SparseVector sv = enc.encode_sparse(views[i]);
        std::vector<float> dense(d, 0.0f);
        bool sorted = sv.indices.size() == sv.values.size();
        for (size_t k = 0; sorted && k < sv.indices.size(); ++k) {
          sorted = sv.indices[k] < d && (k == 0 || sv.indices[k - 1] < sv.indices[k]);
          if (sorted) dense[sv.indices[k]] = sv.values[k];
        }
        r.expect(sorted, "sparse form of text " + std::to_string(i) +
                             " has unsorted or out-of-range indices");
        r.expect(dense == one, "sparse form of text " + std::to_string(i) + " differs from dense");
      }
    }
    r.expect(enc.dim() == d, "the dimension changed after encoding");
    if (enc.needs_fit()) {
      // A fit replaces what an earlier one learnt: after fitting on another corpus and then on
      // this one again, the encoder is the one fitted first.
      std::vector<std::string_view> other(views.begin(), views.begin() + 1);
      enc.fit(other.data(), other.size());
      enc.fit(views.data(), views.size());
      r.expect(enc.dim() == d, "the dimension changed with fit");
      std::vector<float> again(views.size() * d);
      if (enc.dim() == d) enc.encode(views.data(), views.size(), again.data());
      r.expect(again == batch, "fit twice on the same corpus gave another encoder");
    }
  } catch (const std::exception& e) {
    r.fail(std::string("threw: ") + e.what());
  }
  return r;
}

namespace {
struct RecordingCallbacks : TrainCallbacks {
  std::vector<EpisodeSummary> episodes;
  uint64_t stop_after = 0;  // 0 = never
  bool on_episode(const EpisodeSummary& e) override {
    episodes.push_back(e);
    return stop_after == 0 || episodes.size() < stop_after;
  }
};
// Six lights: a space of another size than the default SwitchesSource's four.
struct SixSwitches : EnvSource {
  std::unique_ptr<Simulator> make() override { return std::make_unique<Switches>(6); }
};

// Whether `f` throws, and its message ("" when it did not).
template <class F>
std::optional<std::string> error_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return std::string(e.what());
  }
  return std::nullopt;
}

// init_from of the policy saved at `path` (trained on a space of `source_actions` actions).
void check_transfer(const std::function<std::unique_ptr<Learner>()>& make, const std::string& path,
                    int source_actions, Encoder& encoder, const LearnerCheck& opt, Report& r) {
  try {
    make()->init_from(path, {});
  } catch (const Error& e) {
    if (e.code() == LITHE_ERROR_UNSUPPORTED) {
      r.expect(!opt.expect_transfer, std::string("init_from is not supported: ") + e.what());
      return;
    }
  } catch (const std::exception&) {
  }  // the options below say what went wrong
  SixSwitches six;
  EnvSource& target = opt.transfer_envs ? *opt.transfer_envs : six;
  auto sim = target.make();
  const Spaces& s = sim->spaces();
  r.expect(s.n_actions() != source_actions, "transfer_envs has the action space of envs (" +
                                                std::to_string(source_actions) +
                                                " actions): give one of another size");
  StepResult first = sim->reset(3, {}, kObsAll);
  for (const Params& options : opt.transfer_options) {
    std::string label = "init_from with options {";
    for (const auto& [key, value] : options.values())
      label += (label.back() == '{' ? "" : ", ") + key + ": " + param_to_string(value);
    label += "}: ";
    try {
      auto learner = make();
      learner->init_from(path, options);
      RecordingCallbacks cb;
      learner->train(target, encoder, Budget{0, opt.episodes}, cb);
      r.expect(cb.episodes.size() == opt.episodes,
               label + "trained " + std::to_string(cb.episodes.size()) + " episodes on the target");
      Action a = learner->act(s, first.observation, first.info, encoder, true);
      r.expect(a.primitive >= 0 && a.primitive < s.n_primitives && a.object >= 0 &&
                   a.object < s.n_objects,
               label + "act returned an action outside the target's space");
    } catch (const std::exception& e) {
      r.fail(label + "threw: " + e.what());
    }
  }
  Params unknown;
  unknown.set("lithe_conformance_no_such_option", true);
  const auto refused = error_of([&] { make()->init_from(path, unknown); });
  r.expect(refused && refused->find("lithe_conformance_no_such_option") != std::string::npos,
           "init_from accepted an option it does not declare, or its error does not name it" +
               (refused ? " (" + *refused + ")" : std::string()));
  const std::string missing = path + ".missing";
  const auto absent = error_of([&] { make()->init_from(missing, {}); });
  r.expect(absent && absent->find(missing) != std::string::npos,
           "init_from of a missing file did not fail naming it" +
               (absent ? " (" + *absent + ")" : std::string()));
}

}  // namespace

Report check_learner(const std::function<std::unique_ptr<Learner>()>& make, EnvSource& envs,
                     Encoder& encoder, const LearnerCheck& opt) {
  Report r("learner");
  try {
    auto learner = make();
    RecordingCallbacks cb;
    learner->train(envs, encoder, Budget{0, opt.episodes}, cb);
    r.expect(cb.episodes.size() == opt.episodes, "trained " + std::to_string(cb.episodes.size()) +
                                                     " episodes for a budget of " +
                                                     std::to_string(opt.episodes));
    for (size_t i = 0; i < cb.episodes.size(); ++i) {
      const auto& e = cb.episodes[i];
      r.expect(e.episode == i, "episode indices are not 0, 1, 2, ...");
      r.expect(e.length > 0 && std::isfinite(e.reward), "episode with no steps or bad reward");
      r.expect(i == 0 || e.total_steps >= cb.episodes[i - 1].total_steps,
               "total_steps went backwards");
    }

    RecordingCallbacks stopper;
    stopper.stop_after = 1;
    learner->train(envs, encoder, Budget{0, opt.episodes + 5}, stopper);
    r.expect(stopper.episodes.size() == 1, "a callback returning false did not stop training (" +
                                               std::to_string(stopper.episodes.size()) +
                                               " episodes)");

    auto sim = envs.make();
    const Spaces& s = sim->spaces();
    StepResult first = sim->reset(7, {}, kObsAll);
    Action a = learner->act(s, first.observation, first.info, encoder, true);
    r.expect(
        a.primitive >= 0 && a.primitive < s.n_primitives && a.object >= 0 && a.object < s.n_objects,
        "act returned an action outside the space");
    Action a2 = learner->act(s, first.observation, first.info, encoder, true);
    r.expect(a == a2, "deterministic act differs between two calls");

    // A name of this process and call: test processes run in parallel in one scratch folder.
    static std::atomic<int> calls{0};
    const std::string path = (std::filesystem::path(opt.scratch_dir) /
                              ("lithe_conformance_policy_" + std::to_string(::getpid()) + "_" +
                               std::to_string(calls++) + ".bin"))
                                 .string();
    learner->save(path);
    auto loaded = make();
    loaded->load(path);
    Action b = loaded->act(s, first.observation, first.info, encoder, true);
    r.expect(a == b, "save then load into a fresh learner changed the deterministic action");
    check_transfer(make, path, s.n_actions(), encoder, opt, r);
    std::filesystem::remove(path);
  } catch (const std::exception& e) {
    r.fail(std::string("threw: ") + e.what());
  }
  return r;
}

}  // namespace lithe::testing
