// PPO's loss on one minibatch as SB3 computes it (clipped surrogate, optionally clipped value
// loss, entropy bonus) plus the transfer option's KL penalty towards a source policy, with its
// exact gradient with respect to the network's outputs. The action distribution is two
// categoricals (primitive, object), optionally masked: log-probability and entropy are sums; or,
// with a joint head (no object logits), one categorical over every (primitive, object) pair.
#ifndef LITHE_PLUGINS_LEARNER_PPO_LOSS_H_
#define LITHE_PLUGINS_LEARNER_PPO_LOSS_H_

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "policy.h"

namespace lithe::ppo {

// Log-probabilities of one categorical column (masked entries: -inf, probability 0). Returns
// the entropy. A mask that allows nothing is ignored (every entry allowed).
template <class T, class Col>
T log_softmax(const Col& z, const uint8_t* mask, T* logp) {
  const auto n = z.size();
  bool any = false;
  if (mask)
    for (Eigen::Index j = 0; j < n; ++j) any = any || mask[j];
  if (!any) mask = nullptr;
  T mx = -std::numeric_limits<T>::infinity();
  for (Eigen::Index j = 0; j < n; ++j)
    if (!mask || mask[j]) mx = std::max(mx, z(j));
  T sum = 0;
  for (Eigen::Index j = 0; j < n; ++j)
    if (!mask || mask[j]) sum += std::exp(z(j) - mx);
  const T lse = mx + std::log(sum);
  T entropy = 0;
  for (Eigen::Index j = 0; j < n; ++j) {
    if (mask && !mask[j]) {
      logp[j] = -std::numeric_limits<T>::infinity();
      continue;
    }
    logp[j] = z(j) - lse;
    entropy -= std::exp(logp[j]) * logp[j];
  }
  return entropy;
}

template <class T>
struct Minibatch {
  Eigen::Index size = 0;
  const int32_t* primitive = nullptr;  // joint head: the pair's index p * n_objects + o
  const int32_t* object = nullptr;     // unused with a joint head
  const T* old_log_prob = nullptr;
  const T* advantage = nullptr;  // raw; normalised here when asked
  const T* returns = nullptr;
  const T* old_value = nullptr;
  const uint8_t* primitive_mask = nullptr;  // size x first head (n_primitives or pairs), or null
  const uint8_t* object_mask = nullptr;     // size x n_objects (for the taken primitive), or null
  const T* source_primitive_log_prob = nullptr;  // size x n_primitives, or null
};

struct LossConfig {
  double clip_range = 0.2;
  double clip_range_vf = 0.0;  // <= 0: no value clipping
  double ent_coef = 0.0;
  double vf_coef = 0.5;
  double kl_coef = 0.0;  // weight of KL(source || policy) on the primitive head
  bool normalize_advantage = true;
};

struct LossStats {
  double loss = 0, policy_gradient = 0, value = 0, entropy = 0, approx_kl = 0, clip_fraction = 0,
         kl_to_source = 0;
};

// Loss of the minibatch from the forward outputs; fills g with d(loss)/d(outputs).
template <class T>
LossStats ppo_loss(const Forward<T>& f, const Minibatch<T>& mb, const LossConfig& cfg,
                   OutputGrad<T>& g) {
  const Eigen::Index B = mb.size, np = f.primitive_logits.rows(), no = f.object_logits.rows();
  const bool joint = no == 0;
  g.primitive_logits.setZero(np, B);
  g.object_logits.setZero(no, B);
  g.value.setZero(1, B);
  Buffer<T> adv(mb.advantage, mb.advantage + B);
  if (cfg.normalize_advantage && B > 1) {
    double mean = 0, var = 0;
    for (T a : adv) mean += a;
    mean /= static_cast<double>(B);
    for (T a : adv) var += (a - mean) * (a - mean);
    const double sd = std::sqrt(var / static_cast<double>(B - 1));  // torch's unbiased std
    for (T& a : adv) a = static_cast<T>((a - mean) / (sd + 1e-8));
  }
  Buffer<T> lp(static_cast<size_t>(np)), lo(static_cast<size_t>(no)), raw(static_cast<size_t>(np));
  LossStats s;
  const T inv_b = T(1) / static_cast<T>(B);
  const T clip = static_cast<T>(cfg.clip_range);
  for (Eigen::Index b = 0; b < B; ++b) {
    const uint8_t* pm = mb.primitive_mask ? mb.primitive_mask + b * np : nullptr;
    const uint8_t* om = mb.object_mask ? mb.object_mask + b * no : nullptr;
    const T hp = log_softmax<T>(f.primitive_logits.col(b), pm, lp.data());
    const T ho = joint ? T(0) : log_softmax<T>(f.object_logits.col(b), om, lo.data());
    const int32_t ap = mb.primitive[b], ao = joint ? 0 : mb.object[b];
    const T logp = lp[static_cast<size_t>(ap)] + (joint ? T(0) : lo[static_cast<size_t>(ao)]);
    const T log_ratio = logp - mb.old_log_prob[b];
    const T ratio = std::exp(log_ratio);
    const T a = adv[static_cast<size_t>(b)];
    const T clipped = std::clamp(ratio, T(1) - clip, T(1) + clip);
    const T surr1 = a * ratio, surr2 = a * clipped;
    s.policy_gradient += -std::min(surr1, surr2);
    s.clip_fraction += std::abs(ratio - T(1)) > clip ? 1.0 : 0.0;
    s.approx_kl += (ratio - T(1)) - log_ratio;
    s.entropy += hp + ho;
    // d(-min(surr1, surr2))/d(logp): the unclipped branch carries the gradient.
    const T d_logp = surr1 <= surr2 ? -a * ratio * inv_b : T(0);
    // entropy term: loss += ent_coef * (-(hp + ho)) / B; dH/dz_j = -p_j (log p_j + H).
    const T d_ent = static_cast<T>(cfg.ent_coef) * inv_b;
    auto head = [&](const Buffer<T>& l, T h, int32_t taken, auto col) {
      for (Eigen::Index j = 0; j < col.size(); ++j) {
        if (std::isinf(l[static_cast<size_t>(j)])) continue;
        const T p = std::exp(l[static_cast<size_t>(j)]);
        col(j) +=
            d_logp * ((j == taken ? T(1) : T(0)) - p) + d_ent * p * (l[static_cast<size_t>(j)] + h);
      }
    };
    head(lp, hp, ap, g.primitive_logits.col(b));
    if (!joint) head(lo, ho, ao, g.object_logits.col(b));
    if (mb.source_primitive_log_prob && cfg.kl_coef > 0) {
      // KL(source || policy) over the unmasked primitive distributions, so a mask never makes
      // it infinite. dKL/dz_j = p_j - q_j.
      log_softmax<T>(f.primitive_logits.col(b), nullptr, raw.data());
      const T* q = mb.source_primitive_log_prob + b * np;
      const T d_kl = static_cast<T>(cfg.kl_coef) * inv_b;
      for (Eigen::Index j = 0; j < np; ++j) {
        const T qj = std::exp(q[j]);
        s.kl_to_source += qj * (q[j] - raw[static_cast<size_t>(j)]);
        g.primitive_logits(j, b) += d_kl * (std::exp(raw[static_cast<size_t>(j)]) - qj);
      }
    }
    // value loss: MSE to the returns, the prediction optionally clipped around the old value
    T v = f.value(b), dv_dpred = T(1);
    if (cfg.clip_range_vf > 0) {
      const T c = static_cast<T>(cfg.clip_range_vf), delta = v - mb.old_value[b];
      if (delta > c || delta < -c) dv_dpred = T(0);
      v = mb.old_value[b] + std::clamp(delta, -c, c);
    }
    const T err = v - mb.returns[b];
    s.value += err * err;
    g.value(b) = static_cast<T>(cfg.vf_coef) * T(2) * err * inv_b * dv_dpred;
  }
  const double n = static_cast<double>(B);
  s.policy_gradient /= n;
  s.value /= n;
  s.entropy /= n;
  s.approx_kl /= n;
  s.clip_fraction /= n;
  s.kl_to_source /= n;
  s.loss = s.policy_gradient - cfg.ent_coef * s.entropy + cfg.vf_coef * s.value +
           cfg.kl_coef * s.kl_to_source;
  return s;
}

}  // namespace lithe::ppo

#endif  // LITHE_PLUGINS_LEARNER_PPO_LOSS_H_
