#include "lithe/host/registry.h"

#include <algorithm>
#include <boost/dll/runtime_symbol_info.hpp>
#include <cstdlib>
#include <fstream>
#include <mutex>

#include "lithe/host/files.h"
#include "lithe/host/sentence_encoder.h"
#include "lithe/host/spec_error.h"
#include "lithe/sdk/detail/c_views.h"
#include "lithe/sdk/detail/proxy.h"
#include "lithe/sdk/encoder_cache.h"
#include "lithe/sdk/suggest.h"

#ifndef LITHE_PLUGIN_RELDIR
#define LITHE_PLUGIN_RELDIR "../lib/lithe/plugins"
#endif

namespace lithe::host {

namespace fs = std::filesystem;

struct Registry::EncodingStores {
  std::mutex mutex;
  std::map<std::string, std::shared_ptr<EncodingStore>> by_key;
  // path -> (its files' names, sizes and times; its content checksum): the checksum is computed
  // again only when a file changed.
  std::map<std::string, std::pair<std::string, std::string>> digests;
};

namespace {

// Names, sizes and modification times of a file or of every file under a folder.
std::string file_signature(const fs::path& path) {
  std::vector<fs::path> files;
  if (fs::is_directory(path)) {
    for (const auto& e : fs::recursive_directory_iterator(path))
      if (e.is_regular_file()) files.push_back(e.path());
  } else {
    files.push_back(path);
  }
  std::sort(files.begin(), files.end());
  std::string s;
  for (const auto& f : files)
    s += f.string() + " " + std::to_string(fs::file_size(f)) + " " +
         std::to_string(fs::last_write_time(f).time_since_epoch().count()) + "\n";
  return s;
}

// Whether `lib`'s parameter `name` names a file or folder (is_path_param).
bool names_path(const PluginLibrary& lib, const std::string& name) {
  const auto& specs = lib.params();
  return std::any_of(specs.begin(), specs.end(),
                     [&](const ParamSpec& s) { return s.name == name && is_path_param(s); });
}

// The ISA variant of a plugin built with ISA_VARIANTS that this process loaded
// (<folder>/<target>.isa/<level>.so, found among the mapped files), or "" for another plugin:
// variants may differ in the last bits, so their vectors are not interchangeable.
std::string loaded_variant(const fs::path& library) {
  std::string target = library.stem().string();
  if (target.rfind("lib", 0) == 0) target.erase(0, 3);
  const std::string marker = "/" + target + ".isa/";
  std::ifstream maps("/proc/self/maps");
  for (std::string line; std::getline(maps, line);) {
    const auto at = line.find(marker);
    if (at != std::string::npos) return fs::path(line.substr(at + marker.size())).stem().string();
  }
  return "";
}

}  // namespace

Registry::Registry() : stores_(std::make_shared<EncodingStores>()) {}

fs::path builtin_plugin_dir() {
  fs::path exe = boost::dll::program_location();
  return (exe.parent_path() / LITHE_PLUGIN_RELDIR).lexically_normal();
}

std::vector<fs::path> plugin_search_path(const std::vector<fs::path>& extra,
                                         const fs::path& builtin) {
  std::vector<fs::path> out{builtin};
  for (const auto& p : extra) out.push_back(p);
  if (const char* env = std::getenv("LITHE_PLUGIN_PATH")) {
    std::string s(env);
    size_t start = 0;
    while (start <= s.size()) {
      size_t end = s.find(':', start);
      if (end == std::string::npos) end = s.size();
      if (end > start) out.emplace_back(s.substr(start, end - start));
      start = end + 1;
    }
  }
  return out;
}

namespace {
std::string unknown_message(Kind kind, const std::string& name,
                            const std::vector<std::string>& known, const std::string& other) {
  std::string msg = "unknown " + std::string(kind_name(kind)) + " '" + name + "'";
  if (!other.empty()) msg += " ('" + name + "' is the " + other + ", another kind)";
  msg += did_you_mean_clause(name, known);
  msg += " Available " + std::string(kind_name(kind)) + "s: " + join(known) + ".";
  // A plugin built out of tree is found only where it was built.
  if (other.empty())
    msg +=
        " A plugin of your own: name its folder with --plugin-path FOLDER, plugin_path: in "
        "the spec, or LITHE_PLUGIN_PATH.";
  return msg;
}
}  // namespace

UnknownPlugin::UnknownPlugin(Kind kind, const std::string& name,
                             const std::vector<std::string>& known, const std::string& other)
    : Error(unknown_message(kind, name, known, other), LITHE_ERROR_INVALID_ARGUMENT) {}

void Registry::scan(const std::vector<fs::path>& folders) {
  for (const auto& folder : folders) {
    std::error_code ec;
    const auto status = fs::status(folder, ec);
    if (ec || !fs::is_directory(status)) {
      problems_.push_back({folder, ec && ec != std::errc::no_such_file_or_directory
                                       ? "cannot be read: " + ec.message()
                                   : fs::exists(status) ? "is not a folder"
                                                        : "no such folder"});
      continue;
    }
    // Each entry is judged alone: one unreadable entry (a symlink loop) is a problem of its
    // own and the scan goes on.
    std::vector<fs::path> files;
    std::vector<Problem> found;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
      const fs::path& path = it->path();
      const std::string name = path.filename().string();
      if (path.extension() != ".so") continue;  // other files (a README) are not plugins
      std::error_code entry_ec;
      const bool regular = it->is_regular_file(entry_ec);
      if (entry_ec) {
        found.push_back({path, "cannot be read: " + entry_ec.message()});
      } else if (!regular) {
        found.push_back({path, "not loaded: not a regular file"});
      } else if (name.rfind("lib", 0) != 0) {
        found.push_back({path, "not loaded: plugin files are named lib<name>.so"});
      } else {
        files.push_back(path);
      }
    }
    if (ec) found.push_back({folder, "cannot be read: " + ec.message()});
    std::sort(files.begin(), files.end());  // deterministic order, deterministic messages
    std::sort(found.begin(), found.end(),
              [](const Problem& a, const Problem& b) { return a.path < b.path; });
    problems_.insert(problems_.end(), found.begin(), found.end());
    for (const auto& f : files) {
      std::shared_ptr<PluginLibrary> lib;
      try {
        lib = PluginLibrary::open(f);
      } catch (const LoadError& e) {
        problems_.push_back({f, e.reason()});
        continue;
      }
      add(std::move(lib));
    }
  }
}

void Registry::add(std::shared_ptr<PluginLibrary> library) {
  auto key = std::make_pair(library->kind(), library->short_name());
  auto it = plugins_.find(key);
  if (it != plugins_.end()) {
    if (fs::equivalent(it->second->path(), library->path())) return;  // same file twice
    throw LoadError(
        library->path().string(),
        "duplicate " + library->label() + ": already provided by " + it->second->path().string());
  }
  plugins_.emplace(std::move(key), std::move(library));
}

const PluginLibrary* Registry::find(Kind kind, std::string_view name) const {
  auto it = plugins_.find(std::make_pair(kind, std::string(name)));
  return it == plugins_.end() ? nullptr : it->second.get();
}

std::shared_ptr<PluginLibrary> Registry::lookup(Kind kind, std::string_view name) const {
  auto it = plugins_.find(std::make_pair(kind, std::string(name)));
  if (it != plugins_.end()) return it->second;
  for (Kind other : kAllKinds) {
    if (const PluginLibrary* p = find(other, name))
      throw UnknownPlugin(kind, std::string(name), names(kind), p->label());
  }
  throw UnknownPlugin(kind, std::string(name), names(kind));
}

const PluginLibrary& Registry::get(Kind kind, std::string_view name) const {
  return *lookup(kind, name);
}

std::vector<std::string> Registry::names(Kind kind) const {
  std::vector<std::string> out;
  for (const auto& [key, lib] : plugins_)
    if (key.first == kind) out.push_back(key.second);
  return out;  // std::map order is sorted by name within a kind
}

std::vector<std::shared_ptr<PluginLibrary>> Registry::plugins(Kind kind) const {
  std::vector<std::shared_ptr<PluginLibrary>> out;
  for (const auto& [key, lib] : plugins_)
    if (key.first == kind) out.push_back(lib);
  return out;
}

namespace {

// A new plugin instance: destroyed through its api table when its proxy dies, and its library
// kept loaded until after that.
template <class Ref>
bridge::Owned<Ref> owned(Ref ref, const std::shared_ptr<PluginLibrary>& lib) {
  return bridge::Owned<Ref>::destroyed(ref, lib);
}

// The user's parameters for `lib`, checked and completed with defaults.
Params completed(const PluginLibrary& lib, const Params& params) {
  return Params::checked(lib.params(), params, lib.label());
}

// A raw instance from the plugin's create(params, extra..., &self, err); `full` is completed().
template <class Api, class Self, class... Extra>
Self* create_raw(const PluginLibrary& lib, const Params& full, Extra... extra) {
  bridge::CParams c(full);
  Self* self = nullptr;
  bridge::ErrorCollector ec;
  ec.check(lib.api<Api>()->create(c.get(), extra..., &self, ec.sink()), lib.label());
  if (self == nullptr)
    throw PluginError(lib.label(), "create succeeded but returned no instance",
                      LITHE_ERROR_RUNTIME);
  return self;
}

}  // namespace

std::unique_ptr<Simulator> Registry::make_simulator(std::string_view name, const Params& params,
                                                    const ActivityData& activity) const {
  auto lib = lookup(Kind::Simulator, name);
  bridge::CActivity act(activity);
  auto* self =
      create_raw<lithe_simulator_api, lithe_simulator>(*lib, completed(*lib, params), act.get());
  return std::make_unique<bridge::SimulatorProxy>(
      owned(lithe_simulator_ref{self, lib->api<lithe_simulator_api>()}, lib), lib->label());
}

std::unique_ptr<Activity> Registry::make_activity(std::string_view name,
                                                  const Params& params) const {
  auto lib = lookup(Kind::Activity, name);
  auto* self = create_raw<lithe_activity_api, lithe_activity>(*lib, completed(*lib, params));
  return std::make_unique<bridge::ActivityProxy>(
      owned(bridge::ActivityRef{self, lib->api<lithe_activity_api>()}, lib), lib->label());
}

std::vector<std::string> Registry::list_activities(std::string_view name,
                                                   const Params& params) const {
  auto lib = lookup(Kind::Activity, name);
  const Params full = completed(*lib, params);
  bridge::CParams c(full);  // a view: `full` outlives it
  bridge::StringCollector names;
  bridge::ErrorCollector ec;
  ec.check(lib->api<lithe_activity_api>()->list(c.get(), names.sink(), ec.sink()), lib->label());
  return names.take();
}

std::unique_ptr<Encoder> Registry::make_encoder(std::string_view name, const Params& params) const {
  auto lib = lookup(Kind::Encoder, name);
  const Params full = completed(*lib, params);
  auto* self = create_raw<lithe_encoder_api, lithe_encoder>(*lib, full);
  auto proxy = std::make_unique<bridge::EncoderProxy>(
      owned(lithe_encoder_ref{self, lib->api<lithe_encoder_api>()}, lib), lib->label());
  std::unique_ptr<Encoder> encoder = std::move(proxy);
  if (const auto cache = full.get_int(kEncoderCacheParam); cache > 0) {
    const bool shared = full.get_bool(kEncoderCacheSharedParam) && !encoder->needs_fit();
    auto store = shared ? encoding_store(*lib, full, encoder->dim()) : nullptr;
    encoder = std::make_unique<CachedEncoder>(std::move(encoder), static_cast<size_t>(cache),
                                              std::move(store));
  }
  // Sentences go through the cache one by one: a fact's vector serves every state it is in.
  if (full.get_string(kEncoderTextUnitParam) == "sentence")
    encoder = std::make_unique<SentenceEncoder>(std::move(encoder));
  return encoder;
}

// The key of an encoder configuration: the library, its version, every parameter, and the
// content checksum of every file or folder a path parameter names (a checkpoint replaced by
// another under the same name is another configuration).
std::shared_ptr<EncodingStore> Registry::encoding_store(const PluginLibrary& lib,
                                                        const Params& full, size_t dim) const {
  std::lock_guard<std::mutex> lock(stores_->mutex);
  std::string key = lib.short_name() + " " + lib.version() + " " + loaded_variant(lib.path()) +
                    " dim " + std::to_string(dim);
  for (const auto& [name, value] : full.values()) {
    if (name == kEncoderCacheParam || name == kEncoderCacheSharedParam ||
        name == kEncoderCacheFolderParam || name == kEncoderTextUnitParam)
      continue;  // how vectors are kept or which texts are asked for, not a text's vector
    key += "\n" + name + "=" + param_to_string(value);
    // Only a path parameter's file enters by content: `precision: fp32` is a value even when
    // the working folder holds a study's output folder called fp32 (whose changing content
    // once gave every run a store of its own).
    const auto* text = std::get_if<std::string>(&value);
    std::error_code ec;
    if (!text || text->empty() || !names_path(lib, name) || !fs::exists(*text, ec)) continue;
    const std::string path = fs::absolute(*text, ec).lexically_normal().string();
    auto& [signature, digest] = stores_->digests[path];
    if (std::string now = file_signature(path); now != signature) {
      digest = checksum(path);
      signature = std::move(now);
    }
    key += " content " + digest;
  }
  // In a cache folder, each configuration has a folder of its own named by the key's checksum.
  const std::string& root = full.get_string(kEncoderCacheFolderParam);
  const std::string folder =
      root.empty() ? "" : (fs::path(root) / (lib.short_name() + "-" + checksum_text(key))).string();
  auto& store = stores_->by_key[key + "\nfolder " + folder];
  if (!store)
    store = std::make_shared<EncodingStore>(
        dim, static_cast<size_t>(full.get_int(kEncoderCacheParam)), folder);
  if (!folder.empty() && !fs::exists(fs::path(folder) / "configuration.txt"))
    write_file_atomic(fs::path(folder) / "configuration.txt", key + "\n");
  return store;
}

std::unique_ptr<Learner> Registry::make_learner(std::string_view name, const Params& params) const {
  auto lib = lookup(Kind::Learner, name);
  auto* self = create_raw<lithe_learner_api, lithe_learner>(*lib, completed(*lib, params));
  return std::make_unique<bridge::LearnerProxy>(
      owned(bridge::LearnerRef{self, lib->api<lithe_learner_api>()}, lib), lib->label());
}

}  // namespace lithe::host
