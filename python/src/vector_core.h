// n environments stepped together on a fixed set of threads (the caller's thread takes the
// first share), results written into batched buffers the binding hands to numpy. Gymnasium
// 0.29's same-step autoreset: an environment whose episode ended is reset in the same step,
// the buffers hold its new first observation and `final_*` what the episode ended with.
// Every environment is independent and seeded by itself, so the results do not depend on the
// number of threads.
#ifndef LITHE_PYTHON_VECTOR_CORE_H_
#define LITHE_PYTHON_VECTOR_CORE_H_

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "env_core.h"

namespace lithe::python {

// The batched results of one reset or step, row i for environment i.
struct Batch {
  size_t n = 0, dim = 0, n_actions = 0;
  std::vector<float> obs;      // n x dim (with an encoder)
  std::vector<double> reward;  // n
  std::vector<uint8_t> terminated, truncated, executable, succeeded, success;  // n
  std::vector<int32_t> subgoals_satisfied, subgoals_total, episode_step;       // n
  std::vector<uint8_t> mask;                                                   // n x n_actions
  std::vector<uint8_t> ended;            // n: the episode ended in this step (autoreset)
  std::vector<StepResult> final_result;  // n: the last step of an ended episode
  std::vector<float> final_obs;          // n x dim: its vector
};

class ThreadPool {
 public:
  explicit ThreadPool(size_t threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;
  size_t size() const { return workers_.size() + 1; }
  // Runs f(i) for i in [0, n), in contiguous shares, one per thread; returns when all ran.
  // The first exception (lowest i) is rethrown; the other items still ran.
  void run(size_t n, const std::function<void(size_t)>& f);

 private:
  void work(size_t share);
  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(size_t)>* job_ = nullptr;
  size_t n_ = 0, generation_ = 0, pending_ = 0;
  bool stop_ = false;
  std::vector<std::exception_ptr> errors_;
  void share(size_t share);
};

class VectorCore {
 public:
  VectorCore(const std::vector<EnvConfig>& configs, size_t threads);

  size_t size() const { return envs_.size(); }
  EnvCore& env(size_t i) { return *envs_[i]; }
  const Batch& batch() const { return batch_; }
  size_t threads() const { return pool_.size(); }

  void reset(const std::vector<std::optional<uint64_t>>& seeds, const Params& options);
  // actions: n (primitive, object) pairs, checked by the caller against the space.
  void step(const std::vector<Action>& actions);

 private:
  void record(size_t i, const StepResult& r, float* obs_row);
  std::vector<std::unique_ptr<EnvCore>> envs_;
  ThreadPool pool_;
  Batch batch_;
};

}  // namespace lithe::python

#endif  // LITHE_PYTHON_VECTOR_CORE_H_
