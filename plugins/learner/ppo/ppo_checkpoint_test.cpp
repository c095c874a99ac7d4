// ppo checkpoints (bit-identical round trip, clear errors for bad files) and transfer with
// init_from: the paper's rule and every option.
#include <catch2/catch.hpp>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "checkpoint.h"
#include "lithe/sdk/error.h"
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

std::string write_bytes(const std::string& path, const std::string& data) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << data;
  return path;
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
  const std::string bytes = read_bytes(good);
  PpoLearner l(ppo_params());
  const std::string truncated =
      write_bytes(scratch("truncated"), bytes.substr(0, bytes.size() / 2));
  CHECK_THROWS_WITH(l.load(truncated), Catch::Contains(truncated) && Catch::Contains("truncated"));
  std::string flipped = bytes;
  flipped[flipped.size() / 2] ^= 0x10;
  const std::string corrupt = write_bytes(scratch("corrupt"), flipped);
  CHECK_THROWS_WITH(l.load(corrupt), Catch::Contains(corrupt) && Catch::Contains("checksum"));
  const std::string other = write_bytes(scratch("other"), "lithe-random-policy 1\nseed 0\n");
  CHECK_THROWS_WITH(l.load(other),
                    Catch::Contains(other) && Catch::Contains("not a ppo checkpoint"));
  std::string v3 = bytes;
  v3[8] = 3;
  const std::string version = write_bytes(scratch("version"), v3);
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
  CHECK_THROWS_WITH(t.init_from(path, bad),
                    Catch::Contains("unknown parameter 'keep_actor' for ppo init_from") &&
                        Catch::Contains("freeze_trunk_updates"));
  // values are checked against the options' specs: bounds and types, naming the option
  Params decay;
  decay.set("kl_decay", 1.5);
  CHECK_THROWS_WITH(t.init_from(path, decay), Catch::Contains("ppo init_from") &&
                                                  Catch::Contains("'kl_decay'") &&
                                                  Catch::Contains("out of range"));
  Params frozen;
  frozen.set("freeze_trunk_updates", std::string("two"));
  CHECK_THROWS_WITH(t.init_from(path, frozen),
                    Catch::Contains("'freeze_trunk_updates' must be an int"));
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
  CHECK(read_bytes(v1).at(8) == 1);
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

// ---- the file format itself ----------------------------------------------------------------

namespace {

std::string hex(const std::string& bytes) {
  static const char* digits = "0123456789abcdef";
  std::string h;
  for (unsigned char c : bytes) {
    h += digits[c >> 4];
    h += digits[c & 15];
  }
  return h;
}

std::string unhex(const std::string& h) {
  std::string bytes;
  for (size_t i = 0; i + 1 < h.size(); i += 2)
    bytes += static_cast<char>(std::stoi(h.substr(i, 2), nullptr, 16));
  return bytes;
}

// A file of `version` around `payload` with the right length and checksum (checkpoint.h's
// layout), for payloads the writer would never produce.
std::string frame(uint32_t version, const std::string& payload) {
  uint64_t sum = 0xcbf29ce484222325ull;  // FNV-1a-64
  for (unsigned char c : payload) sum = (sum ^ c) * 0x100000001b3ull;
  const uint64_t length = payload.size();
  std::string f = "LITHEPPO";
  f.append(reinterpret_cast<const char*>(&version), sizeof version);
  f.append(reinterpret_cast<const char*>(&length), sizeof length);
  f += payload;
  f.append(reinterpret_cast<const char*>(&sum), sizeof sum);
  return f;
}

constexpr size_t kHeaderBytes = 8 + 4 + 8, kSumBytes = 8;

// The smallest architecture (one unit per layer, one primitive, one object), every kind of
// hyperparameter, distinct numbers in every field; with `transfer`, a transfer in progress with
// a source policy of another object count.
ppo::LearnerState tiny_checkpoint(bool transfer) {
  ppo::LearnerState c;
  ppo::Architecture arch;
  arch.input_dim = 1;
  arch.pi = {1};
  arch.vf = {1};
  arch.n_primitives = 1;
  arch.n_objects = 1;
  c.hyperparameters.set("b", true);
  c.hyperparameters.set("f", 0.5);
  c.hyperparameters.set("fl", std::vector<double>{0.25, -1.0});
  c.hyperparameters.set("i", int64_t{-3});
  c.hyperparameters.set("il", std::vector<int64_t>{64, 64});
  c.hyperparameters.set("s", std::string("tanh"));
  c.hyperparameters.set("sl", std::vector<std::string>{"a", "bc"});
  auto& net = c.policy.emplace(arch);
  for (size_t i = 0; i < net.size(); ++i) {
    net.params()[i] = 0.25f * static_cast<float>(i) - 1.f;
    c.adam.m.push_back(0.5f * static_cast<float>(i));
    c.adam.v.push_back(0.125f * static_cast<float>(i));
  }
  for (size_t t = 0; t < net.tensors().size(); ++t) c.adam.steps.push_back(int64_t(t) + 1);
  c.num_timesteps = 4096;
  c.episodes = 64;
  c.n_updates = 20;
  c.iterations = 2;
  c.rng.seed(42);
  c.encoder_dim = 1;
  c.encoder_fingerprint = 0x0123456789abcdefull;
  if (transfer) {
    c.transferred = true;
    c.transfer.keep_primitive_head = true;
    c.transfer.freeze_trunk_updates = 3;
    c.transfer.critic_warmup_updates = 1;
    c.transfer.kl_to_source = 0.5;
    c.transfer.kl_decay = 0.75;
    c.transfer.learning_rate = 1e-4;
    c.updates_since_transfer = 2;
    ppo::Architecture source_arch = arch;
    source_arch.n_objects = 2;
    auto& source = c.source.emplace(source_arch);
    for (size_t i = 0; i < source.size(); ++i) source.params()[i] = -0.5f * float(i);
  }
  return c;
}

std::string rng_text(const std::mt19937_64& rng) {
  std::ostringstream s;
  s << rng;
  return s.str();
}

void check_same(const ppo::LearnerState& a, const ppo::LearnerState& b) {
  CHECK(a.policy->arch() == b.policy->arch());
  CHECK(a.hyperparameters == b.hyperparameters);
  CHECK(a.policy->params() == b.policy->params());
  CHECK(a.adam.m == b.adam.m);
  CHECK(a.adam.v == b.adam.v);
  CHECK(a.adam.steps == b.adam.steps);
  CHECK(a.num_timesteps == b.num_timesteps);
  CHECK(a.episodes == b.episodes);
  CHECK(a.n_updates == b.n_updates);
  CHECK(a.iterations == b.iterations);
  CHECK(a.rng == b.rng);
  CHECK(a.encoder_dim == b.encoder_dim);
  CHECK(a.encoder_fingerprint == b.encoder_fingerprint);
  CHECK(a.transferred == b.transferred);
  CHECK(a.transfer.keep_primitive_head == b.transfer.keep_primitive_head);
  CHECK(a.transfer.reset_value_head == b.transfer.reset_value_head);
  CHECK(a.transfer.freeze_trunk_updates == b.transfer.freeze_trunk_updates);
  CHECK(a.transfer.critic_warmup_updates == b.transfer.critic_warmup_updates);
  CHECK(a.transfer.kl_to_source == b.transfer.kl_to_source);
  CHECK(a.transfer.kl_decay == b.transfer.kl_decay);
  CHECK(a.transfer.learning_rate == b.transfer.learning_rate);
  CHECK(a.updates_since_transfer == b.updates_since_transfer);
  CHECK(a.source.has_value() == b.source.has_value());
  if (a.source && b.source) {
    CHECK(a.source->arch() == b.source->arch());
    CHECK(a.source->params() == b.source->params());
  }
}

// The bytes of tiny_checkpoint(false) in format 1 and tiny_checkpoint(true) in format 2, as the
// writer of 2026-12-16 (before reading and writing shared one field list) produced them: files
// written then must load, and the same state must give the same bytes.
const char* const kTinyV1 =
    "4c4954484550504f010000001f02000000000000010000000100000000000000010000000100000000000000"
    "0100000000000000000100000001000000000000000000000007000000000000000100000000000000620100"
    "00000101000000000000006603000000000000000000e03f0200000000000000666c06000000020000000000"
    "0000000000000000d03f000000000000f0bf01000000000000006902000000fdffffffffffffff0200000000"
    "000000696c050000000200000000000000400000000000000040000000000000000100000000000000730400"
    "0000040000000000000074616e680200000000000000736c0700000002000000000000000100000000000000"
    "61020000000000000062630a00000000000000000080bf000040bf000000bf000080be000000000000803e00"
    "00003f0000403f0000803f0000a03f0a00000000000000000000000000003f0000803f0000c03f0000004000"
    "002040000040400000604000008040000090400a00000000000000000000000000003e0000803e0000c03e00"
    "00003f0000203f0000403f0000603f0000803f0000903f0a0000000000000001000000000000000200000000"
    "0000000300000000000000040000000000000005000000000000000600000000000000070000000000000008"
    "0000000000000009000000000000000a00000000000000001000000000000040000000000000001400000000"
    "000000020000000000000004000000000000003432203701000000efcdab896745230130a6c7c286227e64";
const char* const kTinyV2 =
    "4c4954484550504f02000000be02000000000000010000000100000000000000010000000100000000000000"
    "0100000000000000000100000001000000000000000000000000070000000000000001000000000000006201"
    "0000000101000000000000006603000000000000000000e03f0200000000000000666c060000000200000000"
    "000000000000000000d03f000000000000f0bf01000000000000006902000000fdffffffffffffff02000000"
    "00000000696c0500000002000000000000004000000000000000400000000000000001000000000000007304"
    "000000040000000000000074616e680200000000000000736c07000000020000000000000001000000000000"
    "0061020000000000000062630a00000000000000000080bf000040bf000000bf000080be000000000000803e"
    "0000003f0000403f0000803f0000a03f0a00000000000000000000000000003f0000803f0000c03f00000040"
    "00002040000040400000604000008040000090400a00000000000000000000000000003e0000803e0000c03e"
    "0000003f0000203f0000403f0000603f0000803f0000903f0a00000000000000010000000000000002000000"
    "0000000003000000000000000400000000000000050000000000000006000000000000000700000000000000"
    "080000000000000009000000000000000a000000000000000010000000000000400000000000000014000000"
    "00000000020000000000000004000000000000003432203701000000efcdab89674523010101000300000000"
    "0000000100000000000000000000000000e03f000000000000e83f2d431cebe2361a3f020000000000000001"
    "0100000001000000000000000100000001000000000000000100000000000000000100000002000000000000"
    "0000000000000c0000000000000000000080000000bf000080bf0000c0bf000000c0000020c0000040c00000"
    "60c0000080c0000090c00000a0c00000b0c0ce5e6a65b87199ff";

// A golden file with its generator state: the goldens hold the text "42 7" there (the writer
// took any text then), the learner's state now a std::mt19937_64, whose standard text is spliced
// in (length and checksum recomputed); every other byte is the golden's.
std::string golden_file(const char* golden_hex, uint32_t version) {
  const std::string golden = unhex(golden_hex);
  std::string payload = golden.substr(kHeaderBytes, golden.size() - kHeaderBytes - kSumBytes);
  const std::string old_field = std::string("\x04\0\0\0\0\0\0\0", 8) + "42 7";
  const size_t at = payload.find(old_field);
  REQUIRE(at != std::string::npos);
  const std::string text = rng_text(tiny_checkpoint(false).rng);
  const uint64_t length = text.size();
  payload.replace(at, old_field.size(),
                  std::string(reinterpret_cast<const char*>(&length), sizeof length) + text);
  return frame(version, payload);
}

void patch_i32(std::string& bytes, size_t at, int32_t value) {
  std::memcpy(&bytes[at], &value, sizeof value);
}

}  // namespace

TEST_CASE("ppo checkpoint: the bytes of formats 1 and 2 are fixed, both load",
          "[ppo][checkpoint]") {
  for (const uint32_t version : {1u, 2u}) {
    INFO("format " << version);
    const ppo::LearnerState c = tiny_checkpoint(version == 2);
    const std::string path = scratch("tiny_v" + std::to_string(version));
    ppo::save_checkpoint(path, c, version);
    const std::string golden = golden_file(version == 1 ? kTinyV1 : kTinyV2, version);
    CHECK(hex(read_bytes(path)) == hex(golden));
    write_bytes(path, golden);
    check_same(ppo::load_checkpoint(path), c);
    fs::remove(path);
  }
}

TEST_CASE("ppo checkpoint: inconsistent contents behind a valid checksum are clear errors",
          "[ppo][checkpoint]") {
  const std::string golden = golden_file(kTinyV1, 1);
  const std::string payload = golden.substr(kHeaderBytes, golden.size() - kHeaderBytes - kSumBytes);
  const std::string path = scratch("inconsistent");
  auto load_error = [&](const std::string& file) {
    write_bytes(path, file);
    try {
      ppo::load_checkpoint(path);
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // A macro, not a lambda: Catch's combined matchers refer to their parts, which must outlive
  // the check.
#define CHECK_CORRUPT(error, what)                                                        \
  CHECK_THAT(error, Catch::Contains(path) && Catch::Contains("corrupt ppo checkpoint") && \
                        Catch::Contains(what))
  CHECK_CORRUPT(load_error(frame(1, payload + "x")), "bytes left after the last field");
  // the last field (the encoder's fingerprint, 8 bytes) cut short
  CHECK_CORRUPT(load_error(frame(1, payload.substr(0, payload.size() - 3))),
                "a field runs past the end");
  // adam_steps announces its tensors but holds one: the tail after it is 4 counters, the
  // generator's state (length + "42 7"), the encoder's dimension and fingerprint
  const size_t tail = 4 * 8 + (8 + rng_text(tiny_checkpoint(false).rng).size()) + 4 + 8;
  const size_t tensors = tiny_checkpoint(false).adam.steps.size();
  const size_t steps_at = payload.size() - tail - (8 + 8 * tensors);
  CHECK_CORRUPT(load_error(frame(1, payload.substr(0, steps_at + 8 + 8))),
                "an array runs past the end");
  // the first hyperparameter's type tag (after the architecture's 49 bytes, the count, the
  // name "b")
  std::string bad_type = payload;
  bad_type[49 + 8 + 8 + 1] = 99;
  CHECK_CORRUPT(load_error(frame(1, bad_type)), "unknown parameter type for 'b'");
  // the file longer or shorter than its header says, the header itself cut short
  CHECK_THAT(
      load_error(golden + "x"),
      Catch::Contains(path) && Catch::Contains("bytes after its checksum") &&
          Catch::Contains("header announces a payload of " + std::to_string(payload.size())));
  CHECK_THAT(load_error(golden.substr(0, golden.size() - 1)),
             Catch::Contains(path) && Catch::Contains("truncated"));
  CHECK_THAT(load_error(golden.substr(0, 10)),
             Catch::Contains(path) && Catch::Contains("truncated ppo checkpoint (header)"));

  // contents the writer takes as given but the reader checks
  auto saved_error = [&](const ppo::LearnerState& c) {
    ppo::save_checkpoint(path, c);
    return load_error(read_bytes(path));
  };
  ppo::LearnerState c = tiny_checkpoint(true);
  c.policy->params().pop_back();
  CHECK_CORRUPT(saved_error(c), "do not match the architecture");
  c = tiny_checkpoint(true);
  c.adam.steps.push_back(1);
  CHECK_CORRUPT(saved_error(c), "do not match the architecture");
  c = tiny_checkpoint(true);
  c.source->params().pop_back();
  CHECK_CORRUPT(saved_error(c), "the source policy's weights");
  // architectures no network has, patched into the payload (the tiny architecture's fields:
  // input_dim at 0, pi's count at 4 and width at 12, vf's at 16 and 24, activation at 29)
  std::string bad = payload;
  patch_i32(bad, 29, 7);
  CHECK_CORRUPT(load_error(frame(1, bad)), "unknown activation");
  bad = payload;
  patch_i32(bad, 12, -4);
  CHECK_CORRUPT(load_error(frame(1, bad)), "a width below 1");
  bad = payload;
  bad[16] = 0;       // vf's count 0
  bad.erase(24, 4);  // and its one width gone
  CHECK_CORRUPT(load_error(frame(1, bad)),
                "bad architecture: net_arch needs at least one hidden layer");
  {
    // the source policy's object head: its architecture's 50 bytes (format 2) end before its
    // weights (a count and the floats) at the end of the payload
    const std::string v2 = golden_file(kTinyV2, 2);
    bad = v2.substr(kHeaderBytes, v2.size() - kHeaderBytes - kSumBytes);
    const size_t weights = 8 + 4 * tiny_checkpoint(true).source->size();
    patch_i32(bad, bad.size() - weights - 50 + 41, -1);
    CHECK_CORRUPT(load_error(frame(2, bad)), "unknown activation or object head");
  }

  // what the writer refuses
  c = tiny_checkpoint(false);
  ppo::Architecture joint = c.policy->arch();
  joint.joint_action = true;
  c.policy.emplace(joint);
  CHECK_THROWS_WITH(ppo::save_checkpoint(path, c, 1), Catch::Contains("version 1 cannot hold"));
  CHECK_THROWS_WITH(
      ppo::save_checkpoint(path, tiny_checkpoint(false), 3),
      Catch::Contains(path) && Catch::Contains("cannot write ppo checkpoint version 3"));
  fs::remove(path);
#undef CHECK_CORRUPT
}

TEST_CASE("ppo checkpoint: an architecture larger than its file is refused before allocating",
          "[ppo][checkpoint]") {
  // Valid length and checksum, but the architecture declares gigabytes of weights: the reader
  // names the file, the tensor and the fields instead of ending in std::bad_alloc.
  const std::string golden = golden_file(kTinyV1, 1);
  const std::string payload = golden.substr(kHeaderBytes, golden.size() - kHeaderBytes - kSumBytes);
  const std::string path = scratch("huge");
  auto load_error = [&](const std::string& bytes) {
    write_bytes(path, frame(1, bytes));
    try {
      ppo::load_checkpoint(path);
    } catch (const InvalidArgument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string wide = payload;
  patch_i32(wide, 12, 46341);  // pi: [46341]
  patch_i32(wide, 24, 46341);  // vf: [46341]
  CHECK_THAT(load_error(wide), Catch::Contains(path) && Catch::Contains("corrupt ppo checkpoint") &&
                                   Catch::Contains("pi [46341]") &&
                                   Catch::Contains("pi.0.weight (46341 x 1)") &&
                                   Catch::Contains("more weights than the file holds"));
  std::string deep = payload;
  patch_i32(deep, 0, 2147483647);  // input_dim 2^31 - 1
  CHECK_THAT(load_error(deep), Catch::Contains(path) && Catch::Contains("input_dim 2147483647") &&
                                   Catch::Contains("pi.0.weight (1 x 2147483647)") &&
                                   Catch::Contains("8589934588 bytes"));
  // the joint head's pairs, whose product does not fit an int32
  std::string pairs = golden_file(kTinyV2, 2);
  pairs = pairs.substr(kHeaderBytes, pairs.size() - kHeaderBytes - kSumBytes);
  patch_i32(pairs, 33, 2000000000);  // n_primitives
  patch_i32(pairs, 37, 2000000000);  // n_objects
  pairs[49] = 1;                     // joint_action
  write_bytes(path, frame(2, pairs));
  CHECK_THROWS_WITH(ppo::load_checkpoint(path),
                    Catch::Contains(path) && Catch::Contains("action_net.weight"));
  fs::remove(path);
}

TEST_CASE("ppo save: a full disk names the file and the OS error", "[ppo][checkpoint]") {
  WordEncoder enc;
  SwitchesOf envs(3);
  PpoLearner l(fast_params());
  Collect c;
  l.train(envs, enc, Budget{64, 0}, c);
  // /dev/full fails every write with ENOSPC, as a full disk does
  CHECK_THROWS_WITH(l.save("/dev/full"),
                    Catch::Contains("/dev/full") && Catch::Contains("No space left on device"));
}
