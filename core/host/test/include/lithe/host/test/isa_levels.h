// The x86-64 levels of LITHE_ISA_LEVELS this CPU runs, asked independently of the ISA trampoline's
// own feature lists, for tests that load a plugin's ISA variants one by one (LITHE_ISA).
#ifndef LITHE_HOST_TEST_ISA_LEVELS_H_
#define LITHE_HOST_TEST_ISA_LEVELS_H_

#include <string>
#include <vector>

namespace lithe::host::test {

inline std::vector<std::string> runnable_isa_levels() {
  __builtin_cpu_init();
  std::vector<std::string> levels = {"x86-64"};
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma"))
    levels.push_back("x86-64-v3");
  if (levels.size() == 2 && __builtin_cpu_supports("avx512f") &&
      __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512vl") &&
      __builtin_cpu_supports("avx512dq"))
    levels.push_back("x86-64-v4");
  return levels;
}

}  // namespace lithe::host::test

#endif  // LITHE_HOST_TEST_ISA_LEVELS_H_
