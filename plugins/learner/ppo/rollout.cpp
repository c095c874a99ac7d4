#include "rollout.h"

#include <algorithm>
#include <cmath>

#include "lithe/sdk/error.h"
#include "lithe/sdk/random.h"
#include "loss.h"

namespace lithe::ppo {

// ---- sampling -------------------------------------------------------------------------------

int32_t sample(const float* logp, int32_t n, std::mt19937_64& rng) {
  const double u = static_cast<double>(rng() >> 11) * 0x1.0p-53;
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

void primitive_mask(const std::vector<uint8_t>& flat, int32_t np, int32_t no, uint8_t* out) {
  for (int32_t p = 0; p < np; ++p) {
    out[p] = 0;
    for (int32_t o = 0; o < no && !out[p]; ++o) out[p] = flat[static_cast<size_t>(p * no + o)];
  }
}

// ---- observations ---------------------------------------------------------------------------

namespace {

void encode_dense(const Observation& obs, Encoder& encoder, bool sum_texts, bool new_goal,
                  EnvSlot& slot) {
  const size_t dim = encoder.dim();
  if (new_goal) {
    slot.goal_dense.resize(dim);
    std::string_view g = obs.goal_text;
    encoder.encode(&g, 1, slot.goal_dense.data());
  }
  slot.dense.resize(sum_texts ? dim : 2 * dim);
  std::string_view s = obs.state_text;
  encoder.encode(&s, 1, slot.dense.data());
  if (sum_texts) {
    for (size_t i = 0; i < dim; ++i) slot.dense[i] += slot.goal_dense[i];
  } else {
    std::copy(slot.goal_dense.begin(), slot.goal_dense.end(),
              slot.dense.begin() + static_cast<long>(dim));
  }
}

// Two sorted index lists merged, equal indices added.
void merge_sparse(const SparseVector& a, const SparseVector& b, EnvSlot& slot) {
  size_t i = 0, j = 0;
  while (i < a.indices.size() || j < b.indices.size()) {
    if (j == b.indices.size() || (i < a.indices.size() && a.indices[i] < b.indices[j])) {
      slot.index.push_back(a.indices[i]);
      slot.value.push_back(a.values[i++]);
    } else if (i == a.indices.size() || b.indices[j] < a.indices[i]) {
      slot.index.push_back(b.indices[j]);
      slot.value.push_back(b.values[j++]);
    } else {
      slot.index.push_back(b.indices[j]);
      slot.value.push_back(a.values[i++] + b.values[j++]);
    }
  }
}

void encode_sparse(const Observation& obs, Encoder& encoder, bool sum_texts, bool new_goal,
                   EnvSlot& slot) {
  if (new_goal) slot.goal_sparse = encoder.encode_sparse(obs.goal_text);
  const SparseVector st = encoder.encode_sparse(obs.state_text);
  slot.index.clear();
  slot.value.clear();
  if (sum_texts) return merge_sparse(st, slot.goal_sparse, slot);
  const auto dim = static_cast<uint32_t>(encoder.dim());
  slot.index = st.indices;
  slot.value.assign(st.values.begin(), st.values.end());
  for (size_t k = 0; k < slot.goal_sparse.indices.size(); ++k) {
    slot.index.push_back(slot.goal_sparse.indices[k] + dim);
    slot.value.push_back(slot.goal_sparse.values[k]);
  }
}

}  // namespace

void encode_observation(const Observation& obs, Encoder& encoder, bool sum_texts, EnvSlot& slot) {
  const bool new_goal = !slot.goal_ready || slot.goal_text != obs.goal_text;
  slot.goal_text = obs.goal_text;
  slot.goal_ready = true;
  if (slot.sparse)
    encode_sparse(obs, encoder, sum_texts, new_goal, slot);
  else
    encode_dense(obs, encoder, sum_texts, new_goal, slot);
}

void append_column(const EnvSlot& slot, Batch<float>& batch, Eigen::Index col) {
  if (batch.sparse) {
    batch.index.insert(batch.index.end(), slot.index.begin(), slot.index.end());
    batch.value.insert(batch.value.end(), slot.value.begin(), slot.value.end());
    batch.start.push_back(static_cast<int64_t>(batch.index.size()));
  } else {
    batch.dense.col(col) = Eigen::Map<const Vec<float>>(slot.dense.data(), batch.dense.rows());
  }
}

// ---- the rollout buffer ---------------------------------------------------------------------

void RolloutBuffer::reset(size_t size, int32_t dim, int32_t first_head, int32_t objects,
                          bool sparse_input, bool use_mask) {
  n = size;
  used = 0;
  np = first_head;
  no = objects;
  sparse = sparse_input;
  masked = use_mask;
  obs.sparse = sparse;
  if (sparse)
    obs.clear_sparse();
  else
    obs.dense.resize(dim, static_cast<Eigen::Index>(n));
  for (auto* v : {&primitive, &object}) v->assign(n, 0);
  for (auto* v : {&log_prob, &value, &reward, &advantage, &returns}) v->assign(n, 0.f);
  episode_start.assign(n, 0);
  primitive_mask.assign(masked ? n * static_cast<size_t>(np) : 0, 1);
  object_mask.assign(masked ? n * static_cast<size_t>(no) : 0, 1);
}

void RolloutBuffer::gather(const std::vector<size_t>& idx, size_t first, size_t last,
                           Batch<float>& out) const {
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

void RolloutBuffer::compute_returns_and_advantage(const Row<float>& last_values,
                                                  const std::vector<uint8_t>& last_done,
                                                  size_t n_envs, double gamma, double gae_lambda) {
  const size_t n_steps = n / n_envs;
  for (size_t e = 0; e < n_envs; ++e) {
    double gae = 0;
    for (size_t t = n_steps; t-- > 0;) {
      const size_t i = t * n_envs + e;
      double next_value, next_non_terminal;
      if (t == n_steps - 1) {
        next_non_terminal = 1.0 - last_done[e];
        next_value = last_values(static_cast<Eigen::Index>(e));
      } else {
        next_non_terminal = 1.0 - episode_start[i + n_envs];
        next_value = value[i + n_envs];
      }
      const double delta = reward[i] + gamma * next_value * next_non_terminal - value[i];
      gae = delta + gamma * gae_lambda * next_non_terminal * gae;
      advantage[i] = static_cast<float>(gae);
      returns[i] = static_cast<float>(gae + value[i]);
    }
  }
}

// ---- collection -----------------------------------------------------------------------------

RolloutCollector::RolloutCollector(const Config& cfg, EnvSource& envs, Encoder& encoder,
                                   LearnerState& state, TrainCallbacks& callbacks,
                                   const Budget& budget)
    : cfg_(cfg),
      encoder_(encoder),
      state_(state),
      callbacks_(callbacks),
      budget_(budget),
      slots_(static_cast<size_t>(cfg.n_envs)),
      parts_(kObsText | (cfg.use_mask ? kObsMask : 0u)),
      last_done_(slots_.size(), 1) {
  for (auto& s : slots_) s.sim = envs.make();
  spaces_ = slots_[0].sim->spaces();
  for (const auto& s : slots_)
    if (s.sim->spaces().n_objects != spaces_.n_objects ||
        s.sim->spaces().n_primitives != spaces_.n_primitives)
      throw InvalidArgument("ppo: the environment source made simulators of different sizes");
}

void RolloutCollector::start(bool sparse_input) {
  for (auto& s : slots_) {
    s.sparse = sparse_input;
    reset(s);
  }
}

void RolloutCollector::reset(EnvSlot& s) {
  const StepResult& r = s.sim->reset(splitmix64(cfg_.seed + state_.episodes), {}, parts_);
  ++state_.episodes;
  s.reward = 0;
  s.length = s.invalid = 0;
  s.metrics.clear();
  encode_observation(r.observation, encoder_, cfg_.sum_texts(), s);
  s.mask = r.info.action_mask;
}

bool RolloutCollector::budget_left() const {
  return budget_.max_steps == 0 || steps_ < budget_.max_steps;
}

void RolloutCollector::current_batch(int32_t input_dim, Batch<float>& batch) const {
  batch.sparse = slots_[0].sparse;
  if (batch.sparse)
    batch.clear_sparse();
  else
    batch.dense.resize(input_dim, static_cast<Eigen::Index>(slots_.size()));
  for (size_t e = 0; e < slots_.size(); ++e)
    append_column(slots_[e], batch, static_cast<Eigen::Index>(e));
}

float RolloutCollector::value_of(const ActorCritic<float>& net, const EnvSlot& slot) const {
  Batch<float> one;
  one.sparse = slot.sparse;
  if (one.sparse)
    one.clear_sparse();
  else
    one.dense.resize(net.arch().input_dim, 1);
  append_column(slot, one, 0);
  Forward<float> f;
  net.forward(one, f);
  return f.value(0);
}

bool RolloutCollector::collect(const ActorCritic<float>& net, RolloutBuffer& buf) {
  const Spaces& sp = spaces_;
  const int32_t head = net.arch().first_head_size();
  // a joint head's mask is the flat (primitive, object) mask; it has no object mask
  buf.reset(static_cast<size_t>(cfg_.n_steps) * slots_.size(), net.arch().input_dim, head,
            cfg_.joint_action ? 0 : sp.n_objects, slots_[0].sparse, cfg_.use_mask);
  lp_.resize(static_cast<size_t>(head));
  lo_.resize(static_cast<size_t>(sp.n_objects));
  net_ = &net;
  for (int64_t t = 0; t < cfg_.n_steps; ++t) {
    current_batch(net.arch().input_dim, cur_);
    net.forward(cur_, fw_);
    for (size_t e = 0; e < slots_.size(); ++e) {
      const size_t i = buf.used++;
      if (buf.sparse)
        append_column(slots_[e], buf.obs, 0);
      else
        buf.obs.dense.col(static_cast<Eigen::Index>(i)) =
            cur_.dense.col(static_cast<Eigen::Index>(e));
      Action action;
      sample_action(fw_, e, buf, i, action);
      if (!step(e, action, buf, i)) return false;
    }
  }
  return true;
}

// Samples environment e's action from column e of the forward pass and records it at i.
void RolloutCollector::sample_action(const Forward<float>& fw, size_t e, RolloutBuffer& buf,
                                     size_t i, Action& action) {
  const EnvSlot& s = slots_[e];
  const int32_t np = spaces_.n_primitives, no = spaces_.n_objects, head = buf.np;
  const auto col = static_cast<Eigen::Index>(e);
  const bool masked = cfg_.use_mask && s.mask.size() == static_cast<size_t>(np * no);
  uint8_t* pm = masked ? &buf.primitive_mask[i * static_cast<size_t>(head)] : nullptr;
  if (cfg_.joint_action) {
    if (pm) std::copy_n(s.mask.begin(), head, pm);
    log_softmax<float>(fw.primitive_logits.col(col), pm, lp_.data());
    const int32_t a = sample(lp_.data(), head, state_.rng);
    action = {a / no, a % no};
    buf.primitive[i] = a;  // the loss reads the pair's index
    buf.log_prob[i] = lp_[static_cast<size_t>(a)];
  } else {
    if (pm) primitive_mask(s.mask, np, no, pm);
    log_softmax<float>(fw.primitive_logits.col(col), pm, lp_.data());
    action.primitive = sample(lp_.data(), np, state_.rng);
    uint8_t* om = masked ? &buf.object_mask[i * static_cast<size_t>(no)] : nullptr;
    if (om) std::copy_n(&s.mask[static_cast<size_t>(action.primitive * no)], no, om);
    log_softmax<float>(fw.object_logits.col(col), om, lo_.data());
    action.object = sample(lo_.data(), no, state_.rng);
    buf.primitive[i] = action.primitive;
    buf.log_prob[i] =
        lp_[static_cast<size_t>(action.primitive)] + lo_[static_cast<size_t>(action.object)];
  }
  buf.object[i] = action.object;
  buf.value[i] = fw.value(col);
  buf.episode_start[i] = last_done_[e];
}

bool RolloutCollector::step(size_t e, const Action& action, RolloutBuffer& buf, size_t i) {
  EnvSlot& s = slots_[e];
  const StepResult& r = s.sim->step(action, parts_);
  ++steps_;
  ++state_.num_timesteps;
  s.reward += r.reward;
  ++s.length;
  if (!r.info.action_executable) ++s.invalid;
  add_metrics(s.metrics, r.info.metrics);
  double reward = r.reward;
  const bool done = r.terminated || r.truncated;
  bool go_on = true;
  if (!done) {
    encode_observation(r.observation, encoder_, cfg_.sum_texts(), s);
    s.mask = r.info.action_mask;
  } else {
    EpisodeSummary sum;
    sum.env_index = static_cast<int32_t>(e);
    sum.episode = episodes_++;
    sum.total_steps = steps_;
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
      encode_observation(r.observation, encoder_, cfg_.sum_texts(), s);
      reward += cfg_.gamma * static_cast<double>(value_of(*net_, s));
    }
    window_.emplace_back(s.reward, s.length);
    if (window_.size() > static_cast<size_t>(cfg_.stats_window_size)) window_.pop_front();
    if (!callbacks_.on_episode(sum)) go_on = false;
    if (budget_.max_episodes && episodes_ >= budget_.max_episodes) go_on = false;
    if (go_on) reset(s);
  }
  buf.reward[i] = static_cast<float>(reward);
  last_done_[e] = done ? 1 : 0;
  return go_on;
}

void RolloutCollector::finish(const ActorCritic<float>& net, RolloutBuffer& buf) {
  current_batch(net.arch().input_dim, cur_);
  net.forward(cur_, fw_);
  buf.compute_returns_and_advantage(fw_.value, last_done_, slots_.size(), cfg_.gamma,
                                    cfg_.gae_lambda);
}

double RolloutCollector::progress_remaining() const {
  auto left = [](uint64_t done, uint64_t total) {
    return 1.0 - std::min(1.0, static_cast<double>(done) / static_cast<double>(total));
  };
  if (budget_.max_steps) return left(steps_, budget_.max_steps);
  if (budget_.max_episodes) return left(episodes_, budget_.max_episodes);
  return 1.0;
}

std::vector<Metric> RolloutCollector::episode_metrics() const {
  if (window_.empty()) return {};
  double rew = 0, len = 0;
  for (const auto& [r, l] : window_) rew += r, len += l;
  const auto nw = static_cast<double>(window_.size());
  return {{"rollout/ep_rew_mean", rew / nw}, {"rollout/ep_len_mean", len / nw}};
}

}  // namespace lithe::ppo
