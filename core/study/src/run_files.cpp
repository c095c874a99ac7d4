#include "run_files.h"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include "lithe/host/files.h"
#include "lithe/host/spec_error.h"
#include "run_inputs.h"

namespace lithe::study::detail {

namespace fs = std::filesystem;

namespace {

// One row of episodes.csv: the fields the statistics need.
struct EpisodeRow {
  uint64_t total_steps = 0;
  double reward = 0, length = 0, invalid = 0;
  bool success = false;
};

EpisodeRow parse_row(const fs::path& csv, const std::string& line, uint64_t number) {
  std::vector<std::string> f;
  std::istringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) f.push_back(cell);
  try {
    if (f.size() != 9) throw std::invalid_argument("columns");
    return EpisodeRow{std::stoull(f[1]), std::stod(f[2]), std::stod(f[3]), std::stod(f[6]),
                      f[4] == "1"};
  } catch (const std::exception&) {
    throw Error(csv.string() + ":" + std::to_string(number) + ": not an episode row: '" +
                line.substr(0, 80) + "'");
  }
}

}  // namespace

// The run's figures, from the episode file as it is on disk: two streaming passes (the second
// for the last 10%), so memory does not grow with the number of episodes.
RunStats stats_of(const fs::path& csv) {
  RunStats s;
  double invalid = 0, length = 0;
  std::string line;
  {
    std::ifstream in(csv);
    if (!in || !std::getline(in, line)) throw Error("cannot read " + csv.string());
    for (uint64_t n = 2; std::getline(in, line); ++n) {
      const EpisodeRow r = parse_row(csv, line, n);
      ++s.episodes;
      s.steps = r.total_steps;
      s.mean_reward += r.reward;
      s.success_rate += r.success ? 1 : 0;
      invalid += r.invalid;
      length += r.length;
    }
  }
  if (s.episodes == 0) return s;
  const double n = static_cast<double>(s.episodes);
  s.mean_reward /= n;
  s.success_rate /= n;
  s.mean_length = length / n;
  s.invalid_rate = length > 0 ? invalid / length : 0;
  // "At the end of training": the last 10% of episodes (at least one).
  const uint64_t tail = std::max<uint64_t>(1, s.episodes / 10);
  std::ifstream in(csv);
  std::getline(in, line);
  for (uint64_t i = 0; std::getline(in, line); ++i)
    if (i >= s.episodes - tail) s.final_reward += parse_row(csv, line, i + 2).reward;
  s.final_reward /= static_cast<double>(tail);
  return s;
}

nlohmann::json stats_json(const RunStats& s) {
  return {{"episodes", s.episodes},         {"steps", s.steps},
          {"mean_reward", s.mean_reward},   {"final_reward", s.final_reward},
          {"success_rate", s.success_rate}, {"invalid_action_rate", s.invalid_rate},
          {"mean_length", s.mean_length}};
}

RunStats stats_from_json(const nlohmann::json& j) {
  RunStats s;
  s.episodes = j.at("episodes");
  s.steps = j.at("steps");
  s.mean_reward = j.at("mean_reward");
  s.final_reward = j.at("final_reward");
  s.success_rate = j.at("success_rate");
  s.invalid_rate = j.at("invalid_action_rate");
  s.mean_length = j.at("mean_length");
  return s;
}

namespace {

[[noreturn]] void refuse(const fs::path& dir, const std::string& why) {
  throw host::SpecError(host::SourceLocation{(dir / "result.json").string(), 0, 0}, "",
                        why + "; delete the run folder " + dir.string() +
                            " to redo the run, or choose another --out");
}

// Why the recorded inputs are not `want`'s ("" when they are): a newer result.json records its
// inputs' digest, an older one the whole resolved spec's.
std::string inputs_differ(const fs::path& dir, const nlohmann::json& j, const RunIdentity& want,
                          const std::function<nlohmann::json()>& inputs) {
  if (j.contains("inputs_digest")) {
    if (j.at("inputs_digest") == want.inputs_digest) return "";
    const std::string d = first_input_difference(j.value("inputs", nlohmann::json()), inputs());
    return "its inputs changed (" + (d.empty() ? std::string("digest") : d) + ")";
  }
  if (!j.contains("spec_digest"))
    refuse(dir, "records no inputs (written by an older lithe?), so it cannot be verified");
  if (want.spec_digest && want.spec_digest->matches(j.at("spec_digest").get<std::string>()))
    return "";
  return "made by an older lithe under another spec (digest " +
         j.at("spec_digest").get<std::string>() + "), which records no inputs to compare";
}

// The checksums result.json records of the run's files; a missing or changed one: redo.
std::string files_differ(const fs::path& dir, const nlohmann::json& j) {
  for (const auto& [name, key] :
       {std::pair<std::string, std::string>{"episodes.csv", "episodes_checksum"},
        {"policy", "policy_checksum"}}) {
    if (name == "policy" && !j.value("policy_kept", true)) continue;  // keep_policies
    const fs::path f = dir / name;
    if (!fs::exists(f)) return f.string() + " is missing";
    const std::string sum = host::checksum(f, j.at(key).get<std::string>());
    if (sum != j.at(key))
      return f.string() + " does not match the checksum its result.json records (" + sum +
             ", recorded " + j.at(key).get<std::string>() + "): truncated or replaced";
  }
  return "";
}

}  // namespace

Verified check_identity(const fs::path& dir, const RunIdentity& want,
                        const std::function<nlohmann::json()>& inputs) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(host::read_text(dir / "result.json"));
  } catch (const nlohmann::json::exception& e) {
    refuse(dir, std::string("not valid JSON (") + e.what() + ")");
  }
  try {
    if (j.at("activity") != want.activity)
      refuse(dir, "belongs to activity '" + j.at("activity").get<std::string>() + "', not '" +
                      want.activity + "'");
    if (j.at("job") != want.job)
      refuse(dir,
             "belongs to run '" + j.at("job").get<std::string>() + "', not '" + want.job + "'");
    if (j.at("run") != want.run)
      refuse(dir, "belongs to run " + j.at("run").dump() + ", not run " + std::to_string(want.run));
    const std::string why = inputs_differ(dir, j, want, inputs);
    if (!why.empty()) return Verified{std::nullopt, {}, why, true};
    return Verified{std::nullopt, std::move(j), "", false};
  } catch (const nlohmann::json::exception& e) {
    refuse(dir, std::string("lacks a field or has a wrong type (") + e.what() + ")");
  }
}

Verified verify_run(const fs::path& dir, const RunIdentity& want, bool check_source,
                    const std::function<nlohmann::json()>& inputs) {
  Verified v = check_identity(dir, want, inputs);
  if (!v.redo_reason.empty()) return v;
  const nlohmann::json& j = v.result;
  try {
    v.redo_reason = files_differ(dir, j);
    if (v.redo_reason.empty() && check_source &&
        j.value("source_policy_checksum", "") != want.source_checksum)
      v.redo_reason = (dir / "result.json").string() + " was trained from another source policy (" +
                      j.value("source_policy_checksum", "none") + ", now " + want.source_checksum +
                      ")";
    if (v.redo_reason.empty()) v.stats = stats_from_json(j.at("stats"));
    return v;
  } catch (const nlohmann::json::exception& e) {
    refuse(dir, std::string("lacks a field or has a wrong type (") + e.what() + ")");
  }
}

// A complete run's learning curve, read back from its episodes.csv.
Curve read_curve(const fs::path& dir, Curve c) {
  const fs::path csv = dir / "episodes.csv";
  std::ifstream in(csv);
  std::string line;
  if (!in || !std::getline(in, line)) throw Error("cannot read " + csv.string());
  for (uint64_t n = 2; std::getline(in, line); ++n) {
    const EpisodeRow r = parse_row(csv, line, n);
    c.reward.push_back(r.reward);
    c.steps.push_back(r.total_steps);
    c.success.push_back(r.success ? 1 : 0);
  }
  return c;
}

}  // namespace lithe::study::detail
