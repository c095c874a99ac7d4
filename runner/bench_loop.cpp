#include "lithe/runner/bench_loop.h"

#include <algorithm>
#include <chrono>
#include <memory>
#include <optional>
#include <vector>

#include "lithe/sdk/cpu_clock.h"
#include "lithe/sdk/random.h"
#include "lithe/world/planner.h"

namespace lithe::runner {

ActionSource random_actions(const Spaces& s, uint64_t seed) {
  auto state = std::make_shared<uint64_t>(seed * kSplitmix64Gamma + 1);
  auto executable = std::make_shared<std::vector<int32_t>>();
  return [s, state, executable](const StepResult& r) -> lithe::Action {
    const uint64_t x = splitmix64_next(*state);  // cheap next to a simulator step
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

ActionSource plan_actions(const Spaces& s, std::vector<std::vector<lithe::Action>> plans,
                          uint64_t seed) {
  struct Replay {
    std::vector<std::vector<lithe::Action>> plans;
    size_t episode = 0;  // the episode's plan
    bool started = false;
    std::optional<world::PlanFollower> follow;  // empty once the episode left its plan
  };
  auto st = std::make_shared<Replay>();
  st->plans = std::move(plans);
  ActionSource fallback = random_actions(s, seed);
  return [st, fallback](const StepResult& r) -> lithe::Action {
    Replay& p = *st;
    if (r.info.episode_step == 0 && !p.plans.empty()) {  // a reset: the next episode's plan
      if (p.started) ++p.episode;
      p.started = true;
      p.follow.emplace(p.plans[p.episode % p.plans.size()]);
    }
    if (p.follow) {
      if (const std::optional<lithe::Action> a = p.follow->next(r)) return *a;
      p.follow.reset();
    }
    return fallback(r);
  };
}

Measured measure(Simulator& sim, const ActionSource& next, uint64_t steps, uint64_t seed,
                 uint32_t parts, uint64_t seed_cycle) {
  Measured m;
  const double cpu_start = thread_cpu_seconds();
  const auto start = std::chrono::steady_clock::now();
  const StepResult* r = &sim.reset(seed, {}, parts);
  for (; m.steps < steps; ++m.steps) {
    if (r->terminated || r->truncated) {
      ++m.episodes;
      r = &sim.reset(seed + (seed_cycle ? m.episodes % seed_cycle : m.episodes), {}, parts);
    }
    const lithe::Action a = next(*r);
    // Only placements are timed: a clock read costs a few percent of a symbolic step.
    const bool place =
        a.primitive == LITHE_PRIM_PLACE_ON_TOP || a.primitive == LITHE_PRIM_PLACE_INSIDE;
    const auto t0 =
        place ? std::chrono::steady_clock::now() : std::chrono::steady_clock::time_point{};
    r = &sim.step(a, parts);
    if (place && r->info.action_executable)
      m.place_seconds.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    m.executable += r->info.action_executable ? 1 : 0;
  }
  m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  m.cpu_seconds = thread_cpu_seconds() - cpu_start;
  return m;
}

Distribution distribution(std::vector<double> v) {
  Distribution d;
  d.count = v.size();
  if (v.empty()) return d;
  std::sort(v.begin(), v.end());
  for (double x : v) d.mean += x;
  d.mean /= static_cast<double>(v.size());
  auto at = [&](double q) {
    return v[std::min(v.size() - 1, static_cast<size_t>(q * static_cast<double>(v.size())))];
  };
  d.p50 = at(0.5);
  d.p90 = at(0.9);
  d.p99 = at(0.99);
  d.max = v.back();
  return d;
}

}  // namespace lithe::runner
