// lithe rerun DIR: repeats a finished study (or sweep) from the provenance its results.json
// recorded, into a new folder, and says whether every number came out the same.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "cli.h"
#include "lithe/host/files.h"
#include "lithe/host/spec_error.h"
#include "lithe/sdk/error.h"
#include "lithe/study/report.h"
#include "run_spec.h"

namespace lithe::runner {

namespace fs = std::filesystem;

namespace {

struct RerunArgs {
  std::string dir, out;
  bool allow_changed = false;
  size_t show = 10;
};

nlohmann::json read_json(const fs::path& file) {
  if (!fs::exists(file))
    throw InvalidArgument(file.string() +
                          " is missing: the study did not finish (lithe run resumes it); "
                          "lithe rerun repeats finished studies");
  try {
    return nlohmann::json::parse(host::read_text(file));
  } catch (const nlohmann::json::exception& e) {
    throw InvalidArgument(file.string() + ": not valid JSON (" + e.what() + ")");
  }
}

// A plugin block of a resolved spec ({name, version, params}) as a spec's {name, param: ...}.
YAML::Node plugin_block(const YAML::Node& resolved) {
  YAML::Node n;
  n["name"] = resolved["name"];
  for (const auto& kv : resolved["params"]) n[kv.first.Scalar()] = kv.second;
  return n;
}

// The resolved spec a results.json recorded (spec.yaml: every parameter, defaults filled in,
// versions) as a spec lithe reads: the same study, whatever the plugins' defaults are now.
YAML::Node spec_from_resolved(const std::string& text) {
  const YAML::Node r = YAML::Load(text);
  YAML::Node n;
  for (const char* key : {"lithe", "name", "seed", "study"}) n[key] = r[key];
  for (const auto& a : r["activities"]) {
    YAML::Node b = plugin_block(a);
    b["activity"] = a["activity"];
    n["activities"].push_back(b);
  }
  for (const char* key : {"simulator", "encoder", "learner"})
    if (r[key]) n[key] = plugin_block(r[key]);
  if (r["train"])
    for (const char* key : {"episodes", "steps", "runs"})
      if (r["train"][key].as<uint64_t>() > 0) n["train"][key] = r["train"][key];
  for (const auto& e : r["encoders"]) {
    YAML::Node b = plugin_block(e);
    b["label"] = e["label"];
    n["encoders"].push_back(b);
  }
  for (const char* key : {"transfer", "analysis", "taxonomy", "keep_policies"})
    if (r[key]) n[key] = r[key];
  // It ran once: its plan fits whatever limit it was given (not part of the results).
  n["max_runs"] = INT64_MAX;
  return n;
}

std::string emit(const YAML::Node& n) {
  YAML::Emitter e;
  e << n;
  return std::string(e.c_str()) + "\n";
}

// The spec to run again: the study's, or a sweep's first setting with the sweep block.
std::string recorded_spec(const fs::path& dir, const nlohmann::json& results) {
  const nlohmann::json& p = results.value("provenance", nlohmann::json::object());
  if (!p.contains("spec") || !p["spec"].is_string())
    throw InvalidArgument((dir / "results.json").string() +
                          ": no provenance.spec (the resolved spec) recorded, so there is no "
                          "study to repeat; run its spec again with lithe run instead");
  if (!results.contains("sweep"))
    return emit(spec_from_resolved(results.at("provenance").at("spec").get<std::string>()));
  const nlohmann::json& sw = results["sweep"];
  const fs::path first = dir / sw.at("settings").at(0).at("folder").get<std::string>();
  const nlohmann::json setting = read_json(first / "results.json");
  YAML::Node n = spec_from_resolved(setting.at("provenance").at("spec").get<std::string>());
  n["name"] = results.at("provenance").at("name").get<std::string>();
  n["sweep"] = YAML::Load(sw.at("block").get<std::string>());
  return emit(n);
}

// Each results.json's plugins against the installed ones: a missing plugin or another version
// refuses the rerun (unless allowed), another library digest warns. True: go on.
bool check_plugins(const fs::path& dir, const nlohmann::json& results, const host::Registry& reg,
                   bool allow_changed) {
  std::vector<nlohmann::json> provenances{results.at("provenance")};
  if (results.contains("sweep"))
    for (const auto& s : results["sweep"]["settings"])
      provenances.push_back(
          read_json(dir / s.at("folder").get<std::string>() / "results.json").at("provenance"));
  bool refused = false;
  std::set<std::string> said;
  auto check = [&](Kind kind, const nlohmann::json& p) {
    const std::string label = std::string(kind_name(kind)) + " '" + p.value("name", "") + "'";
    const host::PluginLibrary* lib = reg.find(kind, p.value("name", ""));
    std::string problem;
    bool refuse = false;
    if (!lib) {
      problem = "recorded, not installed (--plugin-path names plugin folders)";
      refuse = true;
    } else if (lib->version() != p.value("version", "")) {
      problem = "recorded version " + p.value("version", "") + ", installed " + lib->version();
      refuse = true;
    } else if (!p.contains("digest")) {
      problem = "no library digest recorded (an older lithe): the same version is all it can check";
    } else if (lib->digest() != p["digest"].get<std::string>()) {
      problem = "the installed library " + lib->path().string() +
                " is not the recorded one (another build of version " + lib->version() +
                "): numbers may differ";
    }
    if (problem.empty() || !said.insert(label + problem).second) return;
    const bool stops = refuse && !allow_changed;
    std::cerr << (stops ? "error: " : "warning: ") << label << ": " << problem << "\n";
    refused = refused || stops;
  };
  for (const auto& prov : provenances) {
    const nlohmann::json& plugins = prov.value("plugins", nlohmann::json::object());
    for (const auto& [key, kind] : {std::pair{"simulator", Kind::Simulator},
                                    {"encoder", Kind::Encoder},
                                    {"learner", Kind::Learner}})
      if (plugins.contains(key)) check(kind, plugins[key]);
    for (const auto& a : plugins.value("activities", nlohmann::json::array()))
      check(Kind::Activity, a);
    for (const auto& e : plugins.value("encoders", nlohmann::json::array()))
      check(Kind::Encoder, e);
  }
  const nlohmann::json now = study::build_provenance();
  for (const char* key : {"lithe_version", "sdk_abi_version", "compiler", "git_revision"})
    if (results["provenance"].contains(key) && results["provenance"][key] != now[key])
      std::cerr << "note: recorded " << key << " " << results["provenance"][key].dump()
                << ", this lithe " << now[key].dump() << "\n";
  if (refused)
    std::cerr << "the rerun would not repeat the recorded study; install the recorded plugins, "
                 "or give --allow-changed-plugins to run it with these and compare\n";
  return !refused;
}

// Differences between two result folders, each a line naming the file and the place.
struct Differences {
  std::vector<std::string> lines;
  size_t numbers = 0, files = 0;
};

// Every number of `a` and `b` (and, outside the provenance, every other value and every key);
// `path` is the key path below the file's top ("" there).
void compare_json(const nlohmann::json& a, const nlohmann::json& b, const std::string& file,
                  const std::string& path, bool in_provenance, Differences& d) {
  const std::string at = file + ": " + (path.empty() ? "(top)" : path);
  if (a.is_number() && b.is_number()) {
    ++d.numbers;
    if (a != b) d.lines.push_back(at + ": was " + a.dump() + ", now " + b.dump());
  } else if (a.is_object() && b.is_object()) {
    for (const auto& [k, v] : a.items()) {
      const std::string child = path.empty() ? k : path + "." + k;
      if (b.contains(k))
        compare_json(v, b[k], file, child, in_provenance || (path.empty() && k == "provenance"), d);
      else if (!in_provenance)
        d.lines.push_back(file + ": " + child + ": was there, now missing");
    }
    if (!in_provenance)
      for (const auto& [k, v] : b.items())
        if (!a.contains(k))
          d.lines.push_back(file + ": " + path + (path.empty() ? "" : ".") + k + ": new");
  } else if (a.is_array() && b.is_array()) {
    if (a.size() != b.size() && !in_provenance)
      d.lines.push_back(at + ": " + std::to_string(a.size()) + " items, now " +
                        std::to_string(b.size()));
    for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
      compare_json(a[i], b[i], file, path + "[" + std::to_string(i) + "]", in_provenance, d);
  } else if (a != b && !(in_provenance && a.type() == b.type())) {
    // In the provenance, names, paths and versions were checked before the rerun.
    d.lines.push_back(at + ": was " + a.dump().substr(0, 80) + ", now " + b.dump().substr(0, 80));
  }
}

void compare_lines(const fs::path& a, const fs::path& b, const std::string& rel, Differences& d) {
  std::istringstream sa(host::read_text(a)), sb(host::read_text(b));
  std::string la, lb;
  for (size_t line = 1;; ++line) {
    const bool ga = static_cast<bool>(std::getline(sa, la));
    const bool gb = static_cast<bool>(std::getline(sb, lb));
    if (!ga && !gb) return;
    if (!ga || !gb || la != lb) {
      d.lines.push_back(rel + " line " + std::to_string(line) + ": was '" + (ga ? la : "(end)") +
                        "', now '" + (gb ? lb : "(end)") + "'");
      return;
    }
  }
}

Differences compare_folders(const fs::path& was, const fs::path& now) {
  Differences d;
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(was)) {
    const std::string name = e.path().filename().string();
    if (e.is_regular_file() && (name == "results.json" || name == "episodes.csv" ||
                                name == "spec.yaml" || name == "curves.csv"))
      files.push_back(fs::relative(e.path(), was));
  }
  std::sort(files.begin(), files.end());
  for (const fs::path& rel : files) {
    ++d.files;
    if (!fs::exists(now / rel)) {
      d.lines.push_back(rel.string() + ": not written by the rerun");
    } else if (rel.filename() == "results.json") {
      compare_json(read_json(was / rel), read_json(now / rel), rel.string(), "", false, d);
    } else {
      compare_lines(was / rel, now / rel, rel.string(), d);
    }
  }
  return d;
}

}  // namespace

void add_rerun_command(CLI::App& app, Context& ctx, Action& run) {
  auto args = std::make_shared<RerunArgs>();
  auto* cmd = app.add_subcommand(
      "rerun", "repeat a finished study from its recorded provenance and compare the numbers");
  cmd->add_option("DIR", args->dir, "the study's results folder (with results.json)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--out", args->out, "the new folder (default: DIR-rerun); must not hold files")
      ->type_name("DIR");
  cmd->add_flag("--allow-changed-plugins", args->allow_changed,
                "run even when a recorded plugin is missing or has another version (warned)");
  cmd->add_option("--show", args->show, "differences printed at most (default 10)")
      ->check(whole_number(1));
  cmd->callback([&ctx, &run, args] {
    run = [&ctx, args] {
      const fs::path dir = fs::path(args->dir).lexically_normal();
      const nlohmann::json results = read_json(dir / "results.json");
      const std::string text = recorded_spec(dir, results);
      const std::string origin = (dir / "results.json").string() + " (provenance)";
      const LoadedSpec loaded =
          load_spec_doc(ctx, [&] { return host::load_yaml_string(text, origin); });
      if (!check_plugins(dir, results, ctx.registry(), args->allow_changed)) return kExitUsage;
      if (!check_spec(ctx, loaded)) return kExitUsage;
      study::RunOptions opt;
      opt.out = args->out.empty() ? fs::path(dir.string() + "-rerun") : fs::path(args->out);
      if (fs::exists(opt.out) && !fs::is_empty(opt.out))
        throw host::SpecError({"--out " + opt.out.string(), 0, 0}, "",
                              "holds files; a rerun needs a new folder (it would resume there)");
      const int code = run_loaded(ctx, loaded, opt);
      if (code != kExitOk) return code;
      const Differences d = compare_folders(dir, opt.out);
      if (d.lines.empty()) {
        std::cout << "rerun matches: " << d.numbers << " numbers of results.json and every line "
                  << "of " << d.files << " files (results.json, spec.yaml, curves.csv, "
                  << "episodes.csv) are the same\n";
        return kExitOk;
      }
      std::cout << "rerun differs: " << d.lines.size() << " difference(s) in " << d.files
                << " files compared; the first:\n";
      for (size_t i = 0; i < std::min(args->show, d.lines.size()); ++i)
        std::cout << "  " << d.lines[i] << "\n";
      return kExitDiffers;
    };
  });
}

}  // namespace lithe::runner
