#include "random_learner.h"

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "lithe/host/test/plugin_under_test.h"
#include "lithe/sdk/random.h"
#include "lithe/testing/conformance.h"
#include "lithe/testing/switches.h"

using namespace lithe;
using lithe::plugins::RandomLearner;

namespace {

Params learner_params(bool mask, int64_t seed) {
  Params p;
  p.set("use_mask", mask);
  p.set("seed", seed);
  return Params::with_defaults(RandomLearner::info().params, p);
}

struct Collect : TrainCallbacks {
  std::vector<EpisodeSummary> eps;
  bool on_episode(const EpisodeSummary& e) override {
    eps.push_back(e);
    return true;
  }
};

}  // namespace

TEST_CASE("random learner passes the learner conformance suite", "[learner][random]") {
  testing::LetterCountEncoder encoder;
  testing::SwitchesSource envs;
  testing::LearnerCheck opt;
  opt.scratch_dir = std::filesystem::temp_directory_path().string();
  const auto plugin = lithe::host::test::plugin_under_test();
  auto report = testing::check_learner(
      [&] { return plugin.make_learner("random", learner_params(false, 0)); }, envs, encoder, opt);
  INFO(report.text());
  REQUIRE(report.ok());
}

TEST_CASE("random learner: the mask matters, and runs reproduce from the seed",
          "[learner][random]") {
  testing::LetterCountEncoder encoder;
  testing::SwitchesSource envs;
  auto run = [&](bool mask, int64_t seed) {
    RandomLearner learner(learner_params(mask, seed));
    Collect c;
    learner.train(envs, encoder, Budget{0, 50}, c);
    return c.eps;
  };
  auto unmasked = run(false, 1), masked = run(true, 1), again = run(false, 1),
       other = run(false, 2);
  double invalid_unmasked = 0, invalid_masked = 0, reward_unmasked = 0, reward_masked = 0;
  for (const auto& e : unmasked) invalid_unmasked += e.invalid_actions, reward_unmasked += e.reward;
  for (const auto& e : masked) invalid_masked += e.invalid_actions, reward_masked += e.reward;
  CHECK(invalid_masked == 0);
  CHECK(invalid_unmasked > 100);  // 28 actions over 4 lights, at most 4 executable
  CHECK(reward_masked > reward_unmasked);
  REQUIRE(again.size() == unmasked.size());
  bool same = true, differ = false;
  for (size_t i = 0; i < again.size(); ++i) {
    same = same && again[i].reward == unmasked[i].reward && again[i].length == unmasked[i].length;
    differ = differ || other[i].reward != unmasked[i].reward;
  }
  CHECK(same);
  CHECK(differ);
}

TEST_CASE("random learner: a second train() continues the episode sequence", "[learner][random]") {
  testing::LetterCountEncoder encoder;
  testing::SwitchesSource envs;
  RandomLearner once(learner_params(false, 3)), twice(learner_params(false, 3));
  Collect all, first, second;
  once.train(envs, encoder, Budget{0, 20}, all);
  twice.train(envs, encoder, Budget{0, 10}, first);
  twice.train(envs, encoder, Budget{0, 10}, second);
  REQUIRE(all.eps.size() == 20);
  for (size_t i = 0; i < 10; ++i) {
    CHECK(all.eps[i].reward == first.eps[i].reward);
    CHECK(all.eps[10 + i].reward == second.eps[i].reward);
  }
}

TEST_CASE("random learner: load refuses a file of another kind", "[learner][random]") {
  const auto path = std::filesystem::temp_directory_path() / "lithe_random_bad_policy";
  {
    std::ofstream out(path);
    out << "lithe-ppo-policy 1\n";
  }
  RandomLearner learner(learner_params(false, 0));
  CHECK_THROWS_WITH(learner.load(path.string()), Catch::Contains("not a random-policy file"));
  std::filesystem::remove(path);
}

TEST_CASE("splitmix64 (lithe/sdk/random.h) gives the numbers of the reference implementation",
          "[learner][random]") {
  // Vigna's splitmix64.c (prng.di.unimi.it) from state 0.
  uint64_t state = 0;
  CHECK(splitmix64_next(state) == 0xe220a8397b1dcdafull);
  CHECK(splitmix64_next(state) == 0x6e789e6aa1b965f4ull);
  CHECK(splitmix64_next(state) == 0x06c45d188009454full);
  CHECK(splitmix64_next(state) == 0xf88bb8a8724c81ecull);
  CHECK(state == 4 * kSplitmix64Gamma);
  // The stateless form is the output for the state before its argument (episode seeds).
  CHECK(splitmix64(0) == 0xe220a8397b1dcdafull);
  CHECK(splitmix64(kSplitmix64Gamma) == 0x6e789e6aa1b965f4ull);
}
