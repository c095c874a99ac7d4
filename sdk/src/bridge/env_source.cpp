// The env source: the host makes simulators for a learner plugin on demand (CEnvSource), and
// the learner sees them as C++ simulators (EnvSourceProxy).
#include <algorithm>

#include "lithe/sdk/detail/c_views.h"
#include "lithe/sdk/detail/proxy.h"

namespace lithe::bridge {

struct CEnvSource::Made {
  std::unique_ptr<Simulator> sim;
  // Declared after sim: a borrowed wrapper dies before the simulator it wraps.
  Owned<lithe_simulator_ref> handle;
};

CEnvSource::CEnvSource(EnvSource& envs) : envs_(envs) {}

CEnvSource::~CEnvSource() = default;

lithe_env_source CEnvSource::get() { return {this, &CEnvSource::make, &CEnvSource::release}; }

lithe_status CEnvSource::make(void* ctx, lithe_simulator_ref* out, lithe_error_sink err) {
  return guard(err, [&] {
    auto* self = static_cast<CEnvSource*>(ctx);
    std::unique_ptr<Simulator> sim = self->envs_.make();
    Owned<lithe_simulator_ref> handle = c_handle_of(*sim);
    *out = handle.ref();
    self->made_.push_back(std::make_unique<Made>(Made{std::move(sim), std::move(handle)}));
  });
}

void CEnvSource::release(void* ctx, lithe_simulator_ref sim) {
  auto* self = static_cast<CEnvSource*>(ctx);
  auto it = std::find_if(self->made_.begin(), self->made_.end(),
                         [&](const auto& m) { return m->handle.ref().self == sim.self; });
  if (it != self->made_.end()) self->made_.erase(it);
}

std::unique_ptr<Simulator> EnvSourceProxy::make() {
  lithe_simulator_ref ref{};
  ErrorCollector ec;
  ec.check(source_.make(source_.ctx, &ref, ec.sink()), "environment source");
  const lithe_env_source src = source_;
  return std::make_unique<SimulatorProxy>(
      Owned<lithe_simulator_ref>::released(
          ref, [src](const lithe_simulator_ref& r) { src.release(src.ctx, r); }),
      "simulator");
}

}  // namespace lithe::bridge
