// Training callbacks across the boundary: the host's C++ callbacks as C ones (CCallbacks) and
// back inside the learner plugin (CallbacksProxy).
#include <exception>
#include <string>

#include "lithe/sdk/detail/proxy.h"
#include "sizes.h"

namespace lithe::bridge {

lithe_train_callbacks CCallbacks::get() {
  return {this, &CCallbacks::on_episode, &CCallbacks::on_update};
}

void CCallbacks::rethrow_if_failed() const {
  if (error_) std::rethrow_exception(error_);
}

int32_t CCallbacks::on_episode(void* ctx, const lithe_episode_summary* e) {
  auto* c = static_cast<CCallbacks*>(ctx);
  if (c->error_) return 1;
  try {
    if (e == nullptr) throw InvalidArgument("the learner reported a null episode summary");
    check_struct_size("the learner's episode summary", e->struct_size,
                      sizeof(lithe_episode_summary));
    EpisodeSummary& s = c->episode_;
    s.env_index = e->env_index;
    s.episode = e->episode;
    s.total_steps = e->total_steps;
    s.reward = e->reward;
    s.length = e->length;
    s.success = e->success != 0;
    s.truncated = e->truncated != 0;
    s.invalid_actions = e->invalid_actions;
    s.subgoals_satisfied = e->subgoals_satisfied;
    s.subgoals_total = e->subgoals_total;
    s.metrics.clear();
    for (uint64_t i = 0; e->metrics && i < e->n_metrics; ++i)
      s.metrics.push_back(Metric{e->metrics[i].key ? e->metrics[i].key : "", e->metrics[i].value});
    return c->callbacks_->on_episode(s) ? 0 : 1;
  } catch (...) {
    c->error_ = std::current_exception();
    return 1;
  }
}

void CCallbacks::on_update(void* ctx, const lithe_metric* m, uint64_t n) {
  auto* c = static_cast<CCallbacks*>(ctx);
  if (c->error_) return;
  try {
    c->metrics_.clear();
    for (uint64_t i = 0; m && i < n; ++i)
      c->metrics_.push_back(Metric{m[i].key ? m[i].key : "", m[i].value});
    c->callbacks_->on_update(c->metrics_);
  } catch (...) {
    c->error_ = std::current_exception();
  }
}

bool CallbacksProxy::on_episode(const EpisodeSummary& e) {
  if (c_.on_episode == nullptr) return true;
  std::vector<lithe_metric> metrics;
  for (const auto& m : e.metrics) metrics.push_back(lithe_metric{m.key.c_str(), m.value});
  lithe_episode_summary s{};
  s.struct_size = sizeof(s);
  s.env_index = e.env_index;
  s.episode = e.episode;
  s.total_steps = e.total_steps;
  s.reward = e.reward;
  s.length = e.length;
  s.success = e.success ? 1 : 0;
  s.truncated = e.truncated ? 1 : 0;
  s.invalid_actions = e.invalid_actions;
  s.subgoals_satisfied = e.subgoals_satisfied;
  s.subgoals_total = e.subgoals_total;
  s.metrics = metrics.data();
  s.n_metrics = metrics.size();
  return c_.on_episode(c_.ctx, &s) == 0;
}

void CallbacksProxy::on_update(const std::vector<Metric>& metrics) {
  if (c_.on_update == nullptr) return;
  std::vector<lithe_metric> c;
  c.reserve(metrics.size());
  for (const auto& m : metrics) c.push_back(lithe_metric{m.key.c_str(), m.value});
  c_.on_update(c_.ctx, c.data(), c.size());
}

}  // namespace lithe::bridge
