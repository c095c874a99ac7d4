// lithe plugins [--json] and lithe plugin info FILE.so: the catalogue.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli.h"
#include "lithe/host/library.h"
#include "lithe/study/spec.h"
#include "version.h"

namespace lithe::runner {

namespace {

// The simulator every command and spec uses when none is named (docs/cli.md).
bool is_default(const host::PluginLibrary& p) {
  return p.kind() == Kind::Simulator && p.short_name() == study::kDefaultSimulator;
}

nlohmann::json value_json(const ParamValue& v) {
  return std::visit([](const auto& x) { return nlohmann::json(x); }, v);
}

nlohmann::json specs_json(const std::vector<ParamSpec>& specs) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& s : specs) {
    nlohmann::json j{{"name", s.name},
                     {"type", std::string(param_type_name(s.type))},
                     {"default", value_json(s.default_value)},
                     {"doc", s.doc}};
    if (!s.choices.empty()) j["choices"] = s.choices;
    const bool integral = s.type == ParamType::Int || s.type == ParamType::IntList;
    auto bound = [&](double b) {
      return integral && std::abs(b) < 9.2e18 ? nlohmann::json(static_cast<int64_t>(b))
                                              : nlohmann::json(b);
    };
    if (s.min) j["min"] = bound(*s.min);
    if (s.max) j["max"] = bound(*s.max);
    if (host::is_path_param(s))
      j["path"] = true;  // a file or folder: relative to the spec's folder
    out.push_back(std::move(j));
  }
  return out;
}

nlohmann::json plugin_json(const host::PluginLibrary& p) {
  nlohmann::json j{{"kind", std::string(kind_name(p.kind()))},
                   {"name", p.short_name()},
                   {"long_name", p.long_name()},
                   {"version", p.version()},
                   {"description", p.description()},
                   {"path", p.path().string()},
                   {"default", is_default(p)},
                   {"parameters", specs_json(p.params())}};
  if (p.kind() == Kind::Learner) j["init_from_options"] = specs_json(p.init_from_options());
  return j;
}

void print_specs(std::ostream& os, const std::vector<ParamSpec>& specs, const std::string& indent) {
  for (const auto& s : specs) {
    os << indent << std::left << std::setw(22) << s.name << " " << std::setw(14)
       << param_type_name(s.type) << " = " << param_to_string(s.default_value);
    if (!s.choices.empty()) {
      os << "  {";
      for (size_t i = 0; i < s.choices.size(); ++i) os << (i ? ", " : "") << s.choices[i];
      os << "}";
    }
    // inclusive bounds, as check_param applies them
    if (s.min || s.max) os << "  in " << param_range_text(s);
    if (host::is_path_param(s)) os << "  (path)";
    os << "\n" << indent << "  " << s.doc << "\n";
  }
}

void print_plugin(std::ostream& os, const host::PluginLibrary& p, bool with_path) {
  os << "  " << p.short_name() << " " << p.version() << "  " << p.long_name()
     << (is_default(p) ? "  (default)" : "") << "\n";
  os << "      " << p.description() << "\n";
  if (with_path) os << "      library: " << p.path().string() << "\n";
  print_specs(os, p.params(), "      ");
  if (!p.init_from_options().empty()) {
    os << "      init_from options:\n";
    print_specs(os, p.init_from_options(), "        ");
  }
}

// Markdown: "|" and line breaks would end a table cell.
std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

// One table per plugin (and one of a learner's init_from options), each between markers that
// scripts/docs_tables.py finds in docs/*.md: the docs' parameter tables are this output.
void print_markdown_table(std::ostream& os, const std::string& marker,
                          const std::vector<ParamSpec>& specs) {
  os << "<!-- lithe plugins: " << marker << " -->\n";
  os << "| name | type | default | allowed | meaning |\n|---|---|---|---|---|\n";
  for (const auto& s : specs) {
    std::string allowed = param_range_text(s);
    for (size_t i = 0; i < s.choices.size(); ++i) allowed += (i ? ", " : "") + s.choices[i];
    os << "| `" << s.name << "` | " << param_type_name(s.type) << " | "
       << cell(param_to_string(s.default_value)) << " | " << cell(allowed) << " | " << cell(s.doc)
       << " |\n";
  }
  os << "<!-- end -->\n";
}

void print_markdown(std::ostream& os, const host::PluginLibrary& p) {
  const std::string name = std::string(kind_name(p.kind())) + " " + p.short_name();
  os << "<!-- lithe plugins: " << name << " version -->\n" << p.version() << "\n<!-- end -->\n";
  print_markdown_table(os, name + " parameters", p.params());
  if (p.kind() == Kind::Learner)
    print_markdown_table(os, name + " init_from options", p.init_from_options());
}

}  // namespace

void add_plugins_commands(CLI::App& app, Context& ctx, Action& run) {
  auto* list = app.add_subcommand("plugins", "list the plugins lithe can load, by kind");
  auto json = std::make_shared<bool>(false);
  auto markdown = std::make_shared<bool>(false);
  list->add_flag("--json", *json, "print the catalogue as JSON");
  list->add_flag("--markdown", *markdown,
                 "print every plugin's parameter tables as Markdown, between the markers the "
                 "docs' tables sit in (scripts/docs_tables.py)");
  list->callback([&ctx, &run, json, markdown] {
    run = [&ctx, json, markdown] {
      const auto& reg = ctx.registry();
      if (*markdown) {
        for (Kind k : kAllKinds)
          for (const auto& p : reg.plugins(k)) print_markdown(std::cout, *p);
        return kExitOk;
      }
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
