// The plugin descriptor every plugin's entry returns, built once from its info().
#include <cstdio>
#include <exception>

#include "lithe/sdk/bridge.h"
#include "lithe/sdk/plugin.h"

namespace lithe::detail {

const lithe_plugin_descriptor* DescriptorStorage::build(Kind kind, PluginInfo (*info)(),
                                                        const void* api,
                                                        uint64_t api_size) noexcept {
  try {
    info_ = info();
    specs_ = std::make_unique<bridge::CParamSpecs>(info_.params);
    options_ = std::make_unique<bridge::CParamSpecs>(info_.init_from_options);
    descriptor_.abi_version = LITHE_SDK_ABI_VERSION;
    descriptor_.descriptor_size = sizeof(lithe_plugin_descriptor);
    descriptor_.descriptor_align = alignof(lithe_plugin_descriptor);
    descriptor_.kind = static_cast<uint32_t>(kind);
    descriptor_.short_name = info_.short_name.c_str();
    descriptor_.long_name = info_.long_name.c_str();
    descriptor_.version = info_.version.c_str();
    descriptor_.description = info_.description.c_str();
    descriptor_.params = specs_->data();
    descriptor_.n_params = specs_->size();
    descriptor_.api = api;
    descriptor_.api_size = api_size;
    descriptor_.init_from_options = options_->data();
    descriptor_.n_init_from_options = options_->size();
    return &descriptor_;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lithe plugin: building the descriptor failed: %s\n", e.what());
  } catch (...) {
    std::fprintf(stderr, "lithe plugin: building the descriptor failed\n");
  }
  return nullptr;
}

}  // namespace lithe::detail
