#include "lithe/study/report.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>
#include <sstream>

#include "lithe/host/files.h"
#include "lithe/sdk/abi.h"
#include "lithe/sdk/error.h"
#include "lithe_git_revision.h"
#include "references.h"
#include "report_util.h"
#include "summary.h"

namespace lithe::study {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;
using stats::Estimate;

const std::vector<PaperFinal>& paper_table1() {
  static const std::vector<PaperFinal> table{
      {"storing_food", "food", -8.5},
      {"cleaning_kitchen_cupboard", "cupboard", -34.5},
      {"putting_away_Halloween_decorations", "halloween", 1.1},
      {"collect_misplaced_items", "misplaced", 4.0},
      {"putting_dishes_away_after_cleaning", "dishes", -7.0},
      {"locking_every_window", "window", 196.0},
      {"cleaning_microwave_oven", "microwave", 189.0},
  };
  return table;
}

using namespace detail;

namespace {

std::string matrix_csv(const std::vector<std::string>& rows, const std::vector<std::string>& cols,
                       const std::function<double(size_t, size_t)>& cell) {
  std::string s = "source";
  for (const auto& c : cols) s += "," + c;
  s += "\n";
  for (size_t r = 0; r < rows.size(); ++r) {
    s += rows[r];
    for (size_t c = 0; c < cols.size(); ++c) s += "," + number(cell(r, c));
    s += "\n";
  }
  return s;
}

// --- JSON ------------------------------------------------------------------------------------

ojson matrix_json(const EstimateMatrix& m) {
  ojson mean = ojson::array(), low = ojson::array(), high = ojson::array();
  for (const auto& row : m) {
    ojson a = ojson::array(), b = ojson::array(), c = ojson::array();
    for (const auto& e : row) {
      a.push_back(json_number(e.value));
      b.push_back(json_number(e.low));
      c.push_back(json_number(e.high));
    }
    mean.push_back(a);
    low.push_back(b);
    high.push_back(c);
  }
  return {{"mean", mean}, {"ci_low", low}, {"ci_high", high}};
}

ojson by_window(const std::map<uint64_t, EstimateMatrix>& m) {
  ojson j = ojson::object();
  for (const auto& [w, mat] : m) j[std::to_string(w)] = matrix_json(mat);
  return j;
}

ojson variant_json(const VariantMeasures& m) {
  ojson iqm = ojson::object();
  for (const auto& [w, e] : m.ratio_iqm) iqm[std::to_string(w)] = estimate_json(e);
  return {{"ratio", by_window(m.ratio)},
          {"ratio_iqm", iqm},
          {"jump_start", matrix_json(m.jump_start)},
          {"final_gain", by_window(m.final_gain)},
          {"forgetting", by_window(m.forgetting)},
          {"threshold_episodes", by_window(m.threshold_episodes)},
          {"threshold_steps", by_window(m.threshold_steps)},
          {"threshold_gain", by_window(m.threshold_gain)},
          {"censored", by_window(m.censored)},
          {"success_area", by_window(m.success_area)},
          {"length_ratio", by_window(m.length_ratio)}};
}

// The pairs whose ratio interval excludes 1, per window: [{source, target, mean, ci_low,
// ci_high}], the ones above 1 first.
ojson decisive_json(const Analysis& a, const VariantMeasures& m) {
  ojson j = ojson::object();
  for (const auto& [w, mat] : m.ratio) {
    ojson list = ojson::array();
    for (const auto& p : ratios_excluding_one(a, mat))
      list.push_back({{"source", p.source},
                      {"target", p.target},
                      {"mean", json_number(p.estimate.value)},
                      {"ci_low", json_number(p.estimate.low)},
                      {"ci_high", json_number(p.estimate.high)}});
    j[std::to_string(w)] = list;
  }
  return j;
}

ojson by_window(const std::map<uint64_t, Estimate>& m) {
  ojson j = ojson::object();
  for (const auto& [w, e] : m) j[std::to_string(w)] = estimate_json(e);
  return j;
}

ojson baseline_json(const std::vector<BaselineMeasures>& bs) {
  ojson j = ojson::object();
  for (const auto& b : bs) {
    ojson censored = ojson::object();
    for (const auto& [w, c] : b.censored) censored[std::to_string(w)] = json_number(c);
    j[b.target] = {{"threshold", json_number(b.threshold)},
                   {"threshold_episodes", by_window(b.threshold_episodes)},
                   {"threshold_steps", by_window(b.threshold_steps)},
                   {"censored", censored},
                   {"success_area", by_window(b.success_area)},
                   {"length_area", by_window(b.length_area)}};
  }
  return j;
}

ojson similarity_json(const SimilarityMatrix& s) {
  ojson m = ojson::array();
  for (const auto& row : s.values) {
    ojson r = ojson::array();
    for (double v : row) r.push_back(json_number(v));
    m.push_back(r);
  }
  return {{"activities", s.activities}, {"matrix", m}};
}

}  // namespace

// --- provenance and options ------------------------------------------------------------------

nlohmann::json build_provenance() {
  return {{"lithe_version", LITHE_VERSION},
          {"sdk_abi_version", LITHE_SDK_ABI_VERSION},
          {"git_revision", LITHE_GIT_REVISION},
          {"compiler", std::string(
#if defined(__clang__)
                           "clang "
#elif defined(__GNUC__)
                           "gcc "
#endif
                           ) +
                           __VERSION__}};
}

nlohmann::json options_json(const AnalysisOptions& o) {
  return {{"windows", o.windows},
          {"reward_floor", o.reward_floor},
          {"head_episodes", o.head_episodes},
          {"final_fraction", o.final_fraction},
          {"bootstrap_resamples", o.bootstrap.resamples},
          {"bootstrap_seed", o.bootstrap.seed},
          {"confidence", o.bootstrap.confidence},
          {"permutations", o.permutations},
          {"threshold_fraction", o.threshold_fraction}};
}

AnalysisOptions options_from_json(const nlohmann::json& j, const std::string& file) {
  AnalysisOptions o;
  try {
    o.windows = j.at("windows").get<std::vector<uint64_t>>();
    o.reward_floor = j.at("reward_floor").get<double>();
    o.head_episodes = j.at("head_episodes").get<uint64_t>();
    o.final_fraction = j.at("final_fraction").get<double>();
    o.bootstrap.resamples = j.at("bootstrap_resamples").get<uint64_t>();
    o.bootstrap.seed = j.at("bootstrap_seed").get<uint64_t>();
    o.bootstrap.confidence = j.at("confidence").get<double>();
    // Absent from a results.json an older lithe wrote: the defaults it did not know.
    o.permutations = j.value("permutations", o.permutations);
    o.threshold_fraction = j.value("threshold_fraction", o.threshold_fraction);
  } catch (const nlohmann::json::exception& e) {
    throw InvalidArgument(file + ": analysis_options: " + e.what());
  }
  return o;
}

// --- results.json and matrices ---------------------------------------------------------------

namespace {

// Matrices as CSV, one file per measure, variant, window and statistic; returns their names.
std::set<std::string> write_matrices(const fs::path& dir, const Analysis& a,
                                     const StudyData& data) {
  std::set<std::string> written;
  auto write = [&](const std::string& stem, const std::string& text) {
    const std::string name = file_stem(stem) + ".csv";
    write_atomically(dir / "matrices" / name, text);
    written.insert(name);
  };
  auto write_matrix = [&](const std::string& stem, const EstimateMatrix& m) {
    const std::pair<const char*, double Estimate::*> parts[] = {
        {"", &Estimate::value}, {"_ci_low", &Estimate::low}, {"_ci_high", &Estimate::high}};
    for (const auto& part : parts) {
      const auto field = part.second;  // captured below: no structured binding (clang < 16)
      write(stem + part.first,
            matrix_csv(a.sources, a.targets, [&](size_t r, size_t c) { return m[r][c].*field; }));
    }
  };
  for (const auto& m : a.transfer) {
    write_matrix("jump_start_" + m.variant, m.jump_start);
    for (const auto& [w, mat] : m.ratio)
      write_matrix("ratio_" + m.variant + "_W" + std::to_string(w), mat);
    for (const auto& [w, mat] : m.final_gain)
      write_matrix("final_gain_" + m.variant + "_W" + std::to_string(w), mat);
    for (const auto& [w, mat] : m.forgetting)
      write_matrix("forgetting_" + m.variant + "_W" + std::to_string(w), mat);
  }
  for (const auto& s : data.similarity)
    write(
        "similarity_" + s.encoder,
        matrix_csv(s.activities, s.activities, [&](size_t r, size_t c) { return s.values[r][c]; }));
  return written;
}

// Removes what an earlier write left in `folder` and this one did not produce (the matrices and
// figures of other windows, variants or encoders): lithe's own files only, by their prefixes and
// endings; anything else there stays.
void remove_outdated(const fs::path& folder, const std::set<std::string>& kept,
                     const std::vector<std::string>& prefixes,
                     const std::vector<std::string>& endings) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return;
  auto starts = [](const std::string& n, const std::string& p) { return n.rfind(p, 0) == 0; };
  auto ends = [](const std::string& n, const std::string& e) {
    return n.size() >= e.size() && n.compare(n.size() - e.size(), e.size(), e) == 0;
  };
  std::vector<fs::path> outdated;
  for (const auto& e : fs::directory_iterator(folder)) {
    const std::string n = e.path().filename().string();
    if (!e.is_regular_file() || kept.count(n)) continue;
    if (std::any_of(prefixes.begin(), prefixes.end(), [&](auto& p) { return starts(n, p); }) &&
        std::any_of(endings.begin(), endings.end(), [&](auto& x) { return ends(n, x); }))
      outdated.push_back(e.path());
  }
  for (const auto& p : outdated) fs::remove(p);
}

const std::vector<std::string> kMatrixPrefixes = {"jump_start_", "ratio_", "final_gain_",
                                                  "forgetting_", "similarity_"};
const std::vector<std::string> kFigurePrefixes = {"scratch_", "similarity_", "ratio_",
                                                  "curves_",  "scatter_",    "correlations_"};

// results.json's scratch: each activity's finals and chosen run.
ojson scratch_json(const Analysis& a) {
  ojson scratch = ojson::object();
  for (const auto& s : a.scratch) {
    ojson finals = ojson::array();
    for (double f : s.finals) finals.push_back(json_number(f));
    scratch[s.activity] = {{"final_mean_reward", json_number(s.final_mean_reward)},
                           {"chosen_run", s.chosen_run},
                           {"runs", s.runs},
                           {"final_rewards", finals},
                           {"final_over_runs", estimate_json(s.final_over_runs)}};
  }
  return scratch;
}

// results.json's correlation: each encoder's, variant's and window's, with the Mantel test.
ojson correlation_json(const Analysis& a) {
  ojson corr = ojson::array();
  for (const auto& c : a.correlation)
    corr.push_back({{"encoder", c.encoder},
                    {"variant", c.variant},
                    {"window", c.window},
                    {"target", c.target.empty() ? ojson(nullptr) : ojson(c.target)},
                    {"points", c.points},
                    {"spearman", estimate_json(c.spearman)},
                    {"pearson", estimate_json(c.pearson)},
                    {"slope", json_number(c.slope)},
                    {"intercept", json_number(c.intercept)}});
  for (size_t i = 0; i < a.correlation.size(); ++i) {
    const MantelTest& t = a.correlation[i].mantel;
    if (t.permutations == 0) continue;
    corr[i]["mantel"] = {{"permutations", t.permutations},
                         {"seed", t.seed},
                         {"labels", t.labels},
                         {"p_greater", json_number(t.p_greater)},
                         {"p_two_sided", json_number(t.p_two_sided)}};
  }
  return corr;
}

// results.json's selection: the most similar source against the best, per target.
ojson selection_json(const Analysis& a) {
  ojson sel = ojson::array();
  for (const auto& s : a.selection) {
    ojson rows = ojson::array();
    for (const auto& r : s.rows)
      rows.push_back({{"target", r.target},
                      {"most_similar", r.most_similar},
                      {"best", r.best},
                      {"hit", r.hit},
                      {"top5", r.top5},
                      {"regret", r.regret},
                      {"random_hit", r.random_hit},
                      {"random_top5", r.random_top5},
                      {"random_regret", r.random_regret},
                      {"best_ratio", estimate_json(r.best_ratio)},
                      {"most_similar_ratio", estimate_json(r.chosen_ratio)},
                      {"random_ratio", json_number(r.random_ratio)},
                      {"most_similar_overlaps_best", r.chosen_overlaps_best}});
    sel.push_back({{"encoder", s.encoder},
                   {"variant", s.variant},
                   {"window", s.window},
                   {"targets", s.rows.size()},
                   {"top1", json_number(s.top1)},
                   {"regret", json_number(s.regret)},
                   {"random_top1", json_number(s.random_top1)},
                   {"random_regret", json_number(s.random_regret)},
                   {"top1_ci", estimate_json(s.top1_ci)},
                   {"top5", estimate_json(s.top5_ci)},
                   {"random_top5", json_number(s.random_top5)},
                   {"regret_ci", estimate_json(s.regret_ci)},
                   {"rows", rows}});
  }
  return sel;
}

}  // namespace

void write_results(const fs::path& dir, const Analysis& a, const StudyData& data,
                   const nlohmann::json& provenance, const nlohmann::json& metrics) {
  ojson j;
  j["lithe_results"] = 1;
  j["provenance"] = provenance;
  j["analysis_options"] = options_json(a.options);
  j["reward_floor_check"] = {{"floor", a.options.reward_floor},
                             {"episodes", a.floor_check.episodes},
                             {"below", a.floor_check.below},
                             {"lowest", json_number(a.floor_check.lowest)}};

  j["scratch"] = scratch_json(a);
  ojson references = ojson::object();
  for (const auto& r : a.references) references[r.activity] = reference_json(r);
  j["references"] = references;

  ojson sim = ojson::object();
  if (!data.similarity.empty()) {
    sim["encoder"] = data.similarity[0].encoder;
    const ojson first = similarity_json(data.similarity[0]);
    sim["activities"] = first["activities"];
    sim["matrix"] = first["matrix"];
    ojson per = ojson::object();
    for (const auto& s : data.similarity) per[s.encoder] = similarity_json(s);
    sim["encoders"] = per;
  }
  j["similarity"] = sim;

  ojson tr = {{"sources", a.sources},
              {"targets", a.targets},
              {"windows", a.options.windows},
              {"variants", a.variants},
              {"reward_floor", a.options.reward_floor}};
  if (!a.transfer.empty()) {
    auto with_decisive = [&](const VariantMeasures& m) {
      ojson v = variant_json(m);
      v["ratio_excludes_1"] = decisive_json(a, m);
      return v;
    };
    const ojson first = with_decisive(a.transfer[0]);
    for (const auto& [k, v] : first.items()) tr[k] = v;
    ojson per = ojson::object();
    for (const auto& m : a.transfer) per[m.variant] = with_decisive(m);
    tr["by_variant"] = per;
    tr["baseline"] = baseline_json(a.baseline);
  }
  j["transfer"] = tr;

  ojson imp = ojson::array();
  for (const auto& i : a.improvement)
    imp.push_back({{"better", i.better},
                   {"worse", i.worse},
                   {"window", i.window},
                   {"pairs", i.pairs},
                   {"probability", estimate_json(i.probability)}});
  j["improvement"] = imp;

  j["correlation"] = correlation_json(a);

  j["selection"] = selection_json(a);
  // The summary's answer in words (what `lithe findings` quotes), read as the report reads it.
  const detail::Summary summary = detail::summarize(a);
  j["summary"] = {{"scope", summary.scope}, {"encoders", summary.encoders}};
  j["missing"] = a.missing;
  if (!metrics.is_null()) j["metrics"] = metrics;
  write_atomically(dir / "results.json", j.dump(2) + "\n");
}

ReportOutcome write_outputs(const fs::path& dir, const StudyData& data,
                            const AnalysisOptions& options, const nlohmann::json& provenance,
                            std::ostream* log, const nlohmann::json& metrics) {
  ReportOutcome out;
  // What a process killed while writing left behind (its own temporaries).
  for (const fs::path& d : {dir, dir / "matrices", dir / "figures", dir / "figures" / "data"})
    host::remove_stale_temporaries(d);
  out.analysis = analyze(data, options);
  if (log) *log << "analysis: " << out.analysis.missing.size() << " missing item(s)\n";
  remove_outdated(dir / "matrices", write_matrices(dir, out.analysis, data), kMatrixPrefixes,
                  {".csv"});
  const bool can_draw = gnuplot_available();
  const FigureLayout layout = figure_layout(out.analysis, data);
  try {
    if (can_draw) fs::remove_all(dir / "figures" / "data");  // the last drawing's script and data
    out.figures = draw_figures(dir, out.analysis, data, layout);
    std::set<std::string> drawn;
    for (const auto& f : out.figures) drawn.insert({f.name + ".svg", f.name + ".png"});
    if (can_draw) remove_outdated(dir / "figures", drawn, kFigurePrefixes, {".svg", ".png"});
    if (log)
      *log << "figures: " << out.figures.size() << " in " << (dir / "figures").string() << "\n";
  } catch (const Error& e) {
    out.figures_note = std::string("No figures: ") + e.what();
    out.figures_failed = can_draw;  // gnuplot is there and could not draw them
    if (log) *log << (can_draw ? "error: " : "warning: ") << out.figures_note << "\n";
  }
  write_report(dir, out.analysis, data, layout, out.figures, out.figures_note, provenance);
  // Last: its presence means every other file is complete.
  write_results(dir, out.analysis, data, provenance, metrics);
  return out;
}

}  // namespace lithe::study
