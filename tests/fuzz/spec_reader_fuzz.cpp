// libFuzzer target for the experiment-spec reader: YAML text plus --set overrides, read against
// the registry of the built-in plugins (scripts/fuzz.sh runs it). The input is the YAML, then
// optionally a NUL byte and --set arguments separated by NUL bytes. Any input must either be
// read or refused with a lithe error (SpecError, UnknownPlugin, InvalidArgument, ...); anything
// else escaping (a bare YAML or JSON exception, a crash, a sanitizer report, a stack overflow)
// is a finding.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "lithe/host/registry.h"
#include "lithe/host/yaml_params.h"
#include "lithe/sdk/error.h"
#include "lithe/study/spec.h"

namespace {

const lithe::host::Registry& registry() {
  static const lithe::host::Registry reg = [] {
    lithe::host::Registry r;
    r.scan({lithe::host::builtin_plugin_dir()});
    return r;
  }();
  return reg;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const size_t nul = input.find('\0');
  const std::string yaml(input.substr(0, nul));
  std::vector<std::string> sets;
  if (nul != std::string_view::npos) {
    std::string_view rest = input.substr(nul + 1);
    while (!rest.empty()) {
      const size_t end = rest.find('\0');
      sets.emplace_back(rest.substr(0, end));
      rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 1);
    }
  }
  try {
    lithe::host::YamlDoc doc = lithe::host::load_yaml_string(yaml, "fuzz.yaml");
    lithe::study::apply_overrides(doc, sets);
    const lithe::study::Spec spec = lithe::study::load_spec(doc, registry());
    (void)lithe::study::resolved_spec(spec, registry());
  } catch (const lithe::Error&) {
  }
  return 0;
}
