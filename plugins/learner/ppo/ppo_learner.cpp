#include "ppo_learner.h"

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <deque>
#include <numeric>
#include <sstream>

#include "lithe/sdk/cpu_clock.h"
#include "lithe/sdk/random.h"

namespace lithe::plugins {

using ppo::ActorCritic;
using ppo::Architecture;
using ppo::Batch;
using ppo::Mat;
using ppo::Role;

namespace {

double uniform01(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Samples from log-probabilities (masked entries are -inf).
int32_t sample(const float* logp, int32_t n, std::mt19937_64& rng) {
  const double u = uniform01(rng);
  double c = 0;
  int32_t last = 0;
  for (int32_t j = 0; j < n; ++j) {
    if (std::isinf(logp[j])) continue;
    c += std::exp(static_cast<double>(logp[j]));
    last = j;
    if (u < c) return j;
  }
  return last;  // rounding left u above the total
}

int32_t argmax(const float* logp, int32_t n) {
  int32_t best = 0;
  for (int32_t j = 1; j < n; ++j)
    if (logp[j] > logp[best]) best = j;
  return best;
}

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

std::string join(const std::vector<int32_t>& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
  return s + "]";
}

}  // namespace

// ---- parameters -----------------------------------------------------------------------------

struct PpoLearner::Config {
  double learning_rate, clip_range, clip_range_vf, ent_coef, vf_coef, max_grad_norm, target_kl,
      gamma, gae_lambda;
  bool lr_linear, clip_linear, normalize_advantage, use_mask, sum_texts, joint_action;
  int64_t n_steps, batch_size, n_epochs, n_envs, stats_window_size;
  std::string input;  // auto | dense | sparse
  std::vector<int32_t> pi, vf;
  bool share_features;
  ppo::Activation activation;
  ppo::ObjectHead object_head;
  uint64_t seed;

  explicit Config(const Params& p) {
    learning_rate = p.get_float("learning_rate");
    lr_linear = p.get_string("lr_schedule") == "linear";
    clip_range = p.get_float("clip_range");
    clip_linear = p.get_string("clip_range_schedule") == "linear";
    clip_range_vf = p.get_float("clip_range_vf");
    ent_coef = p.get_float("ent_coef");
    vf_coef = p.get_float("vf_coef");
    max_grad_norm = p.get_float("max_grad_norm");
    target_kl = p.get_float("target_kl");
    gamma = p.get_float("gamma");
    gae_lambda = p.get_float("gae_lambda");
    normalize_advantage = p.get_bool("normalize_advantage");
    use_mask = p.get_bool("use_mask");
    sum_texts = p.get_string("observation") == "sum";
    n_steps = p.get_int("n_steps");
    batch_size = p.get_int("batch_size");
    n_epochs = p.get_int("n_epochs");
    n_envs = p.get_int("n_envs");
    stats_window_size = p.get_int("stats_window_size");
    input = p.get_string("input");
    auto widths = [](const std::vector<int64_t>& v) {
      return std::vector<int32_t>(v.begin(), v.end());
    };
    const auto& both = p.get_int_list("net_arch");
    pi = widths(both.empty() ? p.get_int_list("net_arch_pi") : both);
    vf = widths(both.empty() ? p.get_int_list("net_arch_vf") : both);
    share_features = p.get_bool("share_features");
    if (share_features && both.empty() &&
        p.get_int_list("net_arch_vf") != p.get_int_list("net_arch_pi"))
      throw InvalidArgument(
          "ppo: share_features true needs net_arch_vf equal to net_arch_pi (or "
          "set net_arch)");
    if (pi.empty() || vf.empty())
      throw InvalidArgument("ppo: net_arch_pi and net_arch_vf need at least one hidden layer");
    activation =
        p.get_string("activation") == "relu" ? ppo::Activation::Relu : ppo::Activation::Tanh;
    object_head =
        p.get_string("object_head") == "name" ? ppo::ObjectHead::Name : ppo::ObjectHead::Index;
    joint_action = p.get_string("action_head") == "joint";
    if (joint_action && object_head == ppo::ObjectHead::Name)
      throw InvalidArgument(
          "ppo: action_head joint needs object_head index (a joint head has one logit per "
          "(primitive, object) pair, so it cannot score objects by name)");
    seed = static_cast<uint64_t>(p.get_int("seed"));
  }
};

PluginInfo PpoLearner::info() {
  return {
      /*short_name=*/"ppo",
      /*long_name=*/"Proximal Policy Optimization (Stable-Baselines3 semantics)",
      /*version=*/"1.1.0",
      /*description=*/
      "SB3's PPO with its names and defaults: actor-critic MLPs on the encoded state and goal "
      "texts, (primitive, object) categorical heads, checkpoints and the paper's transfer rule.",
      /*params=*/
      {param_float("learning_rate", 3e-4, "Adam step size (initial value when linear)", 0, 1),
       param_string("lr_schedule", "constant",
                    "constant, or linear: decays to 0 over the budget as SB3's linear schedule",
                    {"constant", "linear"}),
       param_int("n_steps", 2048, "steps per environment per rollout", 1),
       param_int("batch_size", 64, "minibatch size", 1),
       param_int("n_epochs", 10, "passes over each rollout", 1),
       param_float("gamma", 0.99, "discount factor", 0, 1),
       param_float("gae_lambda", 0.95, "GAE lambda", 0, 1),
       param_float("clip_range", 0.2, "PPO clipping of the probability ratio", 0),
       param_string("clip_range_schedule", "constant", "constant, or linear as learning_rate",
                    {"constant", "linear"}),
       param_float("clip_range_vf", 0.0,
                   "clipping of the value around its old value (0 = none, "
                   "SB3's null)",
                   0),
       param_bool("normalize_advantage", true, "normalise advantages per minibatch"),
       param_float("ent_coef", 0.0, "entropy bonus weight", 0),
       param_float("vf_coef", 0.5, "value loss weight", 0),
       param_float("max_grad_norm", 0.5, "global gradient norm clip", 0),
       param_float("target_kl", 0.0,
                   "stop an update's epochs when approx_kl exceeds 1.5 x this "
                   "(0 = never, SB3's null)",
                   0),
       param_int("n_envs", 1, "environments stepped in lock-step", 1, 256),
       param_int("stats_window_size", 100, "episodes in rollout/ep_rew_mean", 1),
       param_int_list("net_arch", {}, "hidden widths of both pi and vf (overrides the two below)",
                      1),
       param_int_list("net_arch_pi", {64, 64}, "hidden widths of the actor", 1),
       param_int_list("net_arch_vf", {64, 64}, "hidden widths of the critic", 1),
       param_string("activation", "tanh", "hidden activation", {"tanh", "relu"}),
       param_bool("share_features", false, "actor and critic share their hidden layers"),
       param_string("input", "auto", "first layer input: sparse when the encoder offers it (auto)",
                    {"auto", "dense", "sparse"}),
       param_string("observation", "concat",
                    "network input: the state and goal vectors concatenated, or summed",
                    {"concat", "sum"}),
       param_string("object_head", "index",
                    "index: one logit per object slot (the paper); name: scores from the "
                    "encoder's vectors of the objects' names, so the whole actor transfers",
                    {"index", "name"}),
       param_string("action_head", "factored",
                    "factored: a primitive head and an object head (SB3's MultiDiscrete, the "
                    "paper); joint: one categorical over every (primitive, object) pair (SB3's "
                    "Discrete(P x O), as the proxy benchmark's SB3 run)",
                    {"factored", "joint"}),
       param_bool("use_mask", false, "mask non-executable actions (false as in the paper)"),
       param_int("seed", 0, "seed of initialisation, sampling, minibatches and episode seeds", 0)}};
}

}  // namespace lithe::plugins

namespace lithe {

std::vector<ParamSpec> ppo::TransferOptions::specs() {
  return {
      param_bool("keep_primitive_head", false, "copy the primitive head too"),
      param_bool("reset_value_head", false, "initialise the value head afresh"),
      param_int("freeze_trunk_updates", 0, "copied hidden layers fixed for the first K updates", 0),
      param_int("critic_warmup_updates", 0, "only the critic learns for the first K updates", 0),
      param_float("kl_to_source", 0.0, "weight of KL(source || policy) on the primitive head", 0),
      param_float("kl_decay", 1.0, "factor applied to kl_to_source after each update", 0, 1),
      param_float("learning_rate", 0.0, "learning rate while fine-tuning (0 = the learner's)", 0,
                  1)};
}

}  // namespace lithe

namespace lithe::plugins {

PpoLearner::PpoLearner(const Params& params)
    : params_(params),
      cfg_(std::make_shared<Config>(params)),
      rng_(splitmix64(cfg_->seed ^ 0x9e0)) {}

// ---- the network ----------------------------------------------------------------------------

Architecture PpoLearner::architecture_for(const Spaces& spaces, Encoder& encoder) const {
  Architecture a;
  const auto dim = static_cast<int32_t>(encoder.dim());
  a.input_dim = cfg_->sum_texts ? dim : 2 * dim;
  a.pi = cfg_->pi;
  a.vf = cfg_->vf;
  a.share_features = cfg_->share_features;
  a.activation = cfg_->activation;
  a.n_primitives = spaces.n_primitives;
  a.n_objects = spaces.n_objects;
  a.object_head = cfg_->object_head;
  a.name_dim = cfg_->object_head == ppo::ObjectHead::Name ? dim : 0;
  a.joint_action = cfg_->joint_action;
  return a;
}

void PpoLearner::ensure_policy(const Spaces& spaces, Encoder& encoder) {
  // Runs are parallel, not the math. Once per process: runs on several threads would otherwise
  // write Eigen's global setting at the same time (a data race, even with the same value).
  static const bool single_threaded_math = [] {
    Eigen::setNbThreads(1);
    return true;
  }();
  (void)single_threaded_math;
  if (cfg_->input == "sparse" && !encoder.has_sparse())
    throw InvalidArgument(
        "ppo: input sparse, but the encoder has no sparse form (use auto or "
        "dense)");
  const uint64_t fp = fingerprint(encoder);
  if (!policy_) {
    const Architecture a = architecture_for(spaces, encoder);
    policy_.emplace(a);
    std::mt19937_64 init(splitmix64(cfg_->seed ^ 0x1417));
    policy_->initialise(init);
    adam_m_.assign(policy_->size(), 0.f);
    adam_v_.assign(policy_->size(), 0.f);
    adam_steps_.assign(policy_->tensors().size(), 0);
    encoder_fingerprint_ = fp;
    if (pending_source_) apply_transfer(*pending_source_);
  } else {
    const Architecture& a = policy_->arch();
    if (a.n_primitives != spaces.n_primitives || a.n_objects != spaces.n_objects)
      throw InvalidArgument("ppo: the policy was made for " + std::to_string(a.n_primitives) +
                            " primitives x " + std::to_string(a.n_objects) +
                            " objects, this simulator has " + std::to_string(spaces.n_primitives) +
                            " x " + std::to_string(spaces.n_objects) +
                            " (use init_from to transfer)");
    if (fp != encoder_fingerprint_ ||
        static_cast<int32_t>(encoder.dim()) * (cfg_->sum_texts ? 1 : 2) != a.input_dim)
      throw InvalidArgument("ppo: the policy was trained with another encoder (input dimension " +
                            std::to_string(a.input_dim) + ")");
  }
  set_names(spaces, encoder);
}

void PpoLearner::set_names(const Spaces& spaces, Encoder& encoder) {
  if (policy_->arch().object_head != ppo::ObjectHead::Name || names_for_ == spaces.object_names)
    return;
  std::vector<std::string> words;
  for (const auto& n : spaces.object_names) words.push_back(category_words(n));
  std::vector<std::string_view> views(words.begin(), words.end());
  Mat<float> names(static_cast<Eigen::Index>(encoder.dim()),
                   static_cast<Eigen::Index>(words.size()));
  encoder.encode(views.data(), views.size(), names.data());
  policy_->set_name_vectors(std::move(names));
  names_for_ = spaces.object_names;
}

// ---- observations ---------------------------------------------------------------------------

struct PpoLearner::EnvSlot {
  std::unique_ptr<Simulator> sim;
  ppo::Buffer<float> dense;  // current observation vector
  std::vector<uint32_t> index;
  ppo::Buffer<float> value;
  std::string goal_text;  // the goal's encoding is cached: goals rarely change in an episode
  bool goal_ready = false;
  ppo::Buffer<float> goal_dense;
  SparseVector goal_sparse;
  std::vector<uint8_t> mask;
  double reward = 0;
  int32_t length = 0, invalid = 0;
  std::vector<Metric> metrics;  // the episode's step metrics, summed
  bool sparse = false;
};

void PpoLearner::encode(const Observation& obs, Encoder& encoder, EnvSlot& slot) {
  const size_t dim = encoder.dim();
  const bool new_goal = !slot.goal_ready || slot.goal_text != obs.goal_text;
  slot.goal_text = obs.goal_text;
  slot.goal_ready = true;
  if (!slot.sparse) {
    if (new_goal) {
      slot.goal_dense.resize(dim);
      std::string_view g = obs.goal_text;
      encoder.encode(&g, 1, slot.goal_dense.data());
    }
    const size_t in = cfg_->sum_texts ? dim : 2 * dim;
    slot.dense.resize(in);
    std::string_view s = obs.state_text;
    encoder.encode(&s, 1, slot.dense.data());
    if (cfg_->sum_texts) {
      for (size_t i = 0; i < dim; ++i) slot.dense[i] += slot.goal_dense[i];
    } else {
      std::copy(slot.goal_dense.begin(), slot.goal_dense.end(),
                slot.dense.begin() + static_cast<long>(dim));
    }
    return;
  }
  if (new_goal) slot.goal_sparse = encoder.encode_sparse(obs.goal_text);
  const SparseVector st = encoder.encode_sparse(obs.state_text);
  slot.index.clear();
  slot.value.clear();
  if (!cfg_->sum_texts) {
    slot.index = st.indices;
    slot.value.assign(st.values.begin(), st.values.end());
    for (size_t k = 0; k < slot.goal_sparse.indices.size(); ++k) {
      slot.index.push_back(slot.goal_sparse.indices[k] + static_cast<uint32_t>(dim));
      slot.value.push_back(slot.goal_sparse.values[k]);
    }
    return;
  }
  size_t a = 0, b = 0;  // merge two sorted index lists, adding equal indices
  const auto& gi = slot.goal_sparse.indices;
  while (a < st.indices.size() || b < gi.size()) {
    if (b == gi.size() || (a < st.indices.size() && st.indices[a] < gi[b])) {
      slot.index.push_back(st.indices[a]);
      slot.value.push_back(st.values[a++]);
    } else if (a == st.indices.size() || gi[b] < st.indices[a]) {
      slot.index.push_back(gi[b]);
      slot.value.push_back(slot.goal_sparse.values[b++]);
    } else {
      slot.index.push_back(gi[b]);
      slot.value.push_back(st.values[a++] + slot.goal_sparse.values[b++]);
    }
  }
}

namespace {

void append(Batch<float>& batch, const std::vector<uint32_t>& index,
            const ppo::Buffer<float>& value) {
  batch.index.insert(batch.index.end(), index.begin(), index.end());
  batch.value.insert(batch.value.end(), value.begin(), value.end());
  batch.start.push_back(static_cast<int64_t>(batch.index.size()));
}

// Primitive mask (executable on some object) and the object mask for each primitive, from the
// simulator's flat mask; empty masks mean "no masking".
void primitive_mask(const std::vector<uint8_t>& flat, int32_t np, int32_t no, uint8_t* out) {
  for (int32_t p = 0; p < np; ++p) {
    out[p] = 0;
    for (int32_t o = 0; o < no && !out[p]; ++o) out[p] = flat[static_cast<size_t>(p * no + o)];
  }
}

}  // namespace

// ---- the rollout buffer ---------------------------------------------------------------------

struct PpoLearner::Rollout {
  size_t n = 0, used = 0;
  int32_t np = 0, no = 0;
  bool sparse = false, masked = false;
  Batch<float> obs;  // dense D x n, or sparse
  std::vector<int32_t> primitive, object;
  ppo::Buffer<float> log_prob, value, reward, advantage, returns;
  std::vector<uint8_t> episode_start, primitive_mask, object_mask;
  ppo::Buffer<float> source_log_prob;
  void reset(size_t size, int32_t dim, int32_t p, int32_t o, bool sp, bool m) {
    n = size;
    used = 0;
    np = p;
    no = o;
    sparse = sp;
    masked = m;
    obs.sparse = sp;
    if (sp)
      obs.clear_sparse();
    else
      obs.dense.resize(dim, static_cast<Eigen::Index>(n));
    for (auto* v : {&primitive, &object}) v->assign(n, 0);
    for (auto* v : {&log_prob, &value, &reward, &advantage, &returns}) v->assign(n, 0.f);
    episode_start.assign(n, 0);
    primitive_mask.assign(m ? n * static_cast<size_t>(np) : 0, 1);
    object_mask.assign(m ? n * static_cast<size_t>(no) : 0, 1);
  }
  // Columns [first, last) of the observations as a batch.
  void gather(const std::vector<size_t>& idx, size_t first, size_t last, Batch<float>& out) const {
    out.sparse = sparse;
    if (sparse) {
      out.clear_sparse();
      for (size_t k = first; k < last; ++k) {
        const auto a = obs.start[idx[k]], b = obs.start[idx[k] + 1];
        out.index.insert(out.index.end(), obs.index.begin() + a, obs.index.begin() + b);
        out.value.insert(out.value.end(), obs.value.begin() + a, obs.value.begin() + b);
        out.start.push_back(static_cast<int64_t>(out.index.size()));
      }
    } else {
      out.dense.resize(obs.dense.rows(), static_cast<Eigen::Index>(last - first));
      for (size_t k = first; k < last; ++k)
        out.dense.col(static_cast<Eigen::Index>(k - first)) =
            obs.dense.col(static_cast<Eigen::Index>(idx[k]));
    }
  }
};

// ---- training -------------------------------------------------------------------------------

void PpoLearner::train(EnvSource& envs, Encoder& encoder, const Budget& budget,
                       TrainCallbacks& callbacks) {
  const Config& c = *cfg_;
  const auto n_envs = static_cast<size_t>(c.n_envs);
  std::vector<EnvSlot> slots(n_envs);
  for (auto& s : slots) s.sim = envs.make();
  const Spaces spaces = slots[0].sim->spaces();
  for (const auto& s : slots)
    if (s.sim->spaces().n_objects != spaces.n_objects ||
        s.sim->spaces().n_primitives != spaces.n_primitives)
      throw InvalidArgument("ppo: the environment source made simulators of different sizes");
  ensure_policy(spaces, encoder);
  const bool sparse = c.input == "sparse" || (c.input == "auto" && encoder.has_sparse());
  const int32_t np = spaces.n_primitives, no = spaces.n_objects;
  const bool joint = c.joint_action;
  const int32_t head = joint ? np * no : np;  // logits of the first head
  const uint32_t parts = kObsText | (c.use_mask ? kObsMask : 0u);

  const auto start_time = std::chrono::steady_clock::now();
  uint64_t steps = 0, episodes = 0;
  bool stop = false;
  std::deque<std::pair<double, int32_t>> window;  // (reward, length) of the last episodes
  auto reset = [&](EnvSlot& s) {
    const StepResult& r = s.sim->reset(splitmix64(c.seed + episodes_), {}, parts);
    ++episodes_;
    s.reward = 0;
    s.length = s.invalid = 0;
    s.metrics.clear();
    s.sparse = sparse;
    encode(r.observation, encoder, s);
    s.mask = r.info.action_mask;
  };
  for (auto& s : slots) reset(s);

  ActorCritic<float>& net = *policy_;
  Rollout buf;
  Batch<float> cur;
  ppo::Forward<float> fw;
  ppo::Buffer<float> lp(static_cast<size_t>(head)), lo(static_cast<size_t>(no));
  auto current_batch = [&](Batch<float>& b) {
    b.sparse = sparse;
    if (sparse) {
      b.clear_sparse();
      for (auto& s : slots) append(b, s.index, s.value);
    } else {
      b.dense.resize(net.arch().input_dim, static_cast<Eigen::Index>(n_envs));
      for (size_t e = 0; e < n_envs; ++e)
        b.dense.col(static_cast<Eigen::Index>(e)) =
            Eigen::Map<const ppo::Vec<float>>(slots[e].dense.data(), net.arch().input_dim);
    }
  };
  // Value of one slot's current observation (the terminal one of a truncated episode).
  auto value_of = [&](EnvSlot& s) {
    Batch<float> one;
    one.sparse = sparse;
    if (sparse) {
      one.clear_sparse();
      append(one, s.index, s.value);
    } else {
      one.dense = Eigen::Map<const ppo::Vec<float>>(s.dense.data(), net.arch().input_dim);
    }
    ppo::Forward<float> f;
    net.forward(one, f);
    return f.value(0);
  };

  std::vector<uint8_t> last_done(n_envs, 1);  // SB3's _last_episode_starts
  while (!stop && (budget.max_steps == 0 || steps < budget.max_steps)) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = thread_cpu_seconds();
    // a joint head's mask is the flat (primitive, object) mask; it has no object mask
    buf.reset(static_cast<size_t>(c.n_steps) * n_envs, net.arch().input_dim, head, joint ? 0 : no,
              sparse, c.use_mask);
    for (int64_t t = 0; t < c.n_steps && !stop; ++t) {
      current_batch(cur);
      net.forward(cur, fw);
      for (size_t e = 0; e < n_envs; ++e) {
        EnvSlot& s = slots[e];
        const size_t i = buf.used++;
        const auto col = static_cast<Eigen::Index>(e);
        if (sparse)
          append(buf.obs, s.index, s.value);
        else
          buf.obs.dense.col(static_cast<Eigen::Index>(i)) = cur.dense.col(col);
        const bool masked = c.use_mask && s.mask.size() == static_cast<size_t>(np * no);
        uint8_t* pm = masked ? &buf.primitive_mask[i * static_cast<size_t>(head)] : nullptr;
        int32_t ap = 0, ao = 0;
        if (joint) {
          if (pm) std::copy_n(s.mask.begin(), head, pm);
          ppo::log_softmax<float>(fw.primitive_logits.col(col), pm, lp.data());
          const int32_t a = sample(lp.data(), head, rng_);
          ap = a / no;
          ao = a % no;
          buf.primitive[i] = a;  // the loss reads the pair's index
          buf.log_prob[i] = lp[static_cast<size_t>(a)];
        } else {
          if (pm) primitive_mask(s.mask, np, no, pm);
          ppo::log_softmax<float>(fw.primitive_logits.col(col), pm, lp.data());
          ap = sample(lp.data(), np, rng_);
          uint8_t* om = masked ? &buf.object_mask[i * static_cast<size_t>(no)] : nullptr;
          if (om) std::copy_n(&s.mask[static_cast<size_t>(ap * no)], no, om);
          ppo::log_softmax<float>(fw.object_logits.col(col), om, lo.data());
          ao = sample(lo.data(), no, rng_);
          buf.primitive[i] = ap;
          buf.log_prob[i] = lp[static_cast<size_t>(ap)] + lo[static_cast<size_t>(ao)];
        }
        buf.object[i] = ao;
        buf.value[i] = fw.value(col);
        buf.episode_start[i] = last_done[e];

        const StepResult& r = s.sim->step({ap, ao}, parts);
        ++steps;
        ++num_timesteps_;
        s.reward += r.reward;
        ++s.length;
        if (!r.info.action_executable) ++s.invalid;
        add_metrics(s.metrics, r.info.metrics);
        double reward = r.reward;
        const bool done = r.terminated || r.truncated;
        if (!done) {
          encode(r.observation, encoder, s);
          s.mask = r.info.action_mask;
        } else {
          EpisodeSummary sum;
          sum.env_index = static_cast<int32_t>(e);
          sum.episode = episodes++;
          sum.total_steps = steps;
          sum.reward = s.reward;
          sum.length = s.length;
          sum.success = r.info.success;
          sum.truncated = r.truncated && !r.terminated;
          sum.invalid_actions = s.invalid;
          sum.subgoals_satisfied = r.info.subgoals_satisfied;
          sum.subgoals_total = r.info.subgoals_total;
          sum.metrics = s.metrics;
          if (sum.truncated) {
            // SB3: a timeout is bootstrapped through the reward with the terminal state's value.
            encode(r.observation, encoder, s);
            reward += c.gamma * static_cast<double>(value_of(s));
          }
          window.emplace_back(s.reward, s.length);
          if (window.size() > static_cast<size_t>(c.stats_window_size)) window.pop_front();
          if (!callbacks.on_episode(sum)) stop = true;
          if (budget.max_episodes && episodes >= budget.max_episodes) stop = true;
          if (!stop) reset(s);
        }
        buf.reward[i] = static_cast<float>(reward);
        last_done[e] = done ? 1 : 0;
        if (stop) break;
      }
    }
    rollout_cpu_seconds_ += thread_cpu_seconds() - c0;
    rollout_seconds_ +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (stop) break;  // SB3 does not train on a rollout a callback cut short
    ++iterations_;
    // GAE over (n_steps, n_envs), index t * n_envs + e, with the values of the next states.
    current_batch(cur);
    net.forward(cur, fw);
    for (size_t e = 0; e < n_envs; ++e) {
      double gae = 0;
      for (int64_t t = c.n_steps - 1; t >= 0; --t) {
        const size_t i = static_cast<size_t>(t) * n_envs + e;
        double next_value, next_non_terminal;
        if (t == c.n_steps - 1) {
          next_non_terminal = 1.0 - last_done[e];
          next_value = fw.value(static_cast<Eigen::Index>(e));
        } else {
          next_non_terminal = 1.0 - buf.episode_start[i + n_envs];
          next_value = buf.value[i + n_envs];
        }
        const double delta =
            buf.reward[i] + c.gamma * next_value * next_non_terminal - buf.value[i];
        gae = delta + c.gamma * c.gae_lambda * next_non_terminal * gae;
        buf.advantage[i] = static_cast<float>(gae);
        buf.returns[i] = static_cast<float>(gae + buf.value[i]);
      }
    }
    double progress = 1.0;  // SB3's progress_remaining
    if (budget.max_steps)
      progress =
          1.0 - std::min(1.0, static_cast<double>(steps) / static_cast<double>(budget.max_steps));
    else if (budget.max_episodes)
      progress = 1.0 - std::min(1.0, static_cast<double>(episodes) /
                                         static_cast<double>(budget.max_episodes));
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
    double rew = 0, len = 0;
    for (const auto& [r, l] : window) rew += r, len += l;
    const double nw = std::max<double>(1, static_cast<double>(window.size()));
    const auto t1 = std::chrono::steady_clock::now();
    const double c1 = thread_cpu_seconds();
    std::vector<Metric> metrics;
    if (!window.empty())
      metrics = {{"rollout/ep_rew_mean", rew / nw}, {"rollout/ep_len_mean", len / nw}};
    metrics.push_back({"time/fps", static_cast<double>(steps) / elapsed});
    metrics.push_back({"time/iterations", static_cast<double>(iterations_)});
    metrics.push_back({"time/time_elapsed", elapsed});
    metrics.push_back({"time/total_timesteps", static_cast<double>(num_timesteps_)});
    update(buf, progress, metrics);
    update_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    update_cpu_seconds_ += thread_cpu_seconds() - c1;
    // lithe's additions: where the time went, for `lithe bench learner`
    metrics.push_back({"time/rollout_seconds", rollout_seconds_});
    metrics.push_back({"time/update_seconds", update_seconds_});
    metrics.push_back({"time/rollout_cpu_seconds", rollout_cpu_seconds_});
    metrics.push_back({"time/update_cpu_seconds", update_cpu_seconds_});
    metrics.push_back({"time/update_gflop", update_flops_ * 1e-9});
    callbacks.on_update(metrics);
  }
}

void PpoLearner::update(Rollout& r, double progress, std::vector<Metric>& metrics) {
  const Config& c = *cfg_;
  ActorCritic<float>& net = *policy_;
  const auto& tensors = net.tensors();
  double lr =
      transferred_ && transfer_.learning_rate > 0 ? transfer_.learning_rate : c.learning_rate;
  if (c.lr_linear) lr *= progress;
  const double clip = c.clip_linear ? c.clip_range * progress : c.clip_range;
  // Transfer phases: which tensors stay fixed in this update.
  std::vector<uint8_t> frozen(tensors.size(), 0);
  double kl_coef = 0;
  if (transferred_) {
    const bool trunk_frozen =
        updates_since_transfer_ < static_cast<uint64_t>(transfer_.freeze_trunk_updates);
    const bool actor_frozen =
        updates_since_transfer_ < static_cast<uint64_t>(transfer_.critic_warmup_updates);
    for (size_t k = 0; k < tensors.size(); ++k) {
      const Role role = tensors[k].role;
      const bool trunk =
          role == Role::ActorTrunk || role == Role::CriticTrunk || role == Role::SharedTrunk;
      frozen[k] = (trunk_frozen && trunk) || (actor_frozen && net.actor_uses(role)) ? 1 : 0;
    }
    if (source_policy_ && transfer_.kl_to_source > 0)
      kl_coef = transfer_.kl_to_source *
                std::pow(transfer_.kl_decay, static_cast<double>(updates_since_transfer_));
  }
  const size_t n = r.used, np = static_cast<size_t>(r.np);
  if (kl_coef > 0) {
    // The source's primitive log-probabilities for every state of the rollout, once.
    r.source_log_prob.resize(n * np);
    std::vector<size_t> all(n);
    std::iota(all.begin(), all.end(), size_t{0});
    Batch<float> x;
    r.gather(all, 0, n, x);
    ppo::Forward<float> f;
    source_policy_->forward(x, f);
    for (size_t i = 0; i < n; ++i)
      ppo::log_softmax<float>(f.primitive_logits.col(static_cast<Eigen::Index>(i)), nullptr,
                              &r.source_log_prob[i * np]);
  }
  ppo::LossConfig lc;
  lc.clip_range = clip;
  lc.clip_range_vf = c.clip_range_vf;
  lc.ent_coef = c.ent_coef;
  lc.vf_coef = c.vf_coef;
  lc.kl_coef = kl_coef;
  lc.normalize_advantage = c.normalize_advantage;

  // Multiply-adds of one sample through every layer but the first (forward).
  const Architecture& a = net.arch();
  auto trunk_macs = [](const std::vector<int32_t>& w) {
    double m = 0;
    for (size_t l = 1; l < w.size(); ++l) m += static_cast<double>(w[l]) * w[l - 1];
    return m;
  };
  const double head_out = a.first_head_size() + (a.joint_action ? 0.0
                                                 : a.object_head == ppo::ObjectHead::Index
                                                     ? a.n_objects
                                                     : static_cast<double>(a.name_dim));
  const double first_width = a.pi[0] + (a.share_features ? 0 : a.vf[0]);
  const double rest = trunk_macs(a.pi) + (a.share_features ? 0 : trunk_macs(a.vf)) +
                      head_out * a.pi.back() + (a.share_features ? a.pi.back() : a.vf.back());

  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t{0});
  Batch<float> x;
  ppo::Forward<float> f;
  ppo::OutputGrad<float> g;
  ppo::Buffer<float> old_log_prob, advantage, returns, old_value;
  std::vector<int32_t> prim, obj;
  std::vector<uint8_t> pmask, omask;
  ppo::Buffer<float> src;
  double pg_sum = 0, value_sum = 0, ent_sum = 0, clip_sum = 0, kl_src_sum = 0, last_loss = 0;
  double approx_kl_epoch = 0;
  size_t minibatches = 0, epoch_minibatches = 0;
  bool continue_training = true;
  const auto bs = static_cast<size_t>(c.batch_size);
  for (int64_t epoch = 0; epoch < c.n_epochs && continue_training; ++epoch) {
    for (size_t k = n - 1; k > 0; --k)
      std::swap(order[k], order[static_cast<size_t>(rng_() % (k + 1))]);
    approx_kl_epoch = 0;
    epoch_minibatches = 0;
    for (size_t first = 0; first < n; first += bs) {
      const size_t last = std::min(n, first + bs), B = last - first;
      r.gather(order, first, last, x);
      auto pick = [&](auto& out, const auto& from, size_t width) {
        out.resize(B * width);
        for (size_t k = 0; k < B; ++k)
          std::copy_n(&from[order[first + k] * width], width, &out[k * width]);
      };
      pick(prim, r.primitive, 1);
      pick(obj, r.object, 1);
      pick(old_log_prob, r.log_prob, 1);
      pick(advantage, r.advantage, 1);
      pick(returns, r.returns, 1);
      pick(old_value, r.value, 1);
      ppo::Minibatch<float> mb;
      mb.size = static_cast<Eigen::Index>(B);
      mb.primitive = prim.data();
      mb.object = obj.data();
      mb.old_log_prob = old_log_prob.data();
      mb.advantage = advantage.data();
      mb.returns = returns.data();
      mb.old_value = old_value.data();
      if (r.masked) {
        pick(pmask, r.primitive_mask, np);
        mb.primitive_mask = pmask.data();
        if (r.no > 0) {  // a joint head has no object mask
          pick(omask, r.object_mask, static_cast<size_t>(r.no));
          mb.object_mask = omask.data();
        }
      }
      if (kl_coef > 0) {
        pick(src, r.source_log_prob, np);
        mb.source_primitive_log_prob = src.data();
      }
      net.forward(x, f);
      const ppo::LossStats st = ppo::ppo_loss(f, mb, lc, g);
      const double first_macs =
          (x.sparse ? static_cast<double>(x.index.size())
                    : static_cast<double>(a.input_dim) * static_cast<double>(B)) *
          first_width;
      update_flops_ += 2.0 * (2.0 * first_macs + 3.0 * rest * static_cast<double>(B));
      pg_sum += st.policy_gradient;
      value_sum += st.value;
      ent_sum += -st.entropy;
      clip_sum += st.clip_fraction;
      kl_src_sum += st.kl_to_source;
      approx_kl_epoch += st.approx_kl;
      ++minibatches;
      ++epoch_minibatches;
      if (c.target_kl > 0 && st.approx_kl > 1.5 * c.target_kl) {
        continue_training = false;  // SB3 stops before this minibatch's step
        break;
      }
      last_loss = st.loss;
      std::fill(grad_.begin(), grad_.end(), 0.f);
      net.backward(x, f, g, grad_);
      adam_step(lr, frozen);
    }
    ++n_updates_;
  }
  ++updates_since_transfer_;
  // explained variance of the rollout's values for its returns (numpy's population variance)
  double mr = 0, md = 0;
  for (size_t i = 0; i < n; ++i) mr += r.returns[i], md += r.returns[i] - r.value[i];
  mr /= static_cast<double>(n);
  md /= static_cast<double>(n);
  double vr = 0, vd = 0;
  for (size_t i = 0; i < n; ++i) {
    vr += (r.returns[i] - mr) * (r.returns[i] - mr);
    const double d = r.returns[i] - r.value[i] - md;
    vd += d * d;
  }
  const double ev = vr == 0 ? std::nan("") : 1.0 - vd / vr;
  const double m = std::max<double>(1, static_cast<double>(minibatches));
  metrics.push_back({"train/entropy_loss", ent_sum / m});
  metrics.push_back({"train/policy_gradient_loss", pg_sum / m});
  metrics.push_back({"train/value_loss", value_sum / m});
  metrics.push_back(
      {"train/approx_kl",
       approx_kl_epoch / std::max<double>(1, static_cast<double>(epoch_minibatches))});
  metrics.push_back({"train/clip_fraction", clip_sum / m});
  metrics.push_back({"train/loss", last_loss});
  metrics.push_back({"train/explained_variance", ev});
  metrics.push_back({"train/n_updates", static_cast<double>(n_updates_)});
  metrics.push_back({"train/clip_range", clip});
  if (c.clip_range_vf > 0) metrics.push_back({"train/clip_range_vf", c.clip_range_vf});
  metrics.push_back({"train/learning_rate", lr});
  if (kl_coef > 0) {
    metrics.push_back({"train/kl_to_source", kl_src_sum / m});
    metrics.push_back({"train/kl_coef", kl_coef});
  }
}

// Global-norm clipping over the learning tensors (torch's clip_grad_norm_: the norm of the
// per-tensor float norms), then Adam as torch computes it (eps 1e-5 outside the bias-corrected
// square root). Eigen array expressions, so both passes run in the ISA variant's vector width.
void PpoLearner::adam_step(double lr, const std::vector<uint8_t>& frozen) {
  using Arr = Eigen::Map<Eigen::ArrayXf>;
  const auto& tensors = policy_->tensors();
  auto view = [](ppo::Buffer<float>& v, const ppo::Tensor& t) {
    return Arr(v.data() + t.offset, static_cast<Eigen::Index>(t.size()));
  };
  double sq = 0;
  for (size_t k = 0; k < tensors.size(); ++k) {
    if (frozen[k]) continue;
    const double n = view(grad_, tensors[k]).matrix().norm();
    sq += n * n;
  }
  const double norm = std::sqrt(sq);
  const double max_norm = cfg_->max_grad_norm;
  const float scale = max_norm > 0 && norm > 0 && max_norm / (norm + 1e-6) < 1.0
                          ? static_cast<float>(max_norm / (norm + 1e-6))
                          : 1.0f;
  constexpr double beta1 = 0.9, beta2 = 0.999, eps = 1e-5;
  constexpr auto b1 = static_cast<float>(beta1), b2 = static_cast<float>(beta2),
                 c1 = static_cast<float>(1 - beta1), c2 = static_cast<float>(1 - beta2);
  for (size_t k = 0; k < tensors.size(); ++k) {
    if (frozen[k]) continue;
    const int64_t t = ++adam_steps_[k];
    const double bc1 = 1.0 - std::pow(beta1, static_cast<double>(t));
    const double bc2 = 1.0 - std::pow(beta2, static_cast<double>(t));
    const auto step = static_cast<float>(lr / bc1);
    const auto sqrt_bc2 = static_cast<float>(std::sqrt(bc2));
    Arr g = view(grad_, tensors[k]), m = view(adam_m_, tensors[k]), v = view(adam_v_, tensors[k]),
        p = view(policy_->params(), tensors[k]);
    if (scale != 1.0f) g *= scale;
    m = b1 * m + c1 * g;
    v = b2 * v + c2 * g * g;
    p -= step * m / (v.sqrt() / sqrt_bc2 + static_cast<float>(eps));
  }
}

// ---- acting, saving, transfer ---------------------------------------------------------------

Batch<float> PpoLearner::single(const Observation& observation, Encoder& encoder) {
  EnvSlot slot;
  slot.sparse = cfg_->input == "sparse" || (cfg_->input == "auto" && encoder.has_sparse());
  encode(observation, encoder, slot);
  Batch<float> x;
  x.sparse = slot.sparse;
  if (slot.sparse) {
    x.clear_sparse();
    append(x, slot.index, slot.value);
  } else {
    x.dense = Eigen::Map<const ppo::Vec<float>>(slot.dense.data(), policy_->arch().input_dim);
  }
  return x;
}

Action PpoLearner::act(const Spaces& spaces, const Observation& observation, const Info& info,
                       Encoder& encoder, bool deterministic) {
  ensure_policy(spaces, encoder);
  ppo::Forward<float> f;
  policy_->forward(single(observation, encoder), f);
  const int32_t np = spaces.n_primitives, no = spaces.n_objects;
  const bool masked = cfg_->use_mask &&
                      info.action_mask.size() == static_cast<size_t>(np) * static_cast<size_t>(no);
  if (cfg_->joint_action) {
    ppo::Buffer<float> la(static_cast<size_t>(np) * static_cast<size_t>(no));
    ppo::log_softmax<float>(f.primitive_logits.col(0), masked ? info.action_mask.data() : nullptr,
                            la.data());
    const int32_t a = deterministic ? argmax(la.data(), np * no) : sample(la.data(), np * no, rng_);
    return {a / no, a % no};
  }
  std::vector<uint8_t> pm(static_cast<size_t>(np));
  if (masked) primitive_mask(info.action_mask, np, no, pm.data());
  ppo::Buffer<float> lp(static_cast<size_t>(np)), lo(static_cast<size_t>(no));
  ppo::log_softmax<float>(f.primitive_logits.col(0), masked ? pm.data() : nullptr, lp.data());
  const int32_t ap = deterministic ? argmax(lp.data(), np) : sample(lp.data(), np, rng_);
  ppo::log_softmax<float>(f.object_logits.col(0),
                          masked ? &info.action_mask[static_cast<size_t>(ap * no)] : nullptr,
                          lo.data());
  const int32_t ao = deterministic ? argmax(lo.data(), no) : sample(lo.data(), no, rng_);
  return {ap, ao};
}

double PpoLearner::value(const Spaces& spaces, const Observation& observation, Encoder& encoder) {
  ensure_policy(spaces, encoder);
  ppo::Forward<float> f;
  policy_->forward(single(observation, encoder), f);
  return f.value(0);
}

void PpoLearner::save(const std::string& path) {
  if (!policy_) throw StateError("ppo: nothing to save before the first train, act or load");
  ppo::Checkpoint c;
  c.arch = policy_->arch();
  c.hyperparameters = params_;
  c.params = policy_->params();
  c.adam_m = adam_m_;
  c.adam_v = adam_v_;
  c.adam_steps = adam_steps_;
  c.num_timesteps = num_timesteps_;
  c.episodes = episodes_;
  c.n_updates = n_updates_;
  c.iterations = iterations_;
  std::ostringstream rng;
  rng << rng_;
  c.rng_state = rng.str();
  c.encoder_dim = static_cast<uint32_t>(
      c.arch.name_dim ? c.arch.name_dim
                      : (cfg_->sum_texts ? c.arch.input_dim : c.arch.input_dim / 2));
  c.encoder_fingerprint = encoder_fingerprint_;
  c.transferred = transferred_;
  c.transfer = transfer_;
  c.updates_since_transfer = updates_since_transfer_;
  c.has_source = source_policy_.has_value();
  if (source_policy_) {
    c.source_arch = source_policy_->arch();
    c.source_params = source_policy_->params();
  }
  ppo::save_checkpoint(path, c);
}

void PpoLearner::load_state(const ppo::Checkpoint& c) {
  params_ = Params::with_defaults(info().params, c.hyperparameters);
  cfg_ = std::make_shared<Config>(params_);
  policy_.emplace(c.arch);
  policy_->params() = c.params;
  adam_m_ = c.adam_m;
  adam_v_ = c.adam_v;
  adam_steps_ = c.adam_steps;
  num_timesteps_ = c.num_timesteps;
  episodes_ = c.episodes;
  n_updates_ = c.n_updates;
  iterations_ = c.iterations;
  std::istringstream rng(c.rng_state);
  rng >> rng_;
  encoder_fingerprint_ = c.encoder_fingerprint;
  names_for_.clear();
  grad_.assign(policy_->size(), 0.f);
  transferred_ = c.transferred;
  transfer_ = c.transferred ? c.transfer : TransferOptions{};
  updates_since_transfer_ = c.updates_since_transfer;
  source_policy_.reset();
  if (c.has_source) set_source(c.source_arch, c.source_params);
}

// The source policy kl_to_source pulls towards; only its primitive head is read, so a name
// head gets placeholder name vectors.
void PpoLearner::set_source(const Architecture& arch, const ppo::Buffer<float>& params) {
  source_policy_.emplace(arch);
  source_policy_->params() = params;
  if (arch.object_head == ppo::ObjectHead::Name)
    source_policy_->set_name_vectors(Mat<float>::Zero(arch.name_dim, 1));
}

void PpoLearner::load(const std::string& path) {
  ppo::Checkpoint c = ppo::load_checkpoint(path);
  try {
    load_state(c);
  } catch (const std::exception& e) {
    throw InvalidArgument(path + ": ppo checkpoint with unusable hyperparameters: " + e.what());
  }
  pending_source_.reset();  // the file's transfer state (if any) replaces a pending init_from
}

void PpoLearner::init_from(const std::string& path, const Params& options) {
  const Params o = Params::checked(TransferOptions::specs(), options, "ppo init_from");
  transfer_.keep_primitive_head = o.get_bool("keep_primitive_head");
  transfer_.reset_value_head = o.get_bool("reset_value_head");
  transfer_.freeze_trunk_updates = o.get_int("freeze_trunk_updates");
  transfer_.critic_warmup_updates = o.get_int("critic_warmup_updates");
  transfer_.kl_to_source = o.get_float("kl_to_source");
  transfer_.kl_decay = o.get_float("kl_decay");
  transfer_.learning_rate = o.get_float("learning_rate");
  if (cfg_->joint_action && (transfer_.keep_primitive_head || transfer_.kl_to_source > 0))
    throw InvalidArgument(
        "ppo init_from: keep_primitive_head and kl_to_source need action_head factored (a joint "
        "head has no primitive head)");
  pending_source_ = ppo::load_checkpoint(path);
  pending_path_ = path;
  policy_.reset();  // built on the target's spaces at the next train or act
  names_for_.clear();
}

// The paper's rule: copy every weight but the actor's output layer (sized for the target's
// actions and initialised afresh); Adam starts over. Options change what is copied.
void PpoLearner::apply_transfer(const ppo::Checkpoint& source) {
  const Architecture& t = policy_->arch();
  const Architecture& s = source.arch;
  auto mismatch = [&](const std::string& what, const std::string& src, const std::string& dst) {
    throw InvalidArgument(pending_path_ + ": cannot transfer: the source has " + what + " " + src +
                          ", this learner " + dst);
  };
  if (s.input_dim != t.input_dim)
    mismatch("input dimension", std::to_string(s.input_dim),
             std::to_string(t.input_dim) + " (another encoder or observation setting)");
  if (source.encoder_fingerprint != encoder_fingerprint_)
    mismatch("an encoder with fingerprint", std::to_string(source.encoder_fingerprint),
             "another encoder configuration");
  if (s.pi != t.pi) mismatch("net_arch_pi", join(s.pi), join(t.pi));
  if (s.vf != t.vf && !t.share_features) mismatch("net_arch_vf", join(s.vf), join(t.vf));
  if (s.share_features != t.share_features)
    mismatch("share_features", s.share_features ? "true" : "false",
             t.share_features ? "true" : "false");
  if (s.activation != t.activation) mismatch("another activation", "", "");
  if (s.object_head != t.object_head)
    mismatch("object_head", s.object_head == ppo::ObjectHead::Name ? "name" : "index",
             t.object_head == ppo::ObjectHead::Name ? "name" : "index");
  if (s.joint_action != t.joint_action)
    mismatch("action_head", s.joint_action ? "joint" : "factored",
             t.joint_action ? "joint" : "factored");
  if (s.n_primitives != t.n_primitives)
    mismatch("primitives", std::to_string(s.n_primitives), std::to_string(t.n_primitives));
  const ActorCritic<float> src(s);
  const auto& st = src.tensors();
  for (const ppo::Tensor& tt : policy_->tensors()) {
    const bool copy = tt.role == Role::PrimitiveHead ? transfer_.keep_primitive_head
                      : tt.role == Role::ObjectHead  ? t.object_head == ppo::ObjectHead::Name
                      : tt.role == Role::ValueHead   ? !transfer_.reset_value_head
                      : tt.role == Role::ActionHead  ? false  // sized for the target's actions
                                                     : true;
    if (!copy) continue;
    auto it =
        std::find_if(st.begin(), st.end(), [&](const ppo::Tensor& x) { return x.name == tt.name; });
    if (it == st.end() || it->size() != tt.size())
      mismatch("no tensor of the shape of", tt.name, "needs");
    std::copy_n(source.params.begin() + static_cast<long>(it->offset), tt.size(),
                policy_->params().begin() + static_cast<long>(tt.offset));
  }
  source_policy_.reset();
  if (transfer_.kl_to_source > 0) set_source(s, source.params);
  transferred_ = true;
  updates_since_transfer_ = 0;
  pending_source_.reset();
}

}  // namespace lithe::plugins

LITHE_LEARNER_PLUGIN(lithe::plugins::PpoLearner)
