#include "vector_core.h"

#include <algorithm>

namespace lithe::python {

ThreadPool::ThreadPool(size_t threads) {
  for (size_t t = 1; t < std::max<size_t>(threads, 1); ++t)
    workers_.emplace_back([this, t] { work(t); });
}

ThreadPool::~ThreadPool() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (auto& w : workers_) w.join();
}

void ThreadPool::share(size_t s) {
  const size_t shares = size();
  const size_t begin = n_ * s / shares, end = n_ * (s + 1) / shares;
  for (size_t i = begin; i < end; ++i) {
    try {
      (*job_)(i);
    } catch (...) {
      errors_[i] = std::current_exception();
    }
  }
}

void ThreadPool::work(size_t s) {
  size_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    share(s);
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      --pending_;
    }
    done_.notify_one();
  }
}

void ThreadPool::run(size_t n, const std::function<void(size_t)>& f) {
  errors_.assign(n, nullptr);
  job_ = &f;
  n_ = n;
  if (!workers_.empty()) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      pending_ = workers_.size();
      ++generation_;
    }
    start_.notify_all();
  }
  share(0);
  if (!workers_.empty()) {
    std::unique_lock<std::mutex> lock(mutex_);
    done_.wait(lock, [&] { return pending_ == 0; });
  }
  for (const auto& e : errors_)
    if (e) std::rethrow_exception(e);
}

VectorCore::VectorCore(const std::vector<EnvConfig>& configs, size_t threads)
    : pool_(std::min(threads, configs.size())) {
  envs_.resize(configs.size());
  // Made in parallel too: a simbody scene takes a while to build.
  pool_.run(configs.size(), [&](size_t i) { envs_[i] = std::make_unique<EnvCore>(configs[i]); });
  Batch& b = batch_;
  b.n = envs_.size();
  b.dim = envs_.empty() ? 0 : envs_[0]->obs_dim();
  b.n_actions = envs_.empty() ? 0 : static_cast<size_t>(envs_[0]->spaces().n_actions());
  b.obs.assign(b.n * b.dim, 0.0f);
  b.final_obs.assign(b.n * b.dim, 0.0f);
  b.reward.assign(b.n, 0.0);
  for (auto* v : {&b.terminated, &b.truncated, &b.executable, &b.succeeded, &b.success, &b.ended})
    v->assign(b.n, 0);
  for (auto* v : {&b.subgoals_satisfied, &b.subgoals_total, &b.episode_step}) v->assign(b.n, 0);
  b.mask.assign(b.n * b.n_actions, 0);
  b.final_result.resize(b.n);
}

void VectorCore::record(size_t i, const StepResult& r, float* obs_row) {
  Batch& b = batch_;
  b.reward[i] = r.reward;
  b.terminated[i] = r.terminated;
  b.truncated[i] = r.truncated;
  b.executable[i] = r.info.action_executable;
  b.succeeded[i] = r.info.action_succeeded;
  b.success[i] = r.info.success;
  b.subgoals_satisfied[i] = r.info.subgoals_satisfied;
  b.subgoals_total[i] = r.info.subgoals_total;
  b.episode_step[i] = r.info.episode_step;
  uint8_t* mask = b.mask.data() + i * b.n_actions;
  if (r.info.action_mask.size() == b.n_actions)
    std::copy(r.info.action_mask.begin(), r.info.action_mask.end(), mask);
  else
    std::fill(mask, mask + b.n_actions, uint8_t{0});
  if (b.dim > 0) envs_[i]->encode(obs_row);
}

void VectorCore::reset(const std::vector<std::optional<uint64_t>>& seeds, const Params& options) {
  pool_.run(size(), [&](size_t i) {
    batch_.ended[i] = 0;
    record(i, envs_[i]->reset(seeds[i], options), batch_.obs.data() + i * batch_.dim);
  });
}

void VectorCore::step(const std::vector<Action>& actions) {
  pool_.run(size(), [&](size_t i) {
    EnvCore& e = *envs_[i];
    const StepResult& r = e.step(actions[i]);
    float* row = batch_.obs.data() + i * batch_.dim;
    batch_.ended[i] = r.terminated || r.truncated;
    if (!batch_.ended[i]) {
      record(i, r, row);
      return;
    }
    // Same-step autoreset: keep what the episode ended with, then start the next one.
    batch_.final_result[i] = r;
    float* final_row = batch_.final_obs.data() + i * batch_.dim;
    if (batch_.dim > 0) e.encode(final_row);
    const double reward = r.reward;
    record(i, e.reset(std::nullopt), row);
    batch_.reward[i] = reward;
    batch_.terminated[i] = batch_.final_result[i].terminated;
    batch_.truncated[i] = batch_.final_result[i].truncated;
  });
}

}  // namespace lithe::python
