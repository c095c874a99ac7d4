// One loaded plugin library, checked before any of its code beyond the entry function runs.
#ifndef LITHE_HOST_LIBRARY_H_
#define LITHE_HOST_LIBRARY_H_

#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "lithe/sdk/abi.h"
#include "lithe/sdk/params.h"
#include "lithe/sdk/types.h"

namespace lithe::host {

class PluginLibrary {
 public:
  // Opens `path` and checks, in order: it is a shared library, it exports lithe_plugin_entry
  // (read from the ELF without loading it), it loads, the entry returns a descriptor, and the
  // descriptor's ABI version, size, alignment, kind, names, parameter specification and api
  // table are what this lithe expects. Throws LoadError naming the file and the first check
  // that failed.
  static std::shared_ptr<PluginLibrary> open(const std::filesystem::path& path);
  // The descriptor checks of open() (ABI version onwards) on a descriptor in memory, e.g. one a
  // fuzzer built (tests/fuzz/descriptor_fuzz.cpp); LoadError names `path`. Reads the
  // descriptor, calls none of its functions. The result holds no loaded library: its api()
  // points into `d`'s memory, which must outlive it.
  static std::shared_ptr<PluginLibrary> check_descriptor(const lithe_plugin_descriptor* d,
                                                         const std::filesystem::path& path);
  ~PluginLibrary();
  PluginLibrary(const PluginLibrary&) = delete;
  PluginLibrary& operator=(const PluginLibrary&) = delete;

  const std::filesystem::path& path() const { return path_; }
  Kind kind() const { return kind_; }
  const std::string& short_name() const { return short_name_; }
  const std::string& long_name() const { return long_name_; }
  const std::string& version() const { return version_; }
  const std::string& description() const { return description_; }
  const std::vector<ParamSpec>& params() const { return params_; }
  // A learner's init_from options (empty for other kinds and learners that declare none).
  const std::vector<ParamSpec>& init_from_options() const { return init_from_options_; }
  // "simulator 'symbolic'"
  std::string label() const;
  // The checksum of the library file's bytes (host::checksum), read once on first use (thread
  // safe): every run's inputs and every study's provenance name it, and a sanitizer build's
  // libraries are tens of megabytes. A rebuild under the same version differs here.
  const std::string& digest() const;

  // The kind's api table, e.g. api<lithe_simulator_api>().
  template <class Api>
  const Api* api() const {
    return static_cast<const Api*>(api_);
  }

 private:
  PluginLibrary() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::filesystem::path path_;
  Kind kind_ = Kind::Simulator;
  std::string short_name_, long_name_, version_, description_;
  std::vector<ParamSpec> params_, init_from_options_;
  const void* api_ = nullptr;
  mutable std::once_flag digest_once_;
  mutable std::string digest_;
};

// Whether a plugin parameter names files or folders: a string (list) called categories, folders,
// taxonomy, checkpoint or database, or ending in _path, _file, _folder or _dir (the convention
// third-party plugins follow; docs/new_plugin.md). A spec's relative value is relative to the
// spec's folder, a study records a checksum of what it names, and an encoder's shared cache is
// keyed by that checksum.
bool is_path_param(const ParamSpec& spec);

}  // namespace lithe::host

#endif  // LITHE_HOST_LIBRARY_H_
