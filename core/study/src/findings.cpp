#include "lithe/study/findings.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "lithe/sdk/error.h"
#include "lithe/study/report.h"
#include "references.h"
#include "report_util.h"

namespace lithe::study {

using detail::fixed;
using detail::json_real;
using detail::short_name;
using nlohmann::json;

namespace {

constexpr const char* kFood = "storing_food";
constexpr const char* kCupboard = "cleaning_kitchen_cupboard";
constexpr const char* kHalloween = "putting_away_Halloween_decorations";
constexpr const char* kMisplaced = "collect_misplaced_items";
constexpr const char* kDishes = "putting_dishes_away_after_cleaning";
constexpr const char* kWindow = "locking_every_window";
constexpr const char* kMicrowave = "cleaning_microwave_oven";
constexpr double kTable1Tolerance = 26.4;  // 10% of the reward range, floor -64 to 200

// "1.22 [1.15, 1.29]" from results.json's {mean, ci_low, ci_high}, as the report writes it.
std::string interval(const json& e, int digits) {
  return detail::with_interval(detail::estimate_of(e), digits);
}

// The transfer ratio matrices of the first variant, read by name.
struct Ratios {
  std::vector<std::string> sources, targets;
  json by_window;  // window -> {mean, ci_low, ci_high}
  uint64_t longest = 0;

  bool has(const std::string& s, const std::string& t) const {
    return std::count(sources.begin(), sources.end(), s) &&
           std::count(targets.begin(), targets.end(), t);
  }
  json cell(const std::string& s, const std::string& t, uint64_t w) const {
    const size_t r =
        static_cast<size_t>(std::find(sources.begin(), sources.end(), s) - sources.begin());
    const size_t c =
        static_cast<size_t>(std::find(targets.begin(), targets.end(), t) - targets.begin());
    const json& m = by_window.at(std::to_string(w));
    return {
        {"mean", m["mean"][r][c]}, {"ci_low", m["ci_low"][r][c]}, {"ci_high", m["ci_high"][r][c]}};
  }
};

Ratios ratios_of(const json& results) {
  Ratios r;
  const json& t = results.value("transfer", json::object());
  if (!t.contains("ratio")) return r;
  r.sources = t.value("sources", std::vector<std::string>{});
  r.targets = t.value("targets", std::vector<std::string>{});
  r.by_window = t["ratio"];
  for (const auto& [w, m] : r.by_window.items())
    r.longest = std::max<uint64_t>(r.longest, std::stoull(w));
  return r;
}

struct Row {
  std::string claim, measured, verdict;
};

std::string ratio_verdict(const json& e) {
  if (json_real(e["ci_low"]) > 1) return "reproduced (interval above 1)";
  if (json_real(e["ci_high"]) < 1) return "not reproduced (interval below 1)";
  return std::isnan(json_real(e["mean"])) ? "not measured" : "not reproduced (interval includes 1)";
}

// How far the learned reward is from a random policy and from the planner's return.
std::string references_text(const json& results, const std::string& activity) {
  const json& refs = results.value("references", json::object());
  if (!refs.contains(activity)) return "";
  const ReferenceResult r = detail::reference_from_json(activity, refs[activity]);
  return "; random policy " + detail::random_policy_text(r) + "; planner " +
         detail::planner_text(r.planner);
}

void table1_rows(const json& results, std::vector<Row>& rows) {
  const json& scratch = results.value("scratch", json::object());
  for (const auto& p : paper_table1()) {
    Row r{std::string("Table 1: ") + p.short_name + " scratch final reward " +
              fixed(p.final_reward, 1),
          "", "not in this study"};
    if (scratch.contains(p.activity)) {
      const json& s = scratch[p.activity];
      const double chosen = json_real(s["final_mean_reward"]);
      r.measured = "top run " + fixed(chosen, 1) + "; mean over runs " +
                   interval(s["final_over_runs"], 1) + references_text(results, p.activity);
      r.verdict =
          std::abs(chosen - p.final_reward) <= kTable1Tolerance ? "reproduced" : "not reproduced";
    }
    rows.push_back(r);
  }
}

// A claimed positive transfer s -> t: its ratio at the longest window and the verdict.
Row transfer_row(const std::string& claim, const char* s, const char* t, const Ratios& ratios) {
  Row r{short_name(s) + " -> " + short_name(t) + " " + claim, "", "not in this study"};
  if (ratios.has(s, t)) {
    const json e = ratios.cell(s, t, ratios.longest);
    r.measured = "ratio W" + std::to_string(ratios.longest) + " " + interval(e, 2);
    r.verdict = ratio_verdict(e);
  }
  return r;
}

void helps_rows(const Ratios& ratios, std::vector<Row>& rows) {
  for (const char* s : {kWindow, kMicrowave})
    for (const char* t : {kFood, kHalloween})
      rows.push_back(transfer_row("transfers positively (ratio > 1)", s, t, ratios));
}

// An encoder's cupboard-dishes similarity, or NaN when it lacks either activity.
double cupboard_dishes_similarity(const json& m) {
  const auto acts = m.value("activities", std::vector<std::string>{});
  const auto i = std::find(acts.begin(), acts.end(), kCupboard) - acts.begin();
  const auto j = std::find(acts.begin(), acts.end(), kDishes) - acts.begin();
  const auto n = static_cast<long>(acts.size());
  return i < n && j < n ? json_real(m["matrix"][i][j]) : stats::kNaN;
}

void cupboard_dishes_rows(const json& results, const Ratios& ratios, std::vector<Row>& rows) {
  Row sim{"cupboard <-> dishes similarity 0.43 (SimCSE)", "", ""};
  const json& encoders =
      results.value("similarity", json::object()).value("encoders", json::object());
  double simcse = stats::kNaN;
  for (const auto& [name, m] : encoders.items()) {
    const double v = cupboard_dishes_similarity(m);
    if (std::isnan(v)) continue;
    sim.measured += (sim.measured.empty() ? "" : "; ") + name + " " + fixed(v, 3);
    if (name == "simcse") simcse = v;
  }
  sim.verdict =
      sim.measured.empty() ? "not in this study" : "not testable without the checkpoints (SimCSE)";
  if (!std::isnan(simcse))
    sim.verdict = std::abs(simcse - 0.43) <= 0.005 ? "reproduced" : "not reproduced";
  rows.push_back(sim);
  for (const auto& [s, t] : {std::pair{kCupboard, kDishes}, std::pair{kDishes, kCupboard}})
    rows.push_back(transfer_row("transfers positively (mutual)", s, t, ratios));
  Row only{"dishes is the only source transferring positively to cupboard", "",
           "not in this study"};
  if (ratios.has(kDishes, kCupboard)) {
    std::vector<std::string> above;
    for (const auto& s : ratios.sources)
      if (s != kCupboard && json_real(ratios.cell(s, kCupboard, ratios.longest)["ci_low"]) > 1)
        above.push_back(short_name(s));
    std::string list;
    for (const auto& n : above) list += (list.empty() ? "" : ", ") + n;
    only.measured = "sources with ratio interval above 1: " + (list.empty() ? "none" : list);
    only.verdict =
        above == std::vector<std::string>{short_name(kDishes)} ? "reproduced" : "not reproduced";
  }
  rows.push_back(only);
}

// The mean ratio over a target's measured sources at window w.
double column_mean(const Ratios& ratios, const std::string& t, uint64_t w) {
  double sum = 0;
  size_t n = 0;
  for (const auto& s : ratios.sources) {
    const double v = json_real(ratios.cell(s, t, w)["mean"]);
    if (!std::isnan(v)) {
      sum += v;
      ++n;
    }
  }
  return n ? sum / static_cast<double>(n) : NAN;
}

void misplaced_row(const Ratios& ratios, std::vector<Row>& rows) {
  Row r{"misplaced gets the worst ratios (as a target)", "", "not in this study"};
  if (std::count(ratios.targets.begin(), ratios.targets.end(), kMisplaced) &&
      ratios.targets.size() > 1) {
    std::string worst;
    double low = INFINITY;
    for (const auto& t : ratios.targets) {
      const double m = column_mean(ratios, t, ratios.longest);
      r.measured +=
          (r.measured.empty() ? "mean ratio over sources, W" + std::to_string(ratios.longest) + ": "
                              : ", ") +
          short_name(t) + " " + fixed(m, 2);
      if (m < low) {
        low = m;
        worst = t;
      }
    }
    r.verdict =
        worst == kMisplaced ? "reproduced" : "not reproduced (lowest: " + short_name(worst) + ")";
  }
  rows.push_back(r);
}

void falling_row(const json& results, std::vector<Row>& rows) {
  Row r{"ratios fall from 80 to 160 episodes", "", "not in this study"};
  const json& iqm = results.value("transfer", json::object()).value("ratio_iqm", json::object());
  if (iqm.contains("80") && iqm.contains("160")) {
    r.measured =
        "IQM over pairs W80 " + interval(iqm["80"], 3) + ", W160 " + interval(iqm["160"], 3);
    const bool lower = json_real(iqm["160"]["mean"]) < json_real(iqm["80"]["mean"]);
    const bool apart = json_real(iqm["160"]["ci_high"]) < json_real(iqm["80"]["ci_low"]);
    r.verdict = lower && apart ? "reproduced"
                : lower        ? "not reproduced (lower, intervals overlap)"
                               : "not reproduced";
  }
  rows.push_back(r);
}

// The study's size: "93 scratch activities, 7636 measured (source, target) pairs of 93 sources
// and 83 targets" (pairs with a ratio at the first window).
std::string study_size(const json& results) {
  const json& t = results.value("transfer", json::object());
  const size_t activities = results.value("scratch", json::object()).size();
  std::string s = std::to_string(activities) + " scratch activities";
  if (t.contains("ratio")) {
    size_t pairs = 0;
    const json& first = t["ratio"].begin().value()["mean"];
    for (const auto& row : first)
      for (const auto& v : row) pairs += !std::isnan(json_real(v));
    s += ", " + std::to_string(pairs) + " measured (source, target) pairs of " +
         std::to_string(t.value("sources", json::array()).size()) + " sources and " +
         std::to_string(t.value("targets", json::array()).size()) + " targets";
  }
  return s;
}

// "Did similarity predict transfer?": the summary's sentence per encoder (results.json's
// `summary`, written as the report's summary reads the study).
void similarity_part(const json& results, std::ostringstream& md) {
  const json& summary = results.value("summary", json::object());
  md << "**Did language similarity predict transfer?** " << study_size(results) << ". ";
  if (!summary.contains("encoders") || summary["encoders"].empty()) {
    md << "No answer in this results.json: the study has no transfer measures, or its "
          "results.json predates the summary there (`lithe report DIR` writes it again).\n\n";
    return;
  }
  md << summary.value("scope", "")
     << " Rule: predicted when the one-sided Mantel p is below 0.05 "
        "and the Spearman interval lies above 0; no evidence when neither; weak otherwise.\n\n";
  for (const auto& sentence : summary["encoders"])
    md << "- " << sentence.get<std::string>() << "\n";
  md << "\n";
}

void claims_part(const json& results, std::ostringstream& md) {
  const Ratios ratios = ratios_of(results);
  std::vector<Row> rows;
  table1_rows(results, rows);
  helps_rows(ratios, rows);
  cupboard_dishes_rows(results, ratios, rows);
  misplaced_row(ratios, rows);
  falling_row(results, rows);
  md << "Verdict rules: a Table 1 figure is reproduced when lithe's top run is within "
     << fixed(kTable1Tolerance, 1)
     << " (10% of the reward range, -64 to 200) of the paper's; a claimed positive transfer when "
        "its ratio's interval lies above 1; the similarity 0.43 needs SimCSE (within 0.005); "
        "\"misplaced worst\" when its mean ratio over sources is the lowest of the targets; "
        "\"ratios fall\" when the interquartile mean at 160 episodes is below that at 80 with "
        "disjoint intervals. A claim whose activities the study lacks is \"not in this "
        "study\".\n\n";
  md << "| paper's claim | lithe's measurement | verdict |\n| --- | --- | --- |\n";
  for (const auto& r : rows)
    md << "| " << r.claim << " | " << (r.measured.empty() ? "–" : r.measured) << " | " << r.verdict
       << " |\n";
  md << "\n";
}

}  // namespace

std::string findings_markdown(const json& results, const std::string& source,
                              const FindingsParts& parts) {
  if (!results.is_object() || !results.contains("lithe_results"))
    throw InvalidArgument(source + ": not a study's results.json (no lithe_results)");
  std::ostringstream md;
  const json& prov = results.value("provenance", json::object());
  md << "Generated by `lithe findings " << source << "` from its results.json (lithe "
     << prov.value("lithe_version", "?") << ", revision " << prov.value("git_revision", "?")
     << "); transfer claims read the first variant at the longest window, 95% intervals over "
        "seeds.\n\n";
  if (parts.claims) claims_part(results, md);
  if (parts.similarity) similarity_part(results, md);
  return md.str();
}

std::string findings_begin(const std::string& block) {
  return "<!-- lithe findings" + (block.empty() ? "" : " " + block) +
         ": begin (generated, do not edit) -->";
}

std::string findings_end(const std::string& block) {
  return "<!-- lithe findings" + (block.empty() ? "" : " " + block) + ": end -->";
}

std::string replace_findings(const std::string& document, const std::string& section,
                             const std::string& block_name) {
  const std::string open = findings_begin(block_name), close = findings_end(block_name);
  const size_t begin = document.find(open);
  const size_t end = document.find(close);
  const std::string block = open + "\n" + section + close;
  if (begin == std::string::npos && end == std::string::npos)
    return document + (document.empty() || document.back() == '\n' ? "" : "\n") + "\n" + block +
           "\n";
  if (begin == std::string::npos || end == std::string::npos || end < begin)
    throw InvalidArgument("the findings markers must both be there, begin before end (" + open +
                          " ... " + close + ")");
  return document.substr(0, begin) + block + document.substr(end + close.size());
}

}  // namespace lithe::study
