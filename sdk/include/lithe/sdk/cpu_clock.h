// lithe SDK: CPU-time clocks. On a shared machine the CPU time a thread or process used is the
// fair measure of how fast code runs (wall time counts the neighbours' work too); the bench
// commands and the ppo learner's rollout/update timings read these.
#ifndef LITHE_SDK_CPU_CLOCK_H_
#define LITHE_SDK_CPU_CLOCK_H_

#include <time.h>

namespace lithe {

namespace detail {
inline double cpu_clock_seconds(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
}  // namespace detail

// CPU seconds used so far by the calling thread.
inline double thread_cpu_seconds() { return detail::cpu_clock_seconds(CLOCK_THREAD_CPUTIME_ID); }
// CPU seconds used so far by every thread of the process.
inline double process_cpu_seconds() { return detail::cpu_clock_seconds(CLOCK_PROCESS_CPUTIME_ID); }

}  // namespace lithe

#endif  // LITHE_SDK_CPU_CLOCK_H_
