// The plugin registries: one per kind, keyed by short_name, filled by scanning folders.
#ifndef LITHE_HOST_REGISTRY_H_
#define LITHE_HOST_REGISTRY_H_

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "lithe/host/library.h"
#include "lithe/sdk/activity.h"
#include "lithe/sdk/encoder.h"
#include "lithe/sdk/learner.h"
#include "lithe/sdk/params.h"
#include "lithe/sdk/simulator.h"

namespace lithe {
class EncodingStore;  // lithe/sdk/encoder_cache.h
}  // namespace lithe

namespace lithe::host {

// The folder of in-tree plugins relative to the running executable (bin/../lib/lithe/plugins).
std::filesystem::path builtin_plugin_dir();
// Search order: the built-in folder (`builtin`: the one beside the running executable unless
// the caller, e.g. the Python module, lives elsewhere), then `extra` (e.g. --plugin-path), then
// the folders in LITHE_PLUGIN_PATH (colon-separated).
std::vector<std::filesystem::path> plugin_search_path(
    const std::vector<std::filesystem::path>& extra = {},
    const std::filesystem::path& builtin = builtin_plugin_dir());

// Unknown plugin name; the message lists the valid names with a "did you mean", and says so
// when the name belongs to a plugin of another kind (`other`, e.g. "encoder 'hashing'").
class UnknownPlugin : public Error {
 public:
  UnknownPlugin(Kind kind, const std::string& name, const std::vector<std::string>& known,
                const std::string& other = "");
};

class Registry {
 public:
  Registry();
  struct Problem {
    std::filesystem::path path;
    std::string message;
  };

  // Loads every lib*.so in each folder (not recursive). A library that fails its checks is
  // recorded in problems() and skipped; a second plugin with the same kind and short_name
  // throws LoadError naming both libraries.
  void scan(const std::vector<std::filesystem::path>& folders);
  // Adds one loaded library (same duplicate rule).
  void add(std::shared_ptr<PluginLibrary> library);

  // The plugin, or UnknownPlugin listing what there is.
  const PluginLibrary& get(Kind kind, std::string_view name) const;
  const PluginLibrary* find(Kind kind, std::string_view name) const;
  std::vector<std::string> names(Kind kind) const;                       // sorted
  std::vector<std::shared_ptr<PluginLibrary>> plugins(Kind kind) const;  // sorted by name
  const std::vector<Problem>& problems() const { return problems_; }

  // Instances. `params` are checked against the plugin's specification (unknown names, types,
  // bounds, choices; InvalidArgument naming the plugin and the valid choices) and completed
  // with defaults. Every instance keeps its library loaded for as long as it lives, so it may
  // outlive the registry. There is no raw C handle on offer: one would not keep its library
  // loaded (a learner gets a proxy's own handle through the bridge, which does).
  std::unique_ptr<Simulator> make_simulator(std::string_view name, const Params& params,
                                            const ActivityData& activity) const;
  std::unique_ptr<Activity> make_activity(std::string_view name, const Params& params) const;
  std::vector<std::string> list_activities(std::string_view name, const Params& params) const;
  // Encoders with a cache (cache_size > 0) made for the same plugin, parameters and content of
  // the files their parameters name share one EncodingStore (lithe/sdk/encoder_cache.h) for as
  // long as this registry lives: a study's runs encode a state text once between them.
  std::unique_ptr<Encoder> make_encoder(std::string_view name, const Params& params) const;
  std::unique_ptr<Learner> make_learner(std::string_view name, const Params& params) const;

 private:
  std::shared_ptr<PluginLibrary> lookup(Kind kind, std::string_view name) const;
  struct EncodingStores;  // the shared encoder caches, by configuration
  std::shared_ptr<EncodingStore> encoding_store(const PluginLibrary& lib, const Params& full,
                                                size_t dim) const;

  std::map<std::pair<Kind, std::string>, std::shared_ptr<PluginLibrary>> plugins_;
  std::shared_ptr<EncodingStores> stores_;
  std::vector<Problem> problems_;
};

}  // namespace lithe::host

#endif  // LITHE_HOST_REGISTRY_H_
