// ppo checkpoints (bit-identical round trip, clear errors for bad files) and transfer with
// init_from: the paper's rule and every option.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "lithe/testing/switches.h"
#include "ppo_learner.h"
#include "ppo_test_support.h"

using namespace lithe;
using lithe::plugins::PpoLearner;
using namespace lithe::ppo_test;
namespace fs = std::filesystem;

namespace {

std::string scratch(const std::string& name) {
  return (fs::temp_directory_path() / ("lithe_ppo_" + name)).string();
}

class SwitchesOf : public EnvSource {
 public:
  explicit SwitchesOf(int n) : n_(n) {}
  std::unique_ptr<Simulator> make() override { return std::make_unique<testing::Switches>(n_); }

 private:
  int n_;
};

std::vector<float> tensor(const PpoLearner& l, const std::string& name) {
  for (const auto& t : l.policy()->tensors())
    if (t.name == name)
      return {l.policy()->params().begin() + static_cast<long>(t.offset),
              l.policy()->params().begin() + static_cast<long>(t.offset + t.size())};
  FAIL("no tensor " << name);
  return {};
}

// Builds the learner's network for a simulator by acting once.
void build(PpoLearner& l, Simulator& sim, Encoder& enc) {
  const StepResult& r = sim.reset(0, {}, kObsAll);
  l.act(sim.spaces(), r.observation, r.info, enc, true);
}

// A source policy trained on 6 switches, saved.
std::string source_policy(const std::string& name,
                          std::vector<std::pair<std::string, ParamValue>> p = {}) {
  WordEncoder enc;
  SwitchesOf envs(6);
  PpoLearner source(fast_params(std::move(p)));
  Collect c;
  source.train(envs, enc, Budget{256, 0}, c);
  const std::string path = scratch(name);
  source.save(path);
  return path;
}

}  // namespace

TEST_CASE("ppo checkpoint: save then load gives the same actions, values and training",
          "[ppo][checkpoint]") {
  WordEncoder enc;
  testing::SwitchesSource envs;
  PpoLearner a(fast_params());
  Collect c;
  a.train(envs, enc, Budget{256, 0}, c);
  const std::string path = scratch("roundtrip");
  a.save(path);
  PpoLearner b(ppo_params());  // other hyperparameters: the file's win
  b.load(path);
  auto sim = envs.make();
  for (uint64_t seed = 0; seed < 16; ++seed) {
    const StepResult& r = sim->reset(seed, {}, kObsAll);
    CHECK(a.act(sim->spaces(), r.observation, r.info, enc, true) ==
          b.act(sim->spaces(), r.observation, r.info, enc, true));
    CHECK(a.act(sim->spaces(), r.observation, r.info, enc, false) ==
          b.act(sim->spaces(), r.observation, r.info, enc, false));
    CHECK(a.value(sim->spaces(), r.observation, enc) == b.value(sim->spaces(), r.observation, enc));
  }
  Collect ca, cb;
  a.train(envs, enc, Budget{256, 0}, ca);
  b.train(envs, enc, Budget{256, 0}, cb);
  CHECK(a.policy()->params() == b.policy()->params());  // Adam state and counters came along
  CHECK(ca.rewards() == cb.rewards());
  fs::remove(path);
}

TEST_CASE("ppo checkpoint: bad files are clear errors naming the file", "[ppo][checkpoint]") {
  const std::string good = source_policy("good");
  std::ifstream in(good, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto write = [](const std::string& path, const std::string& data) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << data;
    return path;
  };
  PpoLearner l(ppo_params());
  const std::string truncated = write(scratch("truncated"), bytes.substr(0, bytes.size() / 2));
  CHECK_THROWS_WITH(l.load(truncated), Catch::Contains(truncated) && Catch::Contains("truncated"));
  std::string flipped = bytes;
  flipped[flipped.size() / 2] ^= 0x10;
  const std::string corrupt = write(scratch("corrupt"), flipped);
  CHECK_THROWS_WITH(l.load(corrupt), Catch::Contains(corrupt) && Catch::Contains("checksum"));
  const std::string other = write(scratch("other"), "lithe-random-policy 1\nseed 0\n");
  CHECK_THROWS_WITH(l.load(other),
                    Catch::Contains(other) && Catch::Contains("not a ppo checkpoint"));
  std::string v3 = bytes;
  v3[8] = 3;
  const std::string version = write(scratch("version"), v3);
  CHECK_THROWS_WITH(l.load(version), Catch::Contains(version) &&
                                         Catch::Contains("format version 3") &&
                                         Catch::Contains("reads versions 1 to 2"));
  CHECK_THROWS_WITH(l.load(scratch("missing")), Catch::Contains("cannot read"));
  // another encoder dimension: refused when the policy meets the encoder
  l.load(good);
  WordEncoder wider(128);
  SwitchesOf envs(6);
  Collect c;
  CHECK_THROWS_WITH(l.train(envs, wider, Budget{64, 0}, c), Catch::Contains("another encoder"));
  for (const auto& p : {good, truncated, corrupt, other, version}) fs::remove(p);
}

TEST_CASE("ppo init_from: the paper's rule by default", "[ppo][transfer]") {
  const std::string path = source_policy("paper");
  PpoLearner source(ppo_params());
  source.load(path);
  WordEncoder enc;
  testing::Switches target_sim(4);  // other action space: 7 x 4 instead of 7 x 6
  PpoLearner target(fast_params()), fresh(fast_params());
  target.init_from(path, {});
  build(target, target_sim, enc);
  build(fresh, target_sim, enc);
  for (const auto& t : target.policy()->tensors()) {
    INFO(t.name);
    const bool output = t.role == ppo::Role::PrimitiveHead || t.role == ppo::Role::ObjectHead;
    if (output)
      CHECK(tensor(target, t.name) == tensor(fresh, t.name));  // freshly initialised
    else
      CHECK(tensor(target, t.name) == tensor(source, t.name));  // copied
  }
  Collect c;
  SwitchesOf envs(4);
  target.train(envs, enc, Budget{128, 0}, c);  // trains on the new action space
  CHECK(c.updates.size() == 1);
  fs::remove(path);
}

TEST_CASE("ppo init_from: keep_primitive_head, reset_value_head, learning_rate",
          "[ppo][transfer]") {
  const std::string path = source_policy("options");
  PpoLearner source(ppo_params());
  source.load(path);
  WordEncoder enc;
  testing::Switches sim(4);
  PpoLearner fresh(fast_params());
  build(fresh, sim, enc);
  PpoLearner t(fast_params());
  Params o;
  o.set("keep_primitive_head", true);
  o.set("reset_value_head", true);
  o.set("learning_rate", 1e-5);
  t.init_from(path, o);
  build(t, sim, enc);
  CHECK(tensor(t, "primitive_net.weight") == tensor(source, "primitive_net.weight"));
  CHECK(tensor(t, "value_net.weight") == tensor(fresh, "value_net.weight"));
  CHECK(tensor(t, "value_net.weight") != tensor(source, "value_net.weight"));
  Collect c;
  SwitchesOf envs(4);
  t.train(envs, enc, Budget{128, 0}, c);
  CHECK(c.updates.at(0).at("train/learning_rate") == 1e-5);
  Params bad;
  bad.set("keep_actor", true);
  CHECK_THROWS_WITH(t.init_from(path, bad), Catch::Contains("unknown option 'keep_actor'") &&
                                                Catch::Contains("freeze_trunk_updates"));
  fs::remove(path);
}

TEST_CASE("ppo init_from: freeze_trunk_updates and critic_warmup_updates", "[ppo][transfer]") {
  const std::string path = source_policy("phases");
  PpoLearner source(ppo_params());
  source.load(path);
  WordEncoder enc;
  SwitchesOf envs(4);
  {
    PpoLearner t(fast_params());
    Params o;
    o.set("freeze_trunk_updates", int64_t{2});
    t.init_from(path, o);
    Collect c;
    t.train(envs, enc, Budget{256, 0}, c);  // two updates of 128 steps
    CHECK(tensor(t, "pi.0.weight") == tensor(source, "pi.0.weight"));
    CHECK(tensor(t, "vf.1.weight") == tensor(source, "vf.1.weight"));
    CHECK(tensor(t, "value_net.weight") != tensor(source, "value_net.weight"));
    t.train(envs, enc, Budget{128, 0}, c);  // the third update moves the trunk
    CHECK(tensor(t, "pi.0.weight") != tensor(source, "pi.0.weight"));
  }
  {
    PpoLearner t(fast_params());
    Params o;
    o.set("critic_warmup_updates", int64_t{2});
    t.init_from(path, o);
    testing::Switches sim(4);
    build(t, sim, enc);
    const auto head = tensor(t, "primitive_net.weight"), objects = tensor(t, "object_net.weight");
    Collect c;
    t.train(envs, enc, Budget{256, 0}, c);
    CHECK(tensor(t, "pi.0.weight") == tensor(source, "pi.0.weight"));
    CHECK(tensor(t, "primitive_net.weight") == head);
    CHECK(tensor(t, "object_net.weight") == objects);
    CHECK(tensor(t, "vf.0.weight") != tensor(source, "vf.0.weight"));
    t.train(envs, enc, Budget{128, 0}, c);
    CHECK(tensor(t, "primitive_net.weight") != head);
  }
  fs::remove(path);
}

TEST_CASE("ppo init_from: kl_to_source holds the primitive head near the source's",
          "[ppo][transfer]") {
  const std::string path = source_policy("kl");
  WordEncoder enc;
  SwitchesOf envs(4);
  auto run = [&](double beta) {
    PpoLearner t(fast_params({{"learning_rate", 3e-3}}));
    Params o;
    o.set("kl_to_source", beta);
    o.set("kl_decay", 0.5);
    o.set("keep_primitive_head", true);
    t.init_from(path, o);
    Collect c;
    t.train(envs, enc, Budget{512, 0}, c);
    return c.updates;
  };
  const auto strong = run(50.0), weak = run(1e-6);
  REQUIRE(strong.size() == 4);
  CHECK(strong[1].at("train/kl_coef") == Approx(25.0));  // decays by kl_decay per update
  CHECK(strong[0].at("train/kl_to_source") < weak[0].at("train/kl_to_source"));
  fs::remove(path);
}

TEST_CASE("ppo init_from: object_head name transfers the whole actor across object counts",
          "[ppo][transfer]") {
  const std::string path = source_policy("names", {{"object_head", std::string("name")}});
  PpoLearner source(ppo_params());
  source.load(path);
  WordEncoder enc;
  testing::Switches sim(3);
  PpoLearner t(fast_params({{"object_head", std::string("name")}}));
  t.init_from(path, {});
  build(t, sim, enc);
  for (const auto& x : t.policy()->tensors()) {
    INFO(x.name);
    if (x.role == ppo::Role::PrimitiveHead) continue;  // the paper's rule still resets it
    CHECK(tensor(t, x.name) == tensor(source, x.name));
  }
  CHECK(t.policy()->name_vectors().cols() == 3);
  PpoLearner index(fast_params());
  CHECK_THROWS_WITH((index.init_from(path, {}), build(index, sim, enc)),
                    Catch::Contains(path) && Catch::Contains("object_head"));
  fs::remove(path);
}

TEST_CASE("ppo checkpoint: version 1 files still load", "[ppo][checkpoint]") {
  WordEncoder enc;
  testing::SwitchesSource envs;
  PpoLearner a(fast_params());
  Collect c;
  a.train(envs, enc, Budget{256, 0}, c);
  const std::string v2 = scratch("v2"), v1 = scratch("v1");
  a.save(v2);
  ppo::save_checkpoint(v1, ppo::load_checkpoint(v2), 1);  // the old layout of the same state
  std::ifstream in(v1, std::ios::binary);
  std::string head(12, '\0');
  in.read(head.data(), 12);
  CHECK(head[8] == 1);
  PpoLearner b(ppo_params()), d(ppo_params());
  b.load(v1);
  d.load(v2);
  Collect cb, cd;
  b.train(envs, enc, Budget{256, 0}, cb);
  d.train(envs, enc, Budget{256, 0}, cd);
  CHECK(b.policy()->params() == d.policy()->params());
  CHECK(cb.rewards() == cd.rewards());
  fs::remove(v1);
  fs::remove(v2);
}

TEST_CASE("ppo checkpoint: a transfer's phases and kl_to_source's source survive save and load",
          "[ppo][checkpoint][transfer]") {
  const std::string path = source_policy("klsave");
  WordEncoder enc;
  SwitchesOf envs(4);
  PpoLearner t(fast_params());
  Params o;
  o.set("kl_to_source", 5.0);
  o.set("kl_decay", 0.5);
  o.set("keep_primitive_head", true);
  o.set("freeze_trunk_updates", int64_t{3});
  o.set("learning_rate", 2e-3);
  t.init_from(path, o);
  Collect c;
  t.train(envs, enc, Budget{256, 0}, c);  // two updates of 128 steps
  REQUIRE(c.updates.size() == 2);
  const std::string saved = scratch("klsave_mid");
  t.save(saved);
  PpoLearner u(ppo_params());
  u.load(saved);
  Collect ct, cu;
  t.train(envs, enc, Budget{512, 0}, ct);
  u.train(envs, enc, Budget{512, 0}, cu);
  REQUIRE(cu.updates.size() == 4);
  // the decay continues from the third update; the trunk is still frozen in it, then learns
  CHECK(cu.updates[0].at("train/kl_coef") == Approx(5.0 * 0.25));
  CHECK(cu.updates[0].at("train/learning_rate") == Approx(2e-3));
  CHECK(cu.updates[0].at("train/kl_to_source") == ct.updates[0].at("train/kl_to_source"));
  CHECK(u.policy()->params() == t.policy()->params());
  CHECK(cu.rewards() == ct.rewards());
  // the old layout cannot hold it
  CHECK_THROWS_WITH(ppo::save_checkpoint(scratch("klsave_v1"), ppo::load_checkpoint(saved), 1),
                    Catch::Contains("version 1 cannot hold"));
  fs::remove(path);
  fs::remove(saved);
}

TEST_CASE("ppo checkpoint and init_from with action_head joint", "[ppo][checkpoint][transfer]") {
  const std::string path = source_policy("joint", {{"action_head", std::string("joint")}});
  WordEncoder enc;
  PpoLearner a(ppo_params());
  a.load(path);
  CHECK(a.policy()->arch().joint_action);
  PpoLearner b(ppo_params());
  b.load(path);
  SwitchesOf six(6);
  auto s6 = six.make();
  for (uint64_t seed = 0; seed < 8; ++seed) {
    const StepResult& r = s6->reset(seed, {}, kObsAll);
    CHECK(a.act(s6->spaces(), r.observation, r.info, enc, false) ==
          b.act(s6->spaces(), r.observation, r.info, enc, false));
  }
  // transfer to 4 switches: the trunk is copied, the joint head (the actor's output) is new
  PpoLearner t(fast_params({{"action_head", std::string("joint")}}));
  t.init_from(path, {});
  testing::Switches four(4);
  build(t, four, enc);
  CHECK(tensor(t, "pi.1.weight") == tensor(a, "pi.1.weight"));
  CHECK(tensor(t, "action_net.weight").size() == tensor(a, "action_net.weight").size() / 6 * 4);
  Params keep;
  keep.set("keep_primitive_head", true);
  PpoLearner k(fast_params({{"action_head", std::string("joint")}}));
  CHECK_THROWS_WITH(k.init_from(path, keep), Catch::Contains("need action_head factored"));
  PpoLearner factored(fast_params());
  CHECK_THROWS_WITH((factored.init_from(path, {}), build(factored, four, enc)),
                    Catch::Contains(path) && Catch::Contains("action_head"));
  fs::remove(path);
}
