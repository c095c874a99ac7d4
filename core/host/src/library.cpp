#include "lithe/host/library.h"

#include "lithe/host/sentence_encoder.h"

#include <algorithm>
#include <boost/dll/library_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <fstream>
#include <set>
#include <string_view>

#include "lithe/host/files.h"
#include "lithe/host/spec_error.h"
#include "lithe/sdk/detail/c_views.h"
#include "lithe/sdk/encoder_cache.h"

namespace lithe::host {

struct PluginLibrary::Impl {
  boost::dll::shared_library lib;
};

PluginLibrary::~PluginLibrary() = default;

std::string PluginLibrary::label() const {
  return std::string(kind_name(kind_)) + " '" + short_name_ + "'";
}

const std::string& PluginLibrary::digest() const {
  std::call_once(digest_once_, [this] { digest_ = checksum(path_); });
  return digest_;
}

namespace {

// By hand, not std::regex: libstdc++'s regex recurses per character (a stack overflow on a
// long name).
bool snake_case(const char* s) {
  if (s == nullptr || !(*s >= 'a' && *s <= 'z')) return false;
  for (; *s; ++s)
    if (!((*s >= 'a' && *s <= 'z') || (*s >= '0' && *s <= '9') || *s == '_')) return false;
  return true;
}

std::string kinds_list() {
  std::string out;
  for (Kind k : kAllKinds)
    out += (out.empty() ? "" : ", ") + std::to_string(static_cast<uint32_t>(k)) + " (" +
           std::string(kind_name(k)) + ")";
  return out;
}

template <class Api>
void check_api(const std::string& file, const lithe_plugin_descriptor& d) {
  if (d.api == nullptr) throw LoadError(file, "descriptor has no api table");
  if (d.api_size != sizeof(Api) || static_cast<const Api*>(d.api)->struct_size != sizeof(Api))
    throw LoadError(file, "api table is " + std::to_string(d.api_size) +
                              " bytes, this lithe expects " + std::to_string(sizeof(Api)) +
                              "; rebuild the plugin against this SDK");
}

void check_functions(const std::string& file,
                     std::initializer_list<std::pair<const void*, const char*>> fns) {
  for (const auto& [fn, name] : fns)
    if (fn == nullptr) throw LoadError(file, std::string("api table lacks ") + name);
}

}  // namespace

std::shared_ptr<PluginLibrary> PluginLibrary::open(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw LoadError(file, "cannot be read: " + ec.message());
  if (std::filesystem::is_directory(status))
    throw LoadError(file, "is a folder, not a plugin library (a lib<name>.so file)");
  if (!std::filesystem::exists(status)) throw LoadError(file, "no such file");
  if (!std::filesystem::is_regular_file(status)) throw LoadError(file, "is not a regular file");
  // Boost's ELF reader says only "iostream error" about what is not ELF: look first.
  {
    std::ifstream in(path, std::ios::binary);
    char magic[4] = {};
    in.read(magic, 4);
    if (!in && in.gcount() == 0 && std::filesystem::file_size(path, ec) == 0)
      throw LoadError(file, "not a shared library: the file is empty");
    if (in.gcount() < 4 || std::string_view(magic, 4) !=
                               "\x7f"
                               "ELF")
      throw LoadError(file, "not a shared library: no ELF header (is it a text file?)");
  }

  // Look for the entry point in the ELF symbol table first: a library without one is refused
  // without running any of its code.
  try {
    boost::dll::library_info info(path);
    auto symbols = info.symbols();
    bool found = false;
    for (const auto& s : symbols) found = found || s == LITHE_PLUGIN_ENTRY_SYMBOL;
    if (!found)
      throw LoadError(file, std::string("not a lithe plugin: it does not export ") +
                                LITHE_PLUGIN_ENTRY_SYMBOL +
                                " (register the plugin with a LITHE_*_PLUGIN macro)");
  } catch (const LoadError&) {
    throw;
  } catch (const std::exception& e) {
    throw LoadError(file, std::string("not a shared library: ") + e.what());
  }

  auto impl = std::make_unique<Impl>();
  try {
    impl->lib.load(path, boost::dll::load_mode::rtld_lazy | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    // glibc refuses to dlopen a program; say so in the author's terms.
    if (std::string(e.what()).find("position-independent executable") != std::string::npos)
      throw LoadError(file,
                      "is a program, not a plugin library: build plugins as MODULE libraries "
                      "(lithe_add_plugin_library) and load the .so");
    throw LoadError(file, std::string("cannot be loaded: ") + e.what());
  }
  if (!impl->lib.has(LITHE_PLUGIN_ENTRY_SYMBOL))
    throw LoadError(file, std::string("does not export ") + LITHE_PLUGIN_ENTRY_SYMBOL);
  auto& entry = impl->lib.get<const lithe_plugin_descriptor*()>(LITHE_PLUGIN_ENTRY_SYMBOL);
  // On a refusal `impl` unloads the library again.
  std::shared_ptr<PluginLibrary> self = check_descriptor(entry(), path);
  self->impl_ = std::move(impl);
  return self;
}

namespace {

// A specification table (parameters or init_from options) checked as docs/abi.md's check 7
// says: snake_case unique names, valid types, defaults that pass their own bounds and choices.
std::vector<ParamSpec> read_specs(const std::string& file, const lithe_param_spec* table,
                                  uint64_t n, const std::string& what) {
  // Found by tests/fuzz/descriptor_fuzz.cpp: a count without a table was read through null.
  if (n > 0 && table == nullptr)
    throw LoadError(file, "descriptor declares " + std::to_string(n) + " " + what +
                              "s but has no " + what + " table");
  std::vector<ParamSpec> specs;
  std::set<std::string> seen;
  for (uint64_t i = 0; i < n; ++i) {
    const lithe_param_spec& c = table[i];
    if (!snake_case(c.name))
      throw LoadError(file, what + " name '" + (c.name ? c.name : "") + "' is not snake_case");
    if (c.type < LITHE_PARAM_BOOL || c.type > LITHE_PARAM_STRING_LIST ||
        c.default_value.type != c.type)
      throw LoadError(file, what + " '" + c.name + "' has an invalid type");
    ParamSpec spec = bridge::spec_from_c(c);
    if (!seen.insert(spec.name).second)
      throw LoadError(file, what + " '" + spec.name + "' is declared twice");
    if (auto err = check_param(spec, spec.default_value))
      throw LoadError(file, "default of " + *err);
    specs.push_back(std::move(spec));
  }
  return specs;
}

}  // namespace

std::shared_ptr<PluginLibrary> PluginLibrary::check_descriptor(const lithe_plugin_descriptor* d,
                                                               const std::filesystem::path& path) {
  const std::string file = path.string();
  if (d == nullptr)
    throw LoadError(file, "the entry function returned no descriptor (the plugin's info() failed)");
  std::shared_ptr<PluginLibrary> self(new PluginLibrary());
  self->path_ = path;

  // The version gate: nothing in the descriptor beyond these three fields is read before
  // they match.
  if (d->abi_version != LITHE_SDK_ABI_VERSION)
    throw LoadError(file, "built against lithe SDK ABI version " + std::to_string(d->abi_version) +
                              ", this lithe has version " + std::to_string(LITHE_SDK_ABI_VERSION) +
                              "; rebuild the plugin against this SDK");
  if (d->descriptor_size != sizeof(lithe_plugin_descriptor) ||
      d->descriptor_align != alignof(lithe_plugin_descriptor))
    throw LoadError(file, "descriptor size/alignment " + std::to_string(d->descriptor_size) + "/" +
                              std::to_string(d->descriptor_align) + " differ from " +
                              std::to_string(sizeof(lithe_plugin_descriptor)) + "/" +
                              std::to_string(alignof(lithe_plugin_descriptor)) +
                              " (incompatible SDK headers)");
  if (d->kind < LITHE_KIND_SIMULATOR || d->kind > LITHE_KIND_LEARNER)
    throw LoadError(
        file, "unknown plugin kind " + std::to_string(d->kind) + " (valid: " + kinds_list() + ")");
  if (!snake_case(d->short_name))
    throw LoadError(file, std::string("short_name '") + (d->short_name ? d->short_name : "") +
                              "' is not snake_case ([a-z][a-z0-9_]*)");

  self->kind_ = static_cast<Kind>(d->kind);
  self->short_name_ = d->short_name;
  self->long_name_ = d->long_name ? d->long_name : "";
  self->version_ = d->version ? d->version : "";
  self->description_ = d->description ? d->description : "";

  switch (self->kind_) {
    case Kind::Simulator: {
      check_api<lithe_simulator_api>(file, *d);
      auto* a = static_cast<const lithe_simulator_api*>(d->api);
      check_functions(file, {{(const void*)a->create, "create"},
                             {(const void*)a->destroy, "destroy"},
                             {(const void*)a->spaces, "spaces"},
                             {(const void*)a->reset, "reset"},
                             {(const void*)a->step, "step"}});
      break;
    }
    case Kind::Activity: {
      check_api<lithe_activity_api>(file, *d);
      auto* a = static_cast<const lithe_activity_api*>(d->api);
      check_functions(file, {{(const void*)a->list, "list"},
                             {(const void*)a->create, "create"},
                             {(const void*)a->destroy, "destroy"},
                             {(const void*)a->describe, "describe"}});
      break;
    }
    case Kind::Encoder: {
      check_api<lithe_encoder_api>(file, *d);
      auto* a = static_cast<const lithe_encoder_api*>(d->api);
      check_functions(file, {{(const void*)a->create, "create"},
                             {(const void*)a->destroy, "destroy"},
                             {(const void*)a->dim, "dim"},
                             {(const void*)a->encode, "encode"},
                             {(const void*)a->capabilities, "capabilities"},
                             {(const void*)a->encode_sparse, "encode_sparse"},
                             {(const void*)a->fit, "fit"}});
      break;
    }
    case Kind::Learner: {
      check_api<lithe_learner_api>(file, *d);
      auto* a = static_cast<const lithe_learner_api*>(d->api);
      check_functions(file, {{(const void*)a->create, "create"},
                             {(const void*)a->destroy, "destroy"},
                             {(const void*)a->train, "train"},
                             {(const void*)a->act, "act"},
                             {(const void*)a->save, "save"},
                             {(const void*)a->load, "load"},
                             {(const void*)a->init_from, "init_from"}});
      break;
    }
  }
  self->api_ = d->api;

  self->params_ = read_specs(file, d->params, d->n_params, "parameter");
  std::set<std::string> seen;
  for (const auto& p : self->params_) seen.insert(p.name);
  self->init_from_options_ =
      read_specs(file, d->init_from_options, d->n_init_from_options, "init_from option");
  if (self->kind_ == Kind::Encoder) {
    // The host caches every encoder's vectors (lithe/sdk/encoder_cache.h) and can encode a
    // text by its sentences (lithe/host/sentence_encoder.h); both are parameters of each
    // encoder, so specs and `lithe plugins` show them where users look.
    for (const char* reserved : {kEncoderCacheParam, kEncoderCacheSharedParam,
                                 kEncoderCacheFolderParam, kEncoderTextUnitParam})
      if (seen.count(reserved))
        throw LoadError(file, std::string("parameter '") + reserved +
                                  "' is reserved: the host adds it to every encoder");
    self->params_.push_back(encoder_cache_param());
    self->params_.push_back(encoder_cache_shared_param());
    self->params_.push_back(encoder_cache_folder_param());
    self->params_.push_back(encoder_text_unit_param());
  }
  return self;
}

bool is_path_param(const ParamSpec& spec) {
  if (spec.type != ParamType::String && spec.type != ParamType::StringList) return false;
  static const std::vector<std::string> names{"categories", "folders", "taxonomy", "checkpoint",
                                              "database"};
  static const std::vector<std::string> suffixes{"_path", "_file", "_folder", "_dir"};
  const std::string& n = spec.name;
  return std::find(names.begin(), names.end(), n) != names.end() ||
         std::any_of(suffixes.begin(), suffixes.end(), [&](const std::string& s) {
           return n.size() > s.size() && n.compare(n.size() - s.size(), s.size(), s) == 0;
         });
}

}  // namespace lithe::host
