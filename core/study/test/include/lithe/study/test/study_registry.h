// The plugins the study tests run on, scanned once per test program, and specs read from YAML
// text against them. Needs LITHE_PLUGIN_DIR (every lithe_add_test has it); the fixture registry
// also LITHE_FIXTURE_DIR.
#ifndef LITHE_TESTS_STUDY_STUDY_REGISTRY_H_
#define LITHE_TESTS_STUDY_STUDY_REGISTRY_H_

#include <filesystem>
#include <string>

#include "lithe/host/registry.h"
#include "lithe/host/yaml_params.h"
#include "lithe/study/spec.h"

namespace lithe::test {

// The built plugins.
inline const host::Registry& plugin_registry() {
  static const host::Registry reg = [] {
    host::Registry r;
    r.scan({LITHE_PLUGIN_DIR});
    return r;
  }();
  return reg;
}

#ifdef LITHE_FIXTURE_DIR
// The built plugins and the `flaky` learner (tests/fixtures: it fails on purpose at a seed).
inline const host::Registry& fixture_registry() {
  static const host::Registry reg = [] {
    host::Registry r;
    r.scan({LITHE_PLUGIN_DIR, std::filesystem::path(LITHE_FIXTURE_DIR) / "flaky_learner"});
    return r;
  }();
  return reg;
}
#endif

// A spec from YAML text, errors naming `file`.
inline study::Spec spec_from_yaml(const std::string& yaml, const std::string& file,
                                  const host::Registry& registry) {
  return study::load_spec(host::load_yaml_string(yaml, file), registry);
}

}  // namespace lithe::test

#endif  // LITHE_TESTS_STUDY_STUDY_REGISTRY_H_
