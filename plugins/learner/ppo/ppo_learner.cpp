#include "ppo_learner.h"

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cstring>

#include "adam.h"
#include "checkpoint.h"
#include "lithe/sdk/cpu_clock.h"
#include "lithe/sdk/random.h"
#include "loss.h"
#include "rollout.h"
#include "transfer.h"
#include "update.h"

namespace lithe::plugins {

using ppo::ActorCritic;
using ppo::Batch;

namespace {

// "top_cabinet_47" -> "top cabinet": the category words of an object's name.
std::string category_words(const std::string& name) {
  std::string s = name;
  const auto us = s.find_last_of('_');
  if (us != std::string::npos && us + 1 < s.size() &&
      std::all_of(s.begin() + static_cast<long>(us) + 1, s.end(),
                  [](char c) { return c >= '0' && c <= '9'; }))
    s.resize(us);
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
}

// Identifies an encoder configuration: a hash of its vector for a fixed text.
uint64_t fingerprint(Encoder& encoder) {
  const auto v = encoder.encode_one("the robot opens the cabinet and places the plate inside it");
  uint64_t h = 0xcbf29ce484222325ull ^ v.size();
  for (float f : v) {
    uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    h = (h ^ bits) * 0x100000001b3ull;
  }
  return h;
}

// Wall and this thread's CPU time since construction, added to two totals.
class Stopwatch {
 public:
  void add_to(double& wall, double& cpu) const {
    wall += seconds_since(wall_);
    cpu += thread_cpu_seconds() - cpu_;
  }
  static double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  }

 private:
  std::chrono::steady_clock::time_point wall_ = std::chrono::steady_clock::now();
  double cpu_ = thread_cpu_seconds();
};

}  // namespace

PluginInfo PpoLearner::info() {
  PluginInfo desc{
      /*short_name=*/"ppo",
      /*long_name=*/"Proximal Policy Optimization (Stable-Baselines3 semantics)",
      /*version=*/"1.1.0",
      /*description=*/
      "SB3's PPO with its names and defaults: actor-critic MLPs on the encoded state and goal "
      "texts, (primitive, object) categorical heads, checkpoints and the paper's transfer rule.",
      /*params=*/ppo::Config::table().specs()};
  desc.init_from_options = TransferOptions::specs();
  return desc;
}

PpoLearner::PpoLearner(const Params& params) : cfg_(params) {
  state_.hyperparameters = params;
  state_.rng.seed(splitmix64(cfg_.seed ^ 0x9e0));
}

// ---- training: CleanRL's loop -----------------------------------------------------------------

void PpoLearner::train(EnvSource& envs, Encoder& encoder, const Budget& budget,
                       TrainCallbacks& callbacks) {
  ppo::RolloutCollector collector(cfg_, envs, encoder, state_, callbacks, budget);
  ensure_policy(collector.spaces(), encoder);
  collector.start(cfg_.sparse_input(encoder.has_sparse()));
  const auto start = std::chrono::steady_clock::now();
  ppo::RolloutBuffer rollout;
  while (collector.budget_left()) {
    // 1. the rollout: n_steps of every environment with the current policy
    const Stopwatch rollout_time;
    const bool complete = collector.collect(*state_.policy, rollout);
    rollout_time.add_to(timings_.rollout_seconds, timings_.rollout_cpu_seconds);
    if (!complete) break;  // SB3 does not train on a rollout a callback cut short
    ++state_.iterations;
    // 2. advantages and returns by GAE
    collector.finish(*state_.policy, rollout);
    const double progress = collector.progress_remaining();
    const double elapsed = Stopwatch::seconds_since(start);
    std::vector<Metric> metrics = collector.episode_metrics();
    metrics.push_back({"time/fps", static_cast<double>(collector.steps()) / elapsed});
    metrics.push_back({"time/iterations", static_cast<double>(state_.iterations)});
    metrics.push_back({"time/time_elapsed", elapsed});
    metrics.push_back({"time/total_timesteps", static_cast<double>(state_.num_timesteps)});
    // 3. the update: epochs of minibatch gradient steps
    const Stopwatch update_time;
    ppo::update(cfg_, ppo::plan_update(cfg_, state_, progress), rollout, state_, grad_,
                timings_.update_flops, metrics);
    ++state_.updates_since_transfer;
    update_time.add_to(timings_.update_seconds, timings_.update_cpu_seconds);
    // lithe's additions: where the time went, for `lithe bench learner`
    metrics.push_back({"time/rollout_seconds", timings_.rollout_seconds});
    metrics.push_back({"time/update_seconds", timings_.update_seconds});
    metrics.push_back({"time/rollout_cpu_seconds", timings_.rollout_cpu_seconds});
    metrics.push_back({"time/update_cpu_seconds", timings_.update_cpu_seconds});
    metrics.push_back({"time/update_gflop", timings_.update_flops * 1e-9});
    callbacks.on_update(metrics);
  }
}

// ---- the network ------------------------------------------------------------------------------

void PpoLearner::ensure_policy(const Spaces& spaces, Encoder& encoder) {
  // Runs are parallel, not the math. Once per process: runs on several threads would otherwise
  // write Eigen's global setting at the same time (a data race, even with the same value).
  static const bool single_threaded_math = [] {
    Eigen::setNbThreads(1);
    return true;
  }();
  (void)single_threaded_math;
  if (cfg_.input == ppo::Input::Sparse && !encoder.has_sparse())
    throw InvalidArgument(
        "ppo: input sparse, but the encoder has no sparse form (use auto or dense)");
  const uint64_t fp = fingerprint(encoder);
  if (!state_.policy) {
    create_policy(spaces, encoder, fp);
  } else {
    const ppo::Architecture& a = state_.policy->arch();
    if (a.n_primitives != spaces.n_primitives || a.n_objects != spaces.n_objects)
      throw InvalidArgument("ppo: the policy was made for " + std::to_string(a.n_primitives) +
                            " primitives x " + std::to_string(a.n_objects) +
                            " objects, this simulator has " + std::to_string(spaces.n_primitives) +
                            " x " + std::to_string(spaces.n_objects) +
                            " (use init_from to transfer)");
    if (fp != state_.encoder_fingerprint ||
        static_cast<int32_t>(encoder.dim()) * (cfg_.sum_texts() ? 1 : 2) != a.input_dim)
      throw InvalidArgument("ppo: the policy was trained with another encoder (input dimension " +
                            std::to_string(a.input_dim) + ")");
  }
  set_names(spaces, encoder);
}

void PpoLearner::create_policy(const Spaces& spaces, Encoder& encoder, uint64_t fp) {
  ppo::Architecture a;
  const auto dim = static_cast<int32_t>(encoder.dim());
  a.input_dim = cfg_.sum_texts() ? dim : 2 * dim;
  a.pi = cfg_.pi();
  a.vf = cfg_.vf();
  a.share_features = cfg_.share_features;
  a.activation = cfg_.activation;
  a.n_primitives = spaces.n_primitives;
  a.n_objects = spaces.n_objects;
  a.object_head = cfg_.object_head;
  a.name_dim = cfg_.object_head == ppo::ObjectHead::Name ? dim : 0;
  a.joint_action = cfg_.joint_action;
  ActorCritic<float>& net = state_.policy.emplace(a);
  std::mt19937_64 init(splitmix64(cfg_.seed ^ 0x1417));
  net.initialise(init);
  state_.adam = ppo::fresh_adam(net);
  state_.encoder_fingerprint = fp;
  state_.encoder_dim = static_cast<uint32_t>(dim);
  if (pending_source_) {
    ppo::apply_transfer(*pending_source_, pending_path_, pending_options_, state_);
    pending_source_.reset();
  }
}

void PpoLearner::set_names(const Spaces& spaces, Encoder& encoder) {
  if (state_.policy->arch().object_head != ppo::ObjectHead::Name ||
      names_for_ == spaces.object_names)
    return;
  std::vector<std::string> words;
  for (const auto& n : spaces.object_names) words.push_back(category_words(n));
  std::vector<std::string_view> views(words.begin(), words.end());
  ppo::Mat<float> names(static_cast<Eigen::Index>(encoder.dim()),
                        static_cast<Eigen::Index>(words.size()));
  encoder.encode(views.data(), views.size(), names.data());
  state_.policy->set_name_vectors(std::move(names));
  names_for_ = spaces.object_names;
}

// ---- acting -----------------------------------------------------------------------------------

Batch<float> PpoLearner::single(const Observation& observation, Encoder& encoder) {
  ppo::EnvSlot slot;
  slot.sparse = cfg_.sparse_input(encoder.has_sparse());
  ppo::encode_observation(observation, encoder, cfg_.sum_texts(), slot);
  Batch<float> x;
  x.sparse = slot.sparse;
  if (x.sparse)
    x.clear_sparse();
  else
    x.dense.resize(state_.policy->arch().input_dim, 1);
  ppo::append_column(slot, x, 0);
  return x;
}

Action PpoLearner::act(const Spaces& spaces, const Observation& observation, const Info& info,
                       Encoder& encoder, bool deterministic) {
  ensure_policy(spaces, encoder);
  ppo::Forward<float> f;
  state_.policy->forward(single(observation, encoder), f);
  const int32_t np = spaces.n_primitives, no = spaces.n_objects;
  const bool masked =
      cfg_.use_mask && info.action_mask.size() == static_cast<size_t>(np) * static_cast<size_t>(no);
  auto choose = [&](const float* logp, int32_t n) {
    return deterministic ? ppo::argmax(logp, n) : ppo::sample(logp, n, state_.rng);
  };
  if (cfg_.joint_action) {
    ppo::Buffer<float> la(static_cast<size_t>(np) * static_cast<size_t>(no));
    ppo::log_softmax<float>(f.primitive_logits.col(0), masked ? info.action_mask.data() : nullptr,
                            la.data());
    const int32_t a = choose(la.data(), np * no);
    return {a / no, a % no};
  }
  std::vector<uint8_t> pm(static_cast<size_t>(np));
  if (masked) ppo::primitive_mask(info.action_mask, np, no, pm.data());
  ppo::Buffer<float> lp(static_cast<size_t>(np)), lo(static_cast<size_t>(no));
  ppo::log_softmax<float>(f.primitive_logits.col(0), masked ? pm.data() : nullptr, lp.data());
  const int32_t ap = choose(lp.data(), np);
  ppo::log_softmax<float>(f.object_logits.col(0),
                          masked ? &info.action_mask[static_cast<size_t>(ap * no)] : nullptr,
                          lo.data());
  return {ap, choose(lo.data(), no)};
}

double PpoLearner::value(const Spaces& spaces, const Observation& observation, Encoder& encoder) {
  ensure_policy(spaces, encoder);
  ppo::Forward<float> f;
  state_.policy->forward(single(observation, encoder), f);
  return f.value(0);
}

// ---- saving, loading, transfer ----------------------------------------------------------------

void PpoLearner::save(const std::string& path) {
  if (!state_.policy) throw StateError("ppo: nothing to save before the first train, act or load");
  ppo::save_checkpoint(path, state_);
}

void PpoLearner::load(const std::string& path) {
  ppo::LearnerState s = ppo::load_checkpoint(path);
  try {
    s.hyperparameters = Params::with_defaults(info().params, s.hyperparameters);
    cfg_ = ppo::Config(s.hyperparameters);
  } catch (const std::exception& e) {
    throw InvalidArgument(path + ": ppo checkpoint with unusable hyperparameters: " + e.what());
  }
  if (!s.transferred) s.transfer = TransferOptions{};
  if (s.source) ppo::ready_source(*s.source);
  state_ = std::move(s);
  grad_.assign(state_.policy->size(), 0.f);
  names_for_.clear();
  pending_source_.reset();  // the file's transfer state (if any) replaces a pending init_from
}

void PpoLearner::init_from(const std::string& path, const Params& options) {
  pending_options_ = ppo::transfer_options(options, cfg_);
  pending_source_ = ppo::load_checkpoint(path);
  pending_path_ = path;
  state_.policy.reset();  // built on the target's spaces at the next train or act
  names_for_.clear();
}

}  // namespace lithe::plugins

LITHE_LEARNER_PLUGIN(lithe::plugins::PpoLearner)
