/* The loadable face of a plugin built for several x86-64 ISA levels (lithe_add_plugin ...
 * ISA_VARIANTS).
 *
 * Eigen picks its SIMD kernels at compile time (-march), so one portable build runs SSE2 code even
 * on an AVX-512 machine. The plugin is therefore compiled once per level into
 * <plugin folder>/<LITHE_ISA_DIR>/<level>.so, and this small library, which the host loads like any
 * plugin, forwards lithe_plugin_entry to the best variant the CPU runs. Each variant is a whole
 * shared object with hidden symbols, so code compiled for one level never leaks into another (as
 * inline functions would if the levels were mixed in one library).
 *
 * LITHE_ISA=x86-64|x86-64-v3|x86-64-v4 pins a level (benchmarks, reproducing a result across
 * machines); a level this CPU cannot run, or an unknown name, is reported on stderr and the best
 * supported level is used instead. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lithe/sdk/abi.h"

#ifndef LITHE_ISA_DIR
#error "LITHE_ISA_DIR (the variants' folder name) must be defined"
#endif

/* Highest first. The features are the x86-64 psABI levels' defining ones that the compilers'
 * __builtin_cpu_supports knows (clang 14 lacks the level names themselves). */
static const char* const kLevels[] = {"x86-64-v4", "x86-64-v3", "x86-64"};
enum { kLevelCount = 3 };

static int cpu_runs(int level) {
  __builtin_cpu_init();
  switch (level) {
    case 0:
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
             __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx512dq") &&
             __builtin_cpu_supports("avx512vl") && cpu_runs(1);
    case 1:
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
             __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2") &&
             __builtin_cpu_supports("f16c") && __builtin_cpu_supports("movbe") &&
             __builtin_cpu_supports("sse4.2") && __builtin_cpu_supports("popcnt");
    default:
      return 1;
  }
}

static int requested_level(void) {
  const char* want = getenv("LITHE_ISA");
  if (want == NULL || *want == '\0') return -1;
  for (int i = 0; i < kLevelCount; ++i) {
    if (strcmp(want, kLevels[i]) != 0) continue;
    if (cpu_runs(i)) return i;
    fprintf(stderr, "lithe: LITHE_ISA=%s: this CPU cannot run that level; using the best it can\n",
            want);
    return -1;
  }
  fprintf(stderr, "lithe: LITHE_ISA=%s is not a level (valid: x86-64-v4, x86-64-v3, x86-64)\n",
          want);
  return -1;
}

static void* g_variant;
static const lithe_plugin_descriptor* g_descriptor;
static pthread_once_t g_once = PTHREAD_ONCE_INIT;

static void load_variant(void) {
  Dl_info self;
  /* Any address inside this library names its file; a data one, as ISO C has no function to
     object pointer conversion. */
  if (dladdr((const void*)&g_once, &self) == 0 || self.dli_fname == NULL) return;
  const char* slash = strrchr(self.dli_fname, '/');
  size_t dir_len = slash ? (size_t)(slash - self.dli_fname) + 1 : 0;
  int first = requested_level();
  for (int i = first < 0 ? 0 : first; i < kLevelCount; ++i) {
    if (first < 0 && !cpu_runs(i)) continue;
    char path[4096];
    int n = snprintf(path, sizeof path, "%.*s%s/%s.so", (int)dir_len, self.dli_fname, LITHE_ISA_DIR,
                     kLevels[i]);
    if (n < 0 || (size_t)n >= sizeof path) return;
    void* lib = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (lib == NULL) {
      /* A level may be left out of the build (LITHE_ISA_LEVELS); say why only if none loads. */
      if (i == kLevelCount - 1) fprintf(stderr, "lithe: %s\n", dlerror());
      continue;
    }
    /* dlsym's object pointer to a function pointer, the way POSIX's dlsym page does it (ISO C
       has no such cast). */
    void* symbol = dlsym(lib, LITHE_PLUGIN_ENTRY_SYMBOL);
    lithe_plugin_entry_fn entry;
    memcpy(&entry, &symbol, sizeof entry);
    if (entry == NULL) {
      fprintf(stderr, "lithe: %s does not export %s\n", path, LITHE_PLUGIN_ENTRY_SYMBOL);
      dlclose(lib);
      return;
    }
    g_variant = lib;
    g_descriptor = entry();
    return;
  }
}

LITHE_EXPORT const lithe_plugin_descriptor* lithe_plugin_entry(void) {
  pthread_once(&g_once, load_variant);
  return g_descriptor; /* NULL: the host reports that the entry returned no descriptor */
}

/* The host unloads this library only after every instance made through it is gone. */
__attribute__((destructor)) static void unload_variant(void) {
  if (g_variant != NULL) dlclose(g_variant);
}
