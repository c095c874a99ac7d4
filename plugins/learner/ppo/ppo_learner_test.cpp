// The ppo learner on tasks with known answers (SB3's own tests do the same: a bandit, an
// identity task, a short deterministic chain), its determinism, budgets, metrics, and the
// learner conformance suite.
#include "ppo_learner.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <functional>
#include <map>
#include <set>

#include "lithe/host/test/plugin_under_test.h"
#include "lithe/testing/conformance.h"
#include "lithe/testing/switches.h"
#include "ppo_test_support.h"

using namespace lithe;
using lithe::plugins::PpoLearner;
using namespace lithe::ppo_test;

namespace {

// The return of one greedy episode (seed 0).
double greedy_return(PpoLearner& learner, EnvSource& envs, Encoder& encoder) {
  auto sim = envs.make();
  const StepResult* r = &sim->reset(0, {}, kObsAll);
  double total = 0;
  while (!r->terminated && !r->truncated) {
    r = &sim->step(learner.act(sim->spaces(), r->observation, r->info, encoder, true));
    total += r->reward;
  }
  return total;
}

}  // namespace

TEST_CASE("ppo passes the learner conformance suite", "[ppo]") {
  testing::LetterCountEncoder encoder;
  testing::SwitchesSource envs;
  testing::LearnerCheck opt;
  opt.scratch_dir = std::filesystem::temp_directory_path().string();
  const auto plugin = lithe::host::test::plugin_under_test();
  auto report = testing::check_learner(
      [&] {
        return plugin.make_learner("ppo", ppo_params({{"n_steps", int64_t{32}}}));
      },
      envs, encoder, opt);
  INFO(report.text());
  REQUIRE(report.ok());
}

TEST_CASE("ppo solves a bandit", "[ppo][tasks]") {
  WordEncoder encoder;
  TinySource envs(Task::Bandit);
  PpoLearner learner(fast_params());
  Collect c;
  learner.train(envs, encoder, Budget{2048, 0}, c);
  auto sim = envs.make();
  const StepResult& r = sim->reset(0, {}, kObsAll);
  CHECK(learner.act(sim->spaces(), r.observation, r.info, encoder, true) == Action{3, 0});
  CHECK(c.mean_reward_last(100) > 0.9);
}

TEST_CASE("ppo solves an identity task", "[ppo][tasks]") {
  WordEncoder encoder;
  TinySource envs(Task::Identity);
  PpoLearner learner(fast_params());
  Collect c;
  learner.train(envs, encoder, Budget{4096, 0}, c);
  auto sim = envs.make();
  std::set<int32_t> right;
  for (uint64_t seed = 0; seed < 32; ++seed) {
    const StepResult& r = sim->reset(seed, {}, kObsAll);
    const Action a = learner.act(sim->spaces(), r.observation, r.info, encoder, true);
    if (sim->step(a).reward > 0) right.insert(a.object);
  }
  CHECK(right.size() == 4);  // every target answered correctly at least once
  CHECK(c.mean_reward_last(100) > 0.9);
}

TEST_CASE("ppo solves a short deterministic chain, dense and sparse input", "[ppo][tasks]") {
  for (const std::string input : {"dense", "sparse"}) {
    INFO(input);
    WordEncoder encoder;
    TinySource envs(Task::Chain);
    PpoLearner learner(fast_params({{"input", input}}));
    Collect c;
    learner.train(envs, encoder, Budget{8192, 0}, c);
    CHECK(greedy_return(learner, envs, encoder) == 200.0);  // all four links, no invalid action
  }
}

TEST_CASE("ppo with use_mask never takes a masked action", "[ppo]") {
  WordEncoder encoder;
  testing::SwitchesSource envs;
  PpoLearner learner(fast_params({{"use_mask", true}}));
  Collect c;
  learner.train(envs, encoder, Budget{512, 0}, c);
  int invalid = 0;
  for (const auto& e : c.episodes) invalid += e.invalid_actions;
  CHECK(invalid == 0);
  PpoLearner unmasked(fast_params());
  Collect u;
  unmasked.train(envs, encoder, Budget{512, 0}, u);
  int invalid_unmasked = 0;
  for (const auto& e : u.episodes) invalid_unmasked += e.invalid_actions;
  CHECK(invalid_unmasked > 50);
}

TEST_CASE("ppo: the same seed trains bit-identically, another seed differently", "[ppo]") {
  WordEncoder encoder;
  testing::SwitchesSource envs;
  auto run = [&](int64_t seed, int64_t n_envs) {
    PpoLearner learner(fast_params({{"seed", seed}, {"n_envs", n_envs}}));
    Collect c;
    learner.train(envs, encoder, Budget{600, 0}, c);
    return std::make_pair(learner.policy()->params(), c.rewards());
  };
  const auto a = run(5, 1), b = run(5, 1), other = run(6, 1);
  CHECK(a.first == b.first);
  CHECK(a.second == b.second);
  CHECK(a.first != other.first);
  const auto two = run(5, 2), two_again = run(5, 2);
  CHECK(two.first == two_again.first);
}

// Through the built .so, so with the kernels the loader picks for this CPU (AVX-512 packets are
// 64 bytes; malloc promises 16): blocks of 16 to 112 bytes held alive before each run move the
// addresses the learner's buffers get. Those buffers are aligned, so the runs are the same bit
// for bit; with std::vector's addresses the last bits of the weights differed from run to run.
TEST_CASE("ppo through its plugin trains bit-identically wherever the heap puts its buffers",
          "[ppo]") {
  const auto plugin = lithe::host::test::plugin_under_test();
  WordEncoder encoder;
  testing::SwitchesSource envs;
  const auto dir = std::filesystem::temp_directory_path() / "ppo_heap_layout";
  std::filesystem::create_directories(dir);
  auto run = [&](int shift, const std::string& input) {
    std::vector<std::unique_ptr<char[]>> held;
    for (int i = 0; i <= shift; ++i) held.emplace_back(new char[static_cast<size_t>(16 * (i + 1))]);
    auto learner = plugin.make_learner(
        "ppo", fast_params({{"seed", int64_t{5}}, {"input", input}, {"n_envs", int64_t{2}}}));
    Collect c;
    learner->train(envs, encoder, Budget{600, 0}, c);
    const auto path = (dir / ("policy_" + input + std::to_string(shift))).string();
    learner->save(path);
    return read_bytes(path);
  };
  for (const std::string input : {"dense", "sparse"}) {
    INFO(input);
    const std::string first = run(0, input);
    for (int shift = 1; shift < 8; ++shift) {
      INFO(shift);
      CHECK(run(shift, input) == first);
    }
  }
  std::filesystem::remove_all(dir);
}

TEST_CASE("ppo: step and episode budgets, callbacks stop cleanly, SB3's metric keys", "[ppo]") {
  WordEncoder encoder;
  testing::SwitchesSource envs;
  {
    PpoLearner learner(fast_params({{"n_steps", int64_t{100}}}));
    Collect c;
    learner.train(envs, encoder, Budget{250, 0}, c);
    // SB3's learn(): whole rollouts while steps < total, so 300 steps in three updates
    REQUIRE(c.updates.size() == 3);
    CHECK(c.updates.back().at("time/total_timesteps") == 300);
    for (const char* key :
         {"rollout/ep_rew_mean", "rollout/ep_len_mean", "time/fps", "time/iterations",
          "time/time_elapsed", "time/total_timesteps", "train/approx_kl", "train/clip_fraction",
          "train/entropy_loss", "train/policy_gradient_loss", "train/value_loss",
          "train/explained_variance", "train/learning_rate", "train/n_updates", "train/clip_range",
          "train/loss"}) {
      INFO(key);
      CHECK(c.updates.back().count(key) == 1);
    }
    CHECK(c.updates.back().at("train/n_updates") == 30);  // epochs, as SB3 counts
  }
  {
    PpoLearner learner(fast_params());
    Collect c;
    learner.train(envs, encoder, Budget{0, 7}, c);
    CHECK(c.episodes.size() == 7);
    Collect stopper;
    stopper.stop_after = 3;
    learner.train(envs, encoder, Budget{0, 100}, stopper);
    CHECK(stopper.episodes.size() == 3);
  }
}

TEST_CASE("ppo: linear schedules and target_kl as SB3", "[ppo]") {
  WordEncoder encoder;
  testing::SwitchesSource envs;
  PpoLearner learner(fast_params({{"lr_schedule", std::string("linear")},
                                  {"clip_range_schedule", std::string("linear")},
                                  {"n_steps", int64_t{100}}}));
  Collect c;
  learner.train(envs, encoder, Budget{400, 0}, c);
  REQUIRE(c.updates.size() == 4);
  // progress_remaining after 100, 200, 300, 400 of 400 steps
  CHECK(c.updates[0].at("train/learning_rate") == Approx(1e-3 * 0.75));
  CHECK(c.updates[1].at("train/clip_range") == Approx(0.2 * 0.5));
  PpoLearner early(fast_params({{"target_kl", 1e-9}, {"n_steps", int64_t{100}}}));
  Collect e;
  early.train(envs, encoder, Budget{100, 0}, e);
  CHECK(e.updates.at(0).at("train/n_updates") == 1);  // stopped in the first epoch
}

TEST_CASE("ppo action_head joint: one head over every pair solves the tiny tasks", "[ppo][tasks]") {
  WordEncoder encoder;
  {
    TinySource envs(Task::Identity);
    PpoLearner learner(fast_params({{"action_head", std::string("joint")}}));
    Collect c;
    learner.train(envs, encoder, Budget{4096, 0}, c);
    // one logit per (primitive, object) pair, no object head
    std::set<std::string> names;
    for (const auto& t : learner.policy()->tensors()) names.insert(t.name);
    CHECK(names.count("action_net.weight") == 1);
    CHECK(names.count("object_net.weight") == 0);
    CHECK(learner.policy()->arch().first_head_size() == kNumPrimitives * 4);
    auto sim = envs.make();
    int right = 0;
    for (uint64_t seed = 0; seed < 32; ++seed) {
      const StepResult& r = sim->reset(seed, {}, kObsAll);
      right +=
          sim->step(learner.act(sim->spaces(), r.observation, r.info, encoder, true)).reward > 0;
    }
    CHECK(right == 32);
    CHECK(c.mean_reward_last(100) > 0.9);
  }
  {
    TinySource envs(Task::Chain);
    PpoLearner learner(fast_params({{"action_head", std::string("joint")}}));
    Collect c;
    learner.train(envs, encoder, Budget{8192, 0}, c);
    CHECK(greedy_return(learner, envs, encoder) == 200.0);
  }
}

TEST_CASE("ppo action_head joint: the mask is the simulator's pair mask, seeds reproduce",
          "[ppo]") {
  WordEncoder encoder;
  testing::SwitchesSource envs;
  auto run = [&](bool mask, int64_t seed) {
    PpoLearner learner(
        fast_params({{"action_head", std::string("joint")}, {"use_mask", mask}, {"seed", seed}}));
    Collect c;
    learner.train(envs, encoder, Budget{512, 0}, c);
    int invalid = 0;
    for (const auto& e : c.episodes) invalid += e.invalid_actions;
    return std::make_pair(invalid, learner.policy()->params());
  };
  CHECK(run(true, 0).first == 0);
  CHECK(run(false, 0).first > 50);
  CHECK(run(true, 3).second == run(true, 3).second);
  CHECK_THROWS_WITH(PpoLearner(fast_params({{"action_head", std::string("joint")},
                                            {"object_head", std::string("name")}})),
                    Catch::Contains("action_head joint needs object_head index"));
}
