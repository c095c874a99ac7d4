#include "study_files.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <tuple>
#include <utility>

#include "csv_number.h"
#include "lithe/host/files.h"
#include "lithe/study/report.h"
#include "run_inputs.h"

namespace lithe::study::detail {

namespace fs = std::filesystem;

namespace {

// Mean and sample standard deviation over runs of each run's figures.
ActivitySummary summarize(const std::string& activity, const std::vector<RunStats>& done) {
  auto mean_sd = [&](double RunStats::*field) {
    double m = 0, v = 0;
    for (const auto& s : done) m += s.*field;
    m /= static_cast<double>(std::max<size_t>(1, done.size()));
    for (const auto& s : done) v += (s.*field - m) * (s.*field - m);
    const double sd = done.size() > 1 ? std::sqrt(v / static_cast<double>(done.size() - 1)) : 0.0;
    return std::make_pair(m, sd);
  };
  ActivitySummary a;
  a.activity = activity;
  a.runs = done.size();
  std::tie(a.mean_reward, a.mean_reward_sd) = mean_sd(&RunStats::mean_reward);
  std::tie(a.final_reward, a.final_reward_sd) = mean_sd(&RunStats::final_reward);
  a.success_rate = mean_sd(&RunStats::success_rate).first;
  a.invalid_action_rate = mean_sd(&RunStats::invalid_rate).first;
  return a;
}

void write_summary(const fs::path& out, const std::vector<ActivitySummary>& rows) {
  std::string csv =
      "activity,runs,mean_reward,mean_reward_sd,final_reward,final_reward_sd,success_rate,"
      "invalid_action_rate\n";
  nlohmann::json json = nlohmann::json::array();
  for (const auto& r : rows) {
    csv += r.activity + "," + std::to_string(r.runs) + "," + detail::csv_number(r.mean_reward) +
           "," + detail::csv_number(r.mean_reward_sd) + "," + detail::csv_number(r.final_reward) +
           "," + detail::csv_number(r.final_reward_sd) + "," + detail::csv_number(r.success_rate) +
           "," + detail::csv_number(r.invalid_action_rate) + "\n";
    json.push_back({{"activity", r.activity},
                    {"runs", r.runs},
                    {"mean_reward", r.mean_reward},
                    {"mean_reward_sd", r.mean_reward_sd},
                    {"final_reward", r.final_reward},
                    {"final_reward_sd", r.final_reward_sd},
                    {"success_rate", r.success_rate},
                    {"invalid_action_rate", r.invalid_action_rate}});
  }
  host::write_file_atomic(out / "summary.csv", csv);
  host::write_file_atomic(out / "summary.json", json.dump(2) + "\n");
}

// What every results.json records about where its numbers came from.
nlohmann::json study_provenance(const Spec& spec, const host::Registry& reg,
                                const std::string& resolved, const StudyPlan& plan) {
  nlohmann::json p = build_provenance();
  p["name"] = spec.name;
  p["study"] = name(spec.study);
  p["spec"] = resolved;
  auto plugin = [&](Kind k, const PluginChoice& c) { return plugin_identity(k, c, reg); };
  nlohmann::json plugins;
  if (!spec.simulator.name.empty()) plugins["simulator"] = plugin(Kind::Simulator, spec.simulator);
  if (!spec.encoder.name.empty()) plugins["encoder"] = plugin(Kind::Encoder, spec.encoder);
  if (!spec.learner.name.empty()) plugins["learner"] = plugin(Kind::Learner, spec.learner);
  plugins["activities"] = nlohmann::json::array();
  for (const auto& a : spec.activities) {
    nlohmann::json j = plugin(Kind::Activity, a.plugin);
    j["activity"] = a.label;
    plugins["activities"].push_back(j);
  }
  plugins["encoders"] = nlohmann::json::array();
  for (const auto& e : spec.encoders) {
    nlohmann::json j = plugin(Kind::Encoder, e.plugin);
    j["label"] = e.label;
    plugins["encoders"].push_back(j);
  }
  p["plugins"] = plugins;
  nlohmann::json seeds;
  seeds["spec"] = spec.seed;
  seeds["bootstrap"] = spec.analysis.seed;
  for (const auto& r : plan.scratch) seeds["scratch"][r.target].push_back(r.id.seed);
  std::vector<int64_t> transfer_seeds;
  for (const auto& r : plan.transfer)
    if (r.source.empty() && r.target == spec.transfer.targets.front())
      transfer_seeds.push_back(r.id.seed);
  if (spec.runs_transfer()) seeds["transfer"] = transfer_seeds;
  p["seeds"] = seeds;
  return p;
}

AnalysisOptions analysis_options(const Spec& spec) {
  AnalysisOptions o;
  if (spec.runs_transfer()) o.windows = spec.transfer.windows;
  o.reward_floor = spec.analysis.reward_floor;
  o.head_episodes = spec.analysis.head_episodes;
  o.bootstrap.resamples = spec.analysis.resamples;
  o.bootstrap.seed = spec.analysis.seed;
  return o;
}

nlohmann::json count_json(const CacheCount& c) {
  const double h = static_cast<double>(c.hits), m = static_cast<double>(c.misses);
  return {{"encoder", c.encoder},
          {"runs", c.runs},
          {"hits", c.hits},
          {"misses", c.misses},
          {"hit_rate", h + m > 0 ? h / (h + m) : 0.0}};
}

// excluded.csv: each activity a rule of the spec left out (activity, rule, reason: the last
// column, commas and all, as in failures.csv), and the same list for the provenance.
nlohmann::json write_left_out(const fs::path& out, const std::vector<LeftOut>& left_out) {
  std::string csv = "activity,rule,reason\n";
  nlohmann::json j = nlohmann::json::array();
  for (const LeftOut& l : left_out) {
    std::string reason = l.reason;
    std::replace(reason.begin(), reason.end(), '\n', ' ');
    csv += l.activity + "," + l.rule + "," + reason + "\n";
    j.push_back({{"activity", l.activity}, {"rule", l.rule}, {"reason", l.reason}});
  }
  host::write_file_atomic(out / "excluded.csv", csv);
  return j;
}

}  // namespace

// An interrupted study writes only summary.*: what an earlier attempt left of the analysis
// (results.json first: its presence says all else is complete) would claim runs not done.
void remove_study_claims(const fs::path& out) {
  for (const char* f : {"results.json", "report.html", "report.md", "curves.csv", "similarity.csv",
                        "failures.csv", "excluded.csv", "references.json"})
    fs::remove(out / f);
}

void CacheTotals::add_run(const std::string& encoder, Phase phase, const nlohmann::json& counters) {
  if (!counters.is_object()) return;
  if (!policy) policy = CacheCount{encoder, 0, 0, 0};
  CacheCount& in_phase = phases[name(phase)];
  for (CacheCount* c : {&*policy, &in_phase}) {
    ++c->runs;
    c->hits += counters.at("hits").get<uint64_t>();
    c->misses += counters.at("misses").get<uint64_t>();
    c->max_bytes = std::max(c->max_bytes, counters.value("bytes", uint64_t{0}));
  }
}

nlohmann::json CacheTotals::json() const {
  nlohmann::json j = nlohmann::json::object();
  if (policy) {
    j["policy"] = count_json(*policy);
    for (const auto& [phase, c] : phases) {
      nlohmann::json pj = count_json(c);
      pj.erase("encoder");
      pj["max_bytes"] = c.max_bytes;
      j["policy"]["phases"][phase] = pj;
    }
  }
  for (const auto& [label, c] : similarity) j["similarity"][label] = count_json(c);
  return j;
}

void write_study_files(const fs::path& out, const Spec& spec, const host::Registry& reg,
                       const std::string& resolved, const StudyPlan& plan,
                       const StudyResults& results, std::ostream* progress, StudyOutcome& outcome) {
  try {
    if (spec.runs_scratch()) {
      for (const ActivityChoice* a : spec.scratch_activities()) {
        auto it = results.scratch_stats.find(a->label);
        outcome.summary.push_back(summarize(
            a->label, it == results.scratch_stats.end() ? std::vector<RunStats>{} : it->second));
      }
      write_summary(out, outcome.summary);
    }
    if (outcome.interrupted) {
      remove_study_claims(out);
      return;
    }
    write_inputs(out, results.data);
    nlohmann::json metrics{{"encoder_cache", results.cache.json()}};
    nlohmann::json provenance = study_provenance(spec, reg, resolved, plan);
    if (!results.left_out.empty()) provenance["excluded"] = write_left_out(out, results.left_out);
    ReportOutcome r =
        write_outputs(out, results.data, analysis_options(spec), provenance, progress, metrics);
    outcome.missing = r.analysis.missing;
    outcome.figures = r.figures.size();
    if (r.figures_failed)
      outcome.failures.push_back("figures: " + r.figures_note);
    else
      outcome.figures_note = r.figures_note;
  } catch (const std::exception& e) {
    outcome.failures.push_back(std::string("summary: ") + e.what());
  }
}

}  // namespace lithe::study::detail
