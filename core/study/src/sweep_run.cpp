// Running a sweep (sweep.h): every setting a study of its own below settings/, their runs in one
// batch per phase, then the sweep's results.json and report.md: the best setting per activity.
#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>

#include "lithe/host/files.h"
#include "lithe/host/spec_error.h"
#include "lithe/study/executor.h"
#include "lithe/study/report.h"
#include "lithe/study/sweep.h"
#include "report_util.h"
#include "run_studies.h"

namespace lithe::study {

namespace fs = std::filesystem;
using namespace detail;

namespace {

std::string emit(const YAML::Node& n) {
  YAML::Emitter e;
  e << n;
  return std::string(e.c_str()) + "\n";
}

// What <out>/spec.yaml records: the sweep as given and each setting's values and spec digest,
// so a folder resumes only under the same sweep of the same settings.
std::string sweep_spec_text(const Sweep& sw, const std::vector<StudyState>& states) {
  YAML::Node n;
  n["lithe"] = kSpecVersion;
  n["name"] = sw.name;
  n["sweep"] = YAML::Load(sw.block);
  for (size_t i = 0; i < sw.settings.size(); ++i) {
    YAML::Node s;
    s["setting"] = sw.settings[i].index;
    s["folder"] = sw.settings[i].folder;
    for (const auto& [k, v] : sw.settings[i].values) s["values"][k] = v;
    s["spec_digest"] = host::TextChecksum(states[i].resolved).str();
    n["settings"].push_back(s);
  }
  return emit(n);
}

nlohmann::json sweep_json(const Sweep& sw) {
  nlohmann::json settings = nlohmann::json::array();
  for (const auto& s : sw.settings) {
    nlohmann::json values = nlohmann::json::object();
    for (const auto& [k, v] : s.values) values[k] = v;
    settings.push_back({{"setting", s.index}, {"folder", s.folder}, {"values", values}});
  }
  return {{"mode", sw.mode}, {"samples", sw.samples}, {"seed", sw.seed},
          {"keys", sw.keys}, {"block", sw.block},     {"settings", settings}};
}

void add_outcome(StudyOutcome& sum, const StudyOutcome& o) {
  sum.runs_total += o.runs_total;
  sum.runs_done += o.runs_done;
  sum.runs_resumed += o.runs_resumed;
  sum.references_total += o.references_total;
  sum.references_done += o.references_done;
  sum.references_resumed += o.references_resumed;
  sum.runs_redone += o.runs_redone;
  sum.failures.insert(sum.failures.end(), o.failures.begin(), o.failures.end());
  sum.missing.insert(sum.missing.end(), o.missing.begin(), o.missing.end());
  sum.figures += o.figures;
  if (sum.figures_note.empty()) sum.figures_note = o.figures_note;
  sum.interrupted = sum.interrupted || o.interrupted;
  sum.runs_interrupted += o.runs_interrupted;
}

}  // namespace

StudyOutcome run_sweep(const Sweep& sw, const host::Registry& reg, const RunOptions& opt) {
  const bool writer = writes_results();
  std::optional<host::FolderLock> lock;
  if (writer) {
    fs::create_directories(opt.out);
    lock.emplace(opt.out);  // the whole sweep: its settings' folders are below it
  }
  std::vector<StudyState> states(sw.settings.size());
  for (size_t i = 0; i < sw.settings.size(); ++i) {
    states[i].spec = &sw.settings[i].spec;
    states[i].out = opt.out / sw.settings[i].folder;
    states[i].job_prefix = sw.settings[i].folder + "/";
    states[i].resolved = resolved_spec_text(*states[i].spec, reg);
  }
  const std::string text = sweep_spec_text(sw, states);
  const fs::path spec_file = opt.out / "spec.yaml";
  if (writer) check_same_spec(sw.settings.front().spec, opt.out, spec_file, text);
  for (StudyState& st : states) prepare_study(st, reg, false);
  if (writer && !fs::exists(spec_file)) host::write_file_atomic(spec_file, text);

  std::vector<StudyState*> all;
  all.reserve(states.size());
  for (StudyState& st : states) all.push_back(&st);
  run_studies(all, reg, opt, sw.name);
  StudyOutcome sum;
  if (!writer) {
    for (const StudyState& st : states) add_outcome(sum, st.outcome);
    return sum;
  }
  for (StudyState& st : states) {
    finish_study(st, reg, opt);
    add_outcome(sum, st.outcome);
  }
  nlohmann::json provenance = build_provenance();
  provenance["name"] = sw.name;
  provenance["study"] = "sweep";
  provenance["spec"] = text;
  try {
    write_sweep_outputs(opt.out, sweep_json(sw), provenance);
  } catch (const std::exception& e) {
    sum.failures.push_back(std::string("sweep summary: ") + e.what());
  }
  return sum;
}

namespace {

// One row of the sweep's tables: a measure of one activity (and variant) under one setting.
struct Spread {
  std::vector<double> per_seed;  // the measure of each seed (run index), in index order
  double mean = 0, sd = 0, min = 0, max = 0;
};

Spread spread_of(std::vector<double> v) {
  Spread s;
  s.per_seed = std::move(v);
  const auto n = static_cast<double>(s.per_seed.size());
  for (double x : s.per_seed) s.mean += x / n;
  for (double x : s.per_seed) s.sd += (x - s.mean) * (x - s.mean);
  s.sd = s.per_seed.size() > 1 ? std::sqrt(s.sd / (n - 1)) : 0.0;
  s.min = *std::min_element(s.per_seed.begin(), s.per_seed.end());
  s.max = *std::max_element(s.per_seed.begin(), s.per_seed.end());
  return s;
}

// (phase, activity, variant) -> the measure per seed: a scratch run's final reward; for a
// transfer learner, its final reward averaged over the sources of that seed index.
using RowKey = std::tuple<std::string, std::string, std::string>;
std::map<RowKey, Spread> measures(const StudyData& data, double fraction) {
  std::map<RowKey, std::map<uint64_t, double>> scratch;
  std::map<RowKey, std::map<uint64_t, std::pair<double, int>>> transfer;
  for (const Curve& c : data.curves) {
    if (c.reward.empty()) continue;
    const double f = final_reward(c.reward, fraction);
    if (c.study == Phase::scratch) {
      scratch[{"scratch", c.target, ""}][c.run] = f;
    } else if (!c.source.empty()) {
      auto& [total, count] = transfer[{"transfer", c.target, c.variant}][c.run];
      total += f;
      ++count;
    }
  }
  std::map<RowKey, Spread> out;
  for (const auto& [key, runs] : scratch) {
    std::vector<double> v;
    for (const auto& [run, f] : runs) v.push_back(f);
    out[key] = spread_of(v);
  }
  for (const auto& [key, runs] : transfer) {
    std::vector<double> v;
    for (const auto& [run, tc] : runs) v.push_back(tc.first / tc.second);
    out[key] = spread_of(v);
  }
  return out;
}

nlohmann::json spread_json(const RowKey& k, const Spread& s) {
  return {{"phase", std::get<0>(k)},
          {"activity", std::get<1>(k)},
          {"variant", std::get<2>(k).empty() ? nlohmann::json() : nlohmann::json(std::get<2>(k))},
          {"seeds", s.per_seed.size()},
          {"mean", s.mean},
          {"sd", s.sd},
          {"min", s.min},
          {"max", s.max},
          {"per_seed", s.per_seed}};
}

const char* kMeasure =
    "final reward: the mean episode reward over the last 10% of a run's episodes (at least "
    "one); scratch: of each scratch run; transfer: of each fine-tuned learner, averaged over "
    "its sources. Per setting: mean, sample standard deviation, min and max over the seeds "
    "(train.runs runs, transfer.seeds seed indices). Best: the highest mean, the lowest setting "
    "on ties.";

std::string values_text(const nlohmann::json& values) {
  std::string s;
  for (const auto& [k, v] : values.items())
    s += (s.empty() ? "" : ", ") + k + "=" + v.get<std::string>();
  return s;
}

void write_sweep_report(const fs::path& out, const nlohmann::json& r) {
  std::ostringstream md;
  md << "# lithe sweep report: " << r["provenance"].value("name", std::string("sweep")) << "\n\n"
     << r["sweep"]["settings"].size() << " settings (" << r["sweep"]["mode"].get<std::string>()
     << " over " << r["sweep"]["keys"].size() << " keys); each is a study of its own, with its "
     << "report, in its folder.\n\nMeasure: " << kMeasure << "\n\n## Best setting per activity\n\n"
     << "| phase | activity | variant | setting | values | mean | sd | min–max | seeds |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  auto row = [&](const nlohmann::json& b, const std::string& setting, const std::string& values) {
    md << "| " << b["phase"].get<std::string>() << " | " << b["activity"].get<std::string>()
       << " | " << (b["variant"].is_null() ? "–" : b["variant"].get<std::string>()) << " | "
       << setting << " | " << values << " | " << fixed(b["mean"], 2) << " | " << fixed(b["sd"], 2)
       << " | " << fixed(b["min"], 2) << "–" << fixed(b["max"], 2) << " | "
       << b["seeds"].get<size_t>() << " |\n";
  };
  for (const auto& b : r["best"])
    row(b,
        "[" + b["folder"].get<std::string>() + "](" + b["folder"].get<std::string>() +
            "/report.md)",
        values_text(b["values"]));
  md << "\n## Every setting\n\n"
     << "| phase | activity | variant | setting | values | mean | sd | min–max | seeds |\n"
     << "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& s : r["settings"])
    for (const auto& m : s["measures"])
      row(m, std::to_string(s["setting"].get<size_t>()), values_text(s["values"]));
  md << "\n## Missing\n\n";
  if (r["missing"].empty()) md << "Nothing: every setting has its curves.\n";
  for (const auto& m : r["missing"]) md << "- " << m.get<std::string>() << "\n";
  host::write_file_atomic(out / "report.md", md.str());
}

}  // namespace

nlohmann::json write_sweep_outputs(const fs::path& out, const nlohmann::json& sweep,
                                   const nlohmann::json& provenance) {
  const double fraction = AnalysisOptions().final_fraction;
  nlohmann::json r{
      {"lithe_results", 1}, {"provenance", provenance}, {"sweep", sweep}, {"measure", kMeasure}};
  r["settings"] = nlohmann::json::array();
  r["missing"] = nlohmann::json::array();
  std::map<RowKey, std::pair<size_t, Spread>> best;  // the best setting (index into settings)
  for (size_t i = 0; i < sweep.at("settings").size(); ++i) {
    const nlohmann::json& s = sweep["settings"][i];
    nlohmann::json row{{"setting", s.at("setting")},
                       {"folder", s.at("folder")},
                       {"values", s.at("values")},
                       {"measures", nlohmann::json::array()}};
    std::map<RowKey, Spread> m;
    try {
      m = measures(read_study_folder(out / s.at("folder").get<std::string>()), fraction);
    } catch (const std::exception& e) {
      r["missing"].push_back(s.at("folder").get<std::string>() + ": " + e.what());
    }
    for (const auto& [key, spread] : m) {
      row["measures"].push_back(spread_json(key, spread));
      auto it = best.find(key);
      if (it == best.end() || spread.mean > it->second.second.mean) best[key] = {i, spread};
    }
    r["settings"].push_back(row);
  }
  r["best"] = nlohmann::json::array();
  for (const auto& [key, b] : best) {
    nlohmann::json j = spread_json(key, b.second);
    const nlohmann::json& s = sweep["settings"][b.first];
    j["setting"] = s["setting"];
    j["folder"] = s["folder"];
    j["values"] = s["values"];
    r["best"].push_back(j);
  }
  write_sweep_report(out, r);
  host::write_file_atomic(out / "results.json", r.dump(2) + "\n");
  return r;
}

}  // namespace lithe::study
