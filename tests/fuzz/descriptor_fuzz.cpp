// libFuzzer target: a fuzzed plugin descriptor through the loader's checks
// (PluginLibrary::check_descriptor, the checks open() runs after loading). A refusal is a
// LoadError; anything else (another exception, a crash, a sanitizer report) is a finding.
// Found inputs go to tests/fuzz/descriptor_seeds/regression_<what>, which
// core/host/test/descriptor_replay_test.cpp replays.
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "descriptor_input.h"
#include "lithe/host/library.h"
#include "lithe/host/spec_error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  lithe::fuzz::FuzzedDescriptor f;
  lithe::fuzz::decode(data, size, f);
  try {
    auto lib = lithe::host::PluginLibrary::check_descriptor(&f.d, "fuzzed.so");
    (void)lib->label();
  } catch (const lithe::host::LoadError&) {
    // A refusal, as it should be for most inputs.
  } catch (const std::exception& e) {
    std::fprintf(stderr, "not a LoadError: %s\n", e.what());
    std::abort();
  }
  return 0;
}
