#include "bench_loop.h"

#include <time.h>

#include <chrono>
#include <memory>
#include <vector>

namespace lithe::runner {

namespace {
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
}  // namespace

ActionSource random_actions(const Spaces& s, uint64_t seed) {
  auto state = std::make_shared<uint64_t>(seed * 0x9E3779B97F4A7C15ull + 1);
  auto executable = std::make_shared<std::vector<int32_t>>();
  return [s, state, executable](const StepResult& r) -> lithe::Action {
    auto next = [&] {  // splitmix64: cheap next to a simulator step
      uint64_t z = (*state += 0x9E3779B97F4A7C15ull);
      z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
      z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
      return z ^ (z >> 31);
    };
    const uint64_t x = next();
    if (x & 1u) {
      executable->clear();
      const auto& mask = r.info.action_mask;
      for (size_t i = 0; i < mask.size(); ++i)
        if (mask[i]) executable->push_back(static_cast<int32_t>(i));
      if (!executable->empty()) return s.unflat((*executable)[(x >> 1) % executable->size()]);
    }
    return s.unflat(static_cast<int32_t>((x >> 1) % static_cast<uint64_t>(s.n_actions())));
  };
}

Measured measure(Simulator& sim, const ActionSource& next, uint64_t steps, uint64_t seed,
                 uint32_t parts) {
  Measured m;
  const double cpu_start = thread_cpu_seconds();
  const auto start = std::chrono::steady_clock::now();
  const StepResult* r = &sim.reset(seed, {}, parts);
  for (; m.steps < steps; ++m.steps) {
    if (r->terminated || r->truncated) {
      ++m.episodes;
      r = &sim.reset(seed + m.episodes, {}, parts);
    }
    r = &sim.step(next(*r), parts);
    m.executable += r->info.action_executable ? 1 : 0;
  }
  m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  m.cpu_seconds = thread_cpu_seconds() - cpu_start;
  return m;
}

}  // namespace lithe::runner
