#include "update.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "adam.h"
#include "loss.h"

namespace lithe::ppo {

namespace {

// The source's primitive log-probabilities for every state of the rollout, once per update.
void source_log_probs(const ActorCritic<float>& source, RolloutBuffer& r) {
  const size_t n = r.used, np = static_cast<size_t>(r.np);
  r.source_log_prob.resize(n * np);
  std::vector<size_t> all(n);
  std::iota(all.begin(), all.end(), size_t{0});
  Batch<float> x;
  r.gather(all, 0, n, x);
  Forward<float> f;
  source.forward(x, f);
  for (size_t i = 0; i < n; ++i)
    log_softmax<float>(f.primitive_logits.col(static_cast<Eigen::Index>(i)), nullptr,
                       &r.source_log_prob[i * np]);
}

// Floating-point operations of a forward and backward pass, for the bench's GFLOP/s: the first
// layer costs its input's entries (nonzeros when sparse) x its width, twice (forward, and the
// weight gradient); every later product three times.
class FlopCount {
 public:
  explicit FlopCount(const Architecture& a) : input_dim_(a.input_dim) {
    auto trunk_macs = [](const std::vector<int32_t>& w) {
      double m = 0;
      for (size_t l = 1; l < w.size(); ++l) m += static_cast<double>(w[l]) * w[l - 1];
      return m;
    };
    const double head_out = a.first_head_size() + (a.joint_action ? 0.0
                                                   : a.object_head == ObjectHead::Index
                                                       ? a.n_objects
                                                       : static_cast<double>(a.name_dim));
    first_width_ = a.pi[0] + (a.share_features ? 0 : a.vf[0]);
    rest_ = trunk_macs(a.pi) + (a.share_features ? 0 : trunk_macs(a.vf)) + head_out * a.pi.back() +
            (a.share_features ? a.pi.back() : a.vf.back());
  }
  double of(const Batch<float>& x) const {
    const auto B = static_cast<double>(x.cols());
    const double first_macs =
        (x.sparse ? static_cast<double>(x.index.size()) : static_cast<double>(input_dim_) * B) *
        first_width_;
    return 2.0 * (2.0 * first_macs + 3.0 * rest_ * B);
  }

 private:
  int32_t input_dim_;
  double first_width_ = 0, rest_ = 0;
};

// A minibatch's columns of the rollout, in the loss's form.
class MinibatchCopy {
 public:
  Minibatch<float> take(const RolloutBuffer& r, const std::vector<size_t>& order, size_t first,
                        size_t last, bool with_source) {
    first_ = first;
    size_ = last - first;
    order_ = &order;
    Minibatch<float> mb;
    mb.size = static_cast<Eigen::Index>(size_);
    mb.primitive = pick(prim_, r.primitive, 1);
    mb.object = pick(obj_, r.object, 1);
    mb.old_log_prob = pick(old_log_prob_, r.log_prob, 1);
    mb.advantage = pick(advantage_, r.advantage, 1);
    mb.returns = pick(returns_, r.returns, 1);
    mb.old_value = pick(old_value_, r.value, 1);
    if (r.masked) {
      mb.primitive_mask = pick(pmask_, r.primitive_mask, static_cast<size_t>(r.np));
      if (r.no > 0)  // a joint head has no object mask
        mb.object_mask = pick(omask_, r.object_mask, static_cast<size_t>(r.no));
    }
    if (with_source)
      mb.source_primitive_log_prob = pick(src_, r.source_log_prob, static_cast<size_t>(r.np));
    return mb;
  }

 private:
  template <class Out, class From>
  const typename Out::value_type* pick(Out& out, const From& from, size_t width) {
    out.resize(size_ * width);
    for (size_t k = 0; k < size_; ++k)
      std::copy_n(&from[(*order_)[first_ + k] * width], width, &out[k * width]);
    return out.data();
  }
  size_t first_ = 0, size_ = 0;
  const std::vector<size_t>* order_ = nullptr;
  std::vector<int32_t> prim_, obj_;
  Buffer<float> old_log_prob_, advantage_, returns_, old_value_, src_;
  std::vector<uint8_t> pmask_, omask_;
};

// The update's loss statistics, summed over its minibatches (approx_kl over the last epoch's).
struct LossSums {
  double pg = 0, value = 0, entropy = 0, clip = 0, kl_source = 0, last_loss = 0;
  double approx_kl_epoch = 0;
  size_t minibatches = 0, epoch_minibatches = 0;
  void add(const LossStats& st) {
    pg += st.policy_gradient;
    value += st.value;
    entropy += -st.entropy;
    clip += st.clip_fraction;
    kl_source += st.kl_to_source;
    approx_kl_epoch += st.approx_kl;
    ++minibatches;
    ++epoch_minibatches;
  }
};

// The explained variance of the rollout's values for its returns (numpy's population variance).
double explained_variance(const RolloutBuffer& r) {
  const size_t n = r.used;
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
  return vr == 0 ? std::nan("") : 1.0 - vd / vr;
}

void append_metrics(const Config& cfg, const UpdatePlan& plan, const LossSums& s, double ev,
                    uint64_t n_updates, std::vector<Metric>& metrics) {
  const double m = std::max<double>(1, static_cast<double>(s.minibatches));
  metrics.push_back({"train/entropy_loss", s.entropy / m});
  metrics.push_back({"train/policy_gradient_loss", s.pg / m});
  metrics.push_back({"train/value_loss", s.value / m});
  metrics.push_back(
      {"train/approx_kl",
       s.approx_kl_epoch / std::max<double>(1, static_cast<double>(s.epoch_minibatches))});
  metrics.push_back({"train/clip_fraction", s.clip / m});
  metrics.push_back({"train/loss", s.last_loss});
  metrics.push_back({"train/explained_variance", ev});
  metrics.push_back({"train/n_updates", static_cast<double>(n_updates)});
  metrics.push_back({"train/clip_range", plan.clip_range});
  if (cfg.clip_range_vf > 0) metrics.push_back({"train/clip_range_vf", cfg.clip_range_vf});
  metrics.push_back({"train/learning_rate", plan.learning_rate});
  if (plan.kl_coef > 0) {
    metrics.push_back({"train/kl_to_source", s.kl_source / m});
    metrics.push_back({"train/kl_coef", plan.kl_coef});
  }
}

}  // namespace

UpdatePlan plan_update(const Config& cfg, const LearnerState& state, double progress_remaining) {
  const TransferOptions& tr = state.transfer;
  const auto& tensors = state.policy->tensors();
  UpdatePlan plan;
  plan.learning_rate =
      state.transferred && tr.learning_rate > 0 ? tr.learning_rate : cfg.learning_rate;
  if (cfg.lr_schedule == Schedule::Linear) plan.learning_rate *= progress_remaining;
  plan.clip_range = cfg.clip_range_schedule == Schedule::Linear
                        ? cfg.clip_range * progress_remaining
                        : cfg.clip_range;
  plan.frozen.assign(tensors.size(), 0);
  if (!state.transferred) return plan;
  const uint64_t since = state.updates_since_transfer;
  const bool trunk_frozen = since < static_cast<uint64_t>(tr.freeze_trunk_updates);
  const bool actor_frozen = since < static_cast<uint64_t>(tr.critic_warmup_updates);
  for (size_t k = 0; k < tensors.size(); ++k) {
    const Role role = tensors[k].role;
    const bool trunk =
        role == Role::ActorTrunk || role == Role::CriticTrunk || role == Role::SharedTrunk;
    plan.frozen[k] =
        (trunk_frozen && trunk) || (actor_frozen && state.policy->actor_uses(role)) ? 1 : 0;
  }
  if (state.source && tr.kl_to_source > 0)
    plan.kl_coef = tr.kl_to_source * std::pow(tr.kl_decay, static_cast<double>(since));
  return plan;
}

void update(const Config& cfg, const UpdatePlan& plan, RolloutBuffer& r, LearnerState& state,
            Buffer<float>& grad, double& flops, std::vector<Metric>& metrics) {
  ActorCritic<float>& net = *state.policy;
  const bool with_source = plan.kl_coef > 0;
  if (with_source) source_log_probs(*state.source, r);
  LossConfig lc;
  lc.clip_range = plan.clip_range;
  lc.clip_range_vf = cfg.clip_range_vf;
  lc.ent_coef = cfg.ent_coef;
  lc.vf_coef = cfg.vf_coef;
  lc.kl_coef = plan.kl_coef;
  lc.normalize_advantage = cfg.normalize_advantage;
  const FlopCount flop_count(net.arch());

  const size_t n = r.used, bs = static_cast<size_t>(cfg.batch_size);
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t{0});
  Batch<float> x;
  Forward<float> f;
  OutputGrad<float> g;
  MinibatchCopy copy;
  LossSums sums;
  bool continue_training = true;
  for (int64_t epoch = 0; epoch < cfg.n_epochs && continue_training; ++epoch) {
    for (size_t k = n - 1; k > 0; --k)
      std::swap(order[k], order[static_cast<size_t>(state.rng() % (k + 1))]);
    sums.approx_kl_epoch = 0;
    sums.epoch_minibatches = 0;
    for (size_t first = 0; first < n; first += bs) {
      const size_t last = std::min(n, first + bs);
      r.gather(order, first, last, x);
      const Minibatch<float> mb = copy.take(r, order, first, last, with_source);
      net.forward(x, f);
      const LossStats st = ppo_loss(f, mb, lc, g);
      flops += flop_count.of(x);
      sums.add(st);
      if (cfg.target_kl > 0 && st.approx_kl > 1.5 * cfg.target_kl) {
        continue_training = false;  // SB3 stops before this minibatch's step
        break;
      }
      sums.last_loss = st.loss;
      std::fill(grad.begin(), grad.end(), 0.f);
      net.backward(x, f, g, grad);
      adam_step(net, grad, state.adam, plan.learning_rate, cfg.max_grad_norm, plan.frozen);
    }
    ++state.n_updates;
  }
  append_metrics(cfg, plan, sums, explained_variance(r), state.n_updates, metrics);
}

}  // namespace lithe::ppo
