// What `lithe report DIR` redraws a study folder with (report.h, "a study folder's own"): its
// spec.yaml, read through the bounded YAML reader as every spec, and its results.json only when
// that was written for this spec.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "folder_spec.h"
#include "lithe/host/files.h"
#include "lithe/host/yaml_params.h"
#include "lithe/sdk/error.h"
#include "lithe/study/report.h"

namespace lithe::study {

namespace fs = std::filesystem;

namespace detail {

FolderSpec read_folder_spec(const fs::path& dir) {
  FolderSpec s;
  const fs::path file = dir / "spec.yaml";
  if (!fs::exists(file)) return s;
  s.file = file;
  s.text = host::read_text(file);
  // Bounded (size, aliases, one document) and with the file's line in every error, as a spec
  // given to lithe run: a spec.yaml nobody checked is input like any other.
  s.root = host::load_yaml_file(file.string()).root;
  try {
    if (s.root["name"]) s.name = s.root["name"].as<std::string>();
    s.study = s.root["study"] ? s.root["study"].as<std::string>() : "scratch";
    const YAML::Node t = s.root["transfer"];
    if (t && t["episodes"]) s.transfer_episodes = t["episodes"].as<uint64_t>();
    if (t && t["windows"]) s.windows = t["windows"].as<std::vector<uint64_t>>();
    const YAML::Node a = s.root["analysis"];
    if (a && a["resamples"]) s.resamples = a["resamples"].as<uint64_t>();
    if (a && a["seed"]) s.seed = a["seed"].as<uint64_t>();
    if (a && a["reward_floor"]) s.reward_floor = a["reward_floor"].as<double>();
    if (a && a["head_episodes"]) s.head_episodes = a["head_episodes"].as<uint64_t>();
  } catch (const YAML::Exception& e) {
    throw InvalidArgument(file.string() + ":" + std::to_string(e.mark.line + 1) +
                          ": not a resolved spec lithe wrote (" + e.msg + ")");
  }
  return s;
}

std::string first_difference(const std::string& a, const std::string& b, const std::string& a_name,
                             const std::string& b_name) {
  std::istringstream sa(a), sb(b);
  std::string la, lb;
  for (int line = 1;; ++line) {
    const bool ga = static_cast<bool>(std::getline(sa, la));
    const bool gb = static_cast<bool>(std::getline(sb, lb));
    if (!ga && !gb) return "";
    if (!ga || !gb || la != lb)
      return "line " + std::to_string(line) + ": '" + (ga ? la : "") + "' in " + a_name + ", '" +
             (gb ? lb : "") + "' in " + b_name;
  }
}

}  // namespace detail

namespace {

// The analysis options a study's spec gives (study_files.cpp's analysis_options, from the
// resolved spec's text).
AnalysisOptions spec_options(const detail::FolderSpec& s) {
  AnalysisOptions o;
  if (!s.windows.empty()) o.windows = s.windows;
  if (s.resamples) o.bootstrap.resamples = *s.resamples;
  if (s.seed) o.bootstrap.seed = *s.seed;
  if (s.reward_floor) o.reward_floor = *s.reward_floor;
  if (s.head_episodes) o.head_episodes = *s.head_episodes;
  return o;
}

}  // namespace

FolderInputs read_report_folder(const fs::path& dir) {
  FolderInputs in;
  const detail::FolderSpec spec = detail::read_folder_spec(dir);
  in.data = read_study_folder(dir);
  in.provenance = build_provenance();
  if (!spec.file.empty()) {
    in.provenance["spec"] = spec.text;
    if (!spec.name.empty()) in.provenance["name"] = spec.name;
    in.options = spec_options(spec);
  }
  in.transfer_episodes = spec.transfer_episodes;
  in.episodes_from = "transfer.episodes in " + spec.file.string();
  if (spec.file.empty()) {  // an older folder: its transfer runs' length says it
    for (const Curve& c : in.data.curves)
      if (c.study == Phase::transfer)
        in.transfer_episodes = std::max<uint64_t>(in.transfer_episodes, c.reward.size());
    in.episodes_from = "the longest in " + (dir / "curves.csv").string();
  }
  const fs::path previous = dir / "results.json";
  if (!fs::exists(previous)) return in;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(std::ifstream(previous));
  } catch (const nlohmann::json::exception& e) {
    throw InvalidArgument(previous.string() + ": not valid JSON (" + e.what() +
                          "); delete it to redraw with the spec's options");
  }
  // Another study's results.json (copied here, or left from a deleted spec) would lend its
  // windows and provenance to these runs.
  const nlohmann::json* recorded = j.contains("provenance") && j["provenance"].contains("spec")
                                       ? &j["provenance"]["spec"]
                                       : nullptr;
  if (!spec.file.empty() && (!recorded || !recorded->is_string() || *recorded != spec.text))
    throw InvalidArgument(
        previous.string() + " was not written for " + spec.file.string() + " (" +
        (recorded && recorded->is_string()
             ? detail::first_difference(spec.text, recorded->get<std::string>(), "spec.yaml",
                                        "results.json")
             : std::string("it records no spec")) +
        "): it is another study's; move it away to redraw with the spec's options");
  if (j.contains("provenance")) in.provenance = j["provenance"];
  if (j.contains("metrics")) in.metrics = j["metrics"];
  if (j.contains("analysis_options"))
    in.options = options_from_json(j["analysis_options"], previous.string());
  return in;
}

void check_windows(const FolderInputs& in, const std::vector<uint64_t>& windows,
                   const std::string& given_as) {
  if (in.transfer_episodes == 0) return;  // no transfer study: the windows measure nothing
  for (uint64_t w : windows)
    if (w > in.transfer_episodes)
      throw InvalidArgument(given_as + ": window " + std::to_string(w) + " is longer than the " +
                            std::to_string(in.transfer_episodes) + " episodes of a transfer run (" +
                            in.episodes_from + ")");
}

}  // namespace lithe::study
