// lithe plugins [--json] and lithe plugin info FILE.so: the catalogue.
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli.h"
#include "lithe/host/library.h"
#include "lithe/study/spec.h"
#include "version.h"

namespace lithe::runner {

namespace {

nlohmann::json value_json(const ParamValue& v) {
  return std::visit([](const auto& x) { return nlohmann::json(x); }, v);
}

nlohmann::json plugin_json(const host::PluginLibrary& p) {
  nlohmann::json params = nlohmann::json::array();
  for (const auto& s : p.params()) {
    nlohmann::json j{{"name", s.name},
                     {"type", std::string(param_type_name(s.type))},
                     {"default", value_json(s.default_value)},
                     {"doc", s.doc}};
    if (!s.choices.empty()) j["choices"] = s.choices;
    if (s.min) j["min"] = *s.min;
    if (s.max) j["max"] = *s.max;
    if (study::is_path_param(s))
      j["path"] = true;  // a file or folder: relative to the spec's folder
    params.push_back(std::move(j));
  }
  return {{"kind", std::string(kind_name(p.kind()))},
          {"name", p.short_name()},
          {"long_name", p.long_name()},
          {"version", p.version()},
          {"description", p.description()},
          {"path", p.path().string()},
          {"parameters", std::move(params)}};
}

void print_plugin(std::ostream& os, const host::PluginLibrary& p, bool with_path) {
  os << "  " << p.short_name() << " " << p.version() << "  " << p.long_name() << "\n";
  os << "      " << p.description() << "\n";
  if (with_path) os << "      library: " << p.path().string() << "\n";
  for (const auto& s : p.params()) {
    os << "      " << std::left << std::setw(22) << s.name << " " << std::setw(14)
       << param_type_name(s.type) << " = " << param_to_string(s.default_value);
    if (!s.choices.empty()) {
      os << "  {";
      for (size_t i = 0; i < s.choices.size(); ++i) os << (i ? ", " : "") << s.choices[i];
      os << "}";
    }
    if (s.min || s.max) {  // inclusive bounds, as check_param applies them
      os << "  in [";
      s.min ? os << *s.min : os << "-inf";
      os << ", ";
      s.max ? os << *s.max : os << "inf";
      os << "]";
    }
    if (study::is_path_param(s)) os << "  (path)";
    os << "\n        " << s.doc << "\n";
  }
}

}  // namespace

void add_plugins_commands(CLI::App& app, Context& ctx, Action& run) {
  auto* list = app.add_subcommand("plugins", "list the plugins lithe can load, by kind");
  auto json = std::make_shared<bool>(false);
  list->add_flag("--json", *json, "print the catalogue as JSON");
  list->callback([&ctx, &run, json] {
    run = [&ctx, json] {
      const auto& reg = ctx.registry();
      if (*json) {
        nlohmann::json out{{"lithe_version", LITHE_VERSION},
                           {"sdk_abi_version", LITHE_SDK_ABI_VERSION},
                           {"plugins", nlohmann::json::array()},
                           {"problems", nlohmann::json::array()}};
        for (Kind k : kAllKinds)
          for (const auto& p : reg.plugins(k)) out["plugins"].push_back(plugin_json(*p));
        for (const auto& pr : reg.problems())
          out["problems"].push_back({{"path", pr.path.string()}, {"message", pr.message}});
        std::cout << out.dump(2) << "\n";
        return kExitOk;
      }
      for (Kind k : kAllKinds) {
        std::cout << (k == Kind::Activity ? "activities" : std::string(kind_name(k)) + "s")
                  << ":\n";
        auto plugins = reg.plugins(k);
        if (plugins.empty()) std::cout << "  (none)\n";
        for (const auto& p : plugins) print_plugin(std::cout, *p, false);
      }
      return kExitOk;
    };
  });

  auto* plugin = app.add_subcommand("plugin", "inspect one plugin library");
  plugin->require_subcommand(1);
  auto* info = plugin->add_subcommand("info", "check a plugin library and print its descriptor");
  auto file = std::make_shared<std::string>();
  auto info_json = std::make_shared<bool>(false);
  info->add_option("FILE", *file, "the plugin's .so file")->required();
  info->add_flag("--json", *info_json, "print as JSON");
  info->callback([&run, file, info_json] {
    run = [file, info_json] {
      auto lib = host::PluginLibrary::open(*file);  // LoadError says why it is refused
      if (*info_json) {
        std::cout << plugin_json(*lib).dump(2) << "\n";
      } else {
        std::cout << kind_name(lib->kind()) << " plugin (SDK ABI " << LITHE_SDK_ABI_VERSION
                  << ")\n";
        print_plugin(std::cout, *lib, true);
      }
      return kExitOk;
    };
  });
}

}  // namespace lithe::runner
