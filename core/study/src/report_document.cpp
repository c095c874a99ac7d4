// report.md and report.html (report.h): the report built once as a small document model, then
// rendered as Markdown and as self-contained HTML.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "lithe/host/files.h"
#include "lithe/sdk/error.h"
#include "lithe/study/figure_layout.h"
#include "lithe/study/report.h"
#include "references.h"
#include "report_util.h"
#include "summary.h"

namespace lithe::study {

namespace fs = std::filesystem;
using stats::Estimate;
using namespace detail;

namespace {

// --- report document -------------------------------------------------------------------------

// The report as a small document model, rendered once as Markdown and once as HTML.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};
struct Block {
  enum Kind { Heading, Paragraph, Bullets, TableBlock, FigureBlock } kind;
  std::string text;
  std::vector<std::string> items;
  Table table;
  Figure figure;
};

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

std::string base64(const std::string& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const uint32_t v = (uint8_t(in[i]) << 16) | (uint8_t(in[i + 1]) << 8) | uint8_t(in[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out += k[(v >> s) & 63];
  }
  if (i < in.size()) {
    uint32_t v = uint8_t(in[i]) << 16;
    if (i + 1 < in.size()) v |= uint8_t(in[i + 1]) << 8;
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += i + 1 < in.size() ? k[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string render_markdown(const std::vector<Block>& doc) {
  std::string md;
  for (const auto& b : doc) {
    switch (b.kind) {
      case Block::Heading:
        md += b.text + "\n\n";
        break;
      case Block::Paragraph:
        md += b.text + "\n\n";
        break;
      case Block::Bullets:
        for (const auto& i : b.items) md += "- " + i + "\n";
        md += "\n";
        break;
      case Block::TableBlock: {
        auto row = [](const std::vector<std::string>& cells) {
          std::string s = "|";
          for (const auto& c : cells) s += " " + c + " |";
          return s + "\n";
        };
        md += row(b.table.header);
        md += row(std::vector<std::string>(b.table.header.size(), "---"));
        for (const auto& r : b.table.rows) md += row(r);
        md += "\n";
        break;
      }
      case Block::FigureBlock:
        md += "![" + b.figure.caption + "](figures/" + b.figure.name + ".svg)\n\n*" +
              b.figure.caption + "*\n\n";
        break;
    }
  }
  return md;
}

std::string render_html(const std::vector<Block>& doc, const fs::path& dir,
                        const std::string& title) {
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" +
      html_escape(title) +
      "</title>\n<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 "
      "1em;color:#222}table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid "
      "#bbb;padding:.25em .6em;text-align:right}th{background:#eee}td:first-child{text-align:"
      "left}figure{margin:1.5em 0;overflow-x:auto}figcaption{font-style:italic}</style>"
      "</head><body>\n";
  for (const auto& b : doc) {
    switch (b.kind) {
      case Block::Heading: {
        const size_t level = b.text.find(' ');
        const std::string tag = "h" + std::to_string(level);
        h += "<" + tag + ">" + html_escape(b.text.substr(level + 1)) + "</" + tag + ">\n";
        break;
      }
      case Block::Paragraph:
        h += "<p>" + html_escape(b.text) + "</p>\n";
        break;
      case Block::Bullets:
        h += "<ul>";
        for (const auto& i : b.items) h += "<li>" + html_escape(i) + "</li>";
        h += "</ul>\n";
        break;
      case Block::TableBlock:
        h += "<table><tr>";
        for (const auto& c : b.table.header) h += "<th>" + html_escape(c) + "</th>";
        h += "</tr>\n";
        for (const auto& r : b.table.rows) {
          h += "<tr>";
          for (const auto& c : r) h += "<td>" + html_escape(c) + "</td>";
          h += "</tr>\n";
        }
        h += "</table>\n";
        break;
      case Block::FigureBlock: {
        const fs::path png = dir / "figures" / (b.figure.name + ".png");
        h += "<figure><img alt=\"" + html_escape(b.figure.caption) +
             "\" src=\"data:image/png;base64," + base64(host::read_text(png)) + "\"><figcaption>" +
             html_escape(b.figure.caption) + "</figcaption></figure>\n";
        break;
      }
    }
  }
  return h + "</body></html>\n";
}

Block heading(int level, const std::string& text) {
  return {Block::Heading, std::string(static_cast<size_t>(level), '#') + " " + text, {}, {}, {}};
}
Block paragraph(const std::string& text) { return {Block::Paragraph, text, {}, {}, {}}; }
Block bullets(std::vector<std::string> items) {
  return {Block::Bullets, "", std::move(items), {}, {}};
}
Block table(Table t) { return {Block::TableBlock, "", {}, std::move(t), {}}; }

Table matrix_table(const Analysis& a, const EstimateMatrix& m, int digits) {
  Table t;
  t.header.emplace_back("source \\ target");
  for (const auto& c : a.targets) t.header.push_back(short_name(c));
  for (size_t s = 0; s < a.sources.size(); ++s) {
    std::vector<std::string> row{short_name(a.sources[s])};
    for (size_t c = 0; c < a.targets.size(); ++c) row.push_back(with_interval(m[s][c], digits));
    t.rows.push_back(row);
  }
  return t;
}

std::string study_name(const nlohmann::json& provenance) {
  if (provenance.contains("name") && provenance["name"].is_string()) return provenance["name"];
  return "study";
}

}  // namespace

// --- report ----------------------------------------------------------------------------------

namespace {

// The report's blocks as they are added, and the figures the sections place.
struct ReportDoc {
  std::vector<Block> blocks;
  const std::vector<Figure>& figures;

  void add(Block b) { blocks.push_back(std::move(b)); }
  // Every figure whose name starts with `prefix`, in the order drawn.
  void figure(const std::string& prefix) {
    for (const auto& f : figures)
      if (f.name.rfind(prefix, 0) == 0) blocks.push_back({Block::FigureBlock, "", {}, {}, f});
  }
};

// What the numbers below are: the confidence intervals and the transfer measures' settings,
// only for the sections the study has (a similarity study has neither runs nor intervals).
void options_section(ReportDoc& doc, const Analysis& a, const StudyData& data) {
  const auto& o = a.options;
  std::ostringstream os;
  if (a.scratch.empty() && a.transfer.empty()) {
    os << (data.similarity.empty() ? "No runs and no similarity in this folder."
                                   : "Similarity only: the cosine similarity of the activities' "
                                     "description texts under each encoder; no runs, so no "
                                     "confidence intervals.");
    doc.add(paragraph(os.str()));
    return;
  }
  os << "Confidence intervals: " << fixed(100 * o.bootstrap.confidence, 0)
     << "% percentile bootstrap, " << o.bootstrap.resamples << " resamples (seed "
     << o.bootstrap.seed << ")";
  if (a.transfer.empty()) {
    os << ", scratch runs resampled. ";
  } else {
    os << ", transfer and scratch seeds resampled independently per pair. "
       << "Rewards shifted by the lowest possible episode reward " << number(o.reward_floor)
       << " for the transfer ratio";
    const FloorCheck& f = a.floor_check;
    if (f.below)
      os << " (" << f.below << " of the " << f.episodes << " transfer-phase episodes lie below it, "
         << "the lowest at " << number(f.lowest)
         << ": their areas count negative, and a target whose scratch area is not positive has "
            "no ratio; at 64 steps -264, -max_steps - reward_scale, bounds every activity: "
            "analysis.reward_floor, or lithe report --reward-floor)";
    os << "; jump-start and final-window gain over " << o.head_episodes << " episodes. ";
  }
  os << "Formulas: docs/analysis.md.";
  doc.add(paragraph(os.str()));
}

// The answer first: per target the best source and the similarity pick, the ratios whose
// interval excludes 1, whether similarity predicted transfer (summary.cpp).
void summary_section(ReportDoc& doc, const Analysis& a) {
  const Summary s = summarize(a);
  if (s.targets.empty()) return;
  doc.add(heading(2, "Summary"));
  doc.add(paragraph(s.scope));
  doc.add(table(Table{s.header, s.targets}));
  const size_t decisive_count = s.excluding_one.size() + s.excluding_more;
  std::string decisive =
      "Ratios whose interval excludes 1: " + std::to_string(decisive_count) + " of " +
      std::to_string(s.measured) + " measured pairs" +
      (decisive_count ? ", those above 1 first:" : " (every interval includes 1).");
  doc.add(paragraph(decisive));
  if (!s.excluding_one.empty()) {
    std::vector<std::string> items = s.excluding_one;
    if (s.excluding_more)
      items.push_back("and " + std::to_string(s.excluding_more) +
                      " more (results.json, transfer.ratio_excludes_1)");
    doc.add(bullets(items));
  }
  doc.add(
      paragraph("Did similarity predict transfer? (predicted: one-sided Mantel p < 0.05 and "
                "the Spearman interval above 0; no evidence: neither)"));
  doc.add(bullets(s.encoders));
}

void missing_section(ReportDoc& doc, const Analysis& a) {
  doc.add(heading(2, "Missing"));
  if (a.missing.empty())
    doc.add(
        paragraph("Nothing: every run the data names finished and every measure was computed."));
  else
    doc.add(bullets(a.missing));
}

// What the spec's activity rules left out (provenance.excluded, docs/specs.md "Activity sets by
// rule"): listed, never dropped silently.
void left_out_section(ReportDoc& doc, const nlohmann::json& provenance) {
  if (!provenance.contains("excluded") || !provenance["excluded"].is_array()) return;
  std::vector<std::string> rows;
  for (const auto& e : provenance["excluded"])
    rows.push_back(e.value("activity", "") + " (" + e.value("rule", "") +
                   "): " + e.value("reason", ""));
  if (rows.empty()) return;
  doc.add(heading(2, "Left out by the spec's rules"));
  doc.add(bullets(rows));
}

// How the references beside Table 1 were made (docs/analysis.md, "References").
std::string references_note(const ReferenceResult& r) {
  return "Random policy = mean episode reward of a uniformly random policy over the paper's "
         "unmasked action space (learner `random`, use_mask false, seed " +
         std::to_string(r.seed) + ", " + std::to_string(r.episodes) +
         " episodes: the scratch budget), with its 95% interval over episodes and its success "
         "rate. Planner = the shortest plan on the world model from the start of episode " +
         std::to_string(r.seed) +
         " that earns the full reward, executed in the study's simulator: the steps it took and "
         "its episode return (`lithe solve ACTIVITY --seed " +
         std::to_string(r.seed) + "` with the study's --simulator and --param values prints it).";
}

void scratch_section(ReportDoc& doc, const Analysis& a, const StudyData& data) {
  // A similarity study has no scratch section: it never trains.
  if (a.scratch.empty() && a.transfer.empty() && !data.similarity.empty()) return;
  doc.add(heading(2, "Scratch: final mean reward"));
  if (a.scratch.empty()) {
    doc.add(paragraph("No scratch runs in this folder."));
    return;
  }
  Table t{{"activity", "runs", "chosen run", "final (chosen run)", "mean over runs [95% CI]",
           "paper Table 1"},
          {}};
  const bool refs = !a.references.empty();
  if (refs) t.header.insert(t.header.end(), {"random policy [95% CI]", "planner"});
  for (const auto& s : a.scratch) {
    std::string paper = "–";
    for (const auto& p : paper_table1())
      if (s.activity == p.activity) paper = fixed(p.final_reward, 1);
    t.rows.push_back({s.activity, std::to_string(s.runs.size()),
                      s.runs.empty() ? "–" : std::to_string(s.chosen_run),
                      fixed(s.final_mean_reward, 1), with_interval(s.final_over_runs, 1), paper});
    if (!refs) continue;
    const auto r = std::find_if(a.references.begin(), a.references.end(),
                                [&](const ReferenceResult& x) { return x.activity == s.activity; });
    t.rows.back().push_back(r == a.references.end() ? "–" : random_policy_text(*r));
    t.rows.back().push_back(r == a.references.end() ? "–" : planner_text(r->planner));
  }
  doc.add(table(t));
  doc.add(paragraph("Final = mean episode reward over a run's last " +
                    fixed(100 * a.options.final_fraction, 0) +
                    "% of episodes; the run with the highest final is the activity's "
                    "source policy (the paper reports the top policy's)."));
  if (refs) doc.add(paragraph(references_note(a.references.front())));
  doc.figure("scratch");
}

// The figures' short labels and the activities they stand for, in the matrices' order.
void labels_section(ReportDoc& doc, const FigureLayout& l, const StudyData& data) {
  if (l.order.empty() || doc.figures.empty()) return;
  doc.add(heading(2, "Activity labels in the figures"));
  Table t{{"label", "activity"}, {}};
  for (const auto& n : l.order) t.rows.push_back({l.label.at(n), n});
  doc.add(table(t));
  doc.add(paragraph(
      l.clustered ? "Matrices list the activities in this order: the leaf order of an "
                    "average-linkage clustering of the " +
                        data.similarity[0].encoder + " similarity (docs/analysis.md, Figures)."
                  : "Matrices list the activities in the spec's order."));
}

void similarity_section(ReportDoc& doc, const StudyData& data) {
  if (data.similarity.empty()) return;
  doc.add(heading(2, "Similarity"));
  for (const auto& s : data.similarity) {
    const int digits = similarity_digits(s);
    Table t;
    t.header.emplace_back("");
    for (const auto& n : s.activities) t.header.push_back(short_name(n));
    for (size_t r = 0; r < s.activities.size(); ++r) {
      std::vector<std::string> row{short_name(s.activities[r])};
      for (double v : s.values[r]) row.push_back(fixed(v, digits));
      t.rows.push_back(row);
    }
    doc.add(heading(3, "Encoder " + s.encoder));
    doc.add(table(t));
  }
  doc.figure("similarity");
}

// The measures that survive saturation, per window: episodes to the threshold saved against
// scratch, the transfer learner's episodes and steps to it, its success rate and the ratio of
// episode-length areas.
void saturation_measures(ReportDoc& doc, const Analysis& a, const VariantMeasures& m) {
  const std::string of = ", variant " + m.variant + ", first ";
  for (const auto& [w, mat] : m.threshold_gain) {
    const std::string win = std::to_string(w);
    doc.add(heading(3,
                    "Episodes to the threshold saved (scratch minus transfer; a run that never "
                    "reaches it counts " +
                        std::to_string(w + 1) + ")" + of + win + " episodes"));
    doc.add(table(matrix_table(a, mat, 1)));
    doc.add(heading(3, "Episodes to the threshold, transfer learner" + of + win + " episodes"));
    doc.add(table(matrix_table(a, m.threshold_episodes.at(w), 1)));
    doc.add(heading(
        3, "Environment steps to the threshold, transfer learner" + of + win + " episodes"));
    doc.add(table(matrix_table(a, m.threshold_steps.at(w), 0)));
    doc.add(heading(3, "Success rate over the window, transfer learner" + of + win + " episodes"));
    doc.add(table(matrix_table(a, m.success_area.at(w), 2)));
    doc.add(heading(3, "Episode-length ratio (transfer / scratch steps; < 1: shorter episodes)" +
                           of + win + " episodes"));
    doc.add(table(matrix_table(a, m.length_ratio.at(w), 2)));
  }
}

// The targets' scratch baselines beside which the saturation measures read.
void baseline_section(ReportDoc& doc, const Analysis& a) {
  if (a.baseline.empty()) return;
  doc.add(heading(3, "Scratch baselines: threshold and saturation measures"));
  Table t{{"target", "threshold", "window", "episodes to it", "never reached", "steps to it",
           "success rate", "steps in window"},
          {}};
  for (const auto& b : a.baseline)
    for (const auto& [w, e] : b.threshold_episodes)
      t.rows.push_back(
          {short_name(b.target), fixed(b.threshold, 1), std::to_string(w), with_interval(e, 1),
           fixed(b.censored.at(w), 2), with_interval(b.threshold_steps.at(w), 0),
           with_interval(b.success_area.at(w), 2), with_interval(b.length_area.at(w), 0)});
  doc.add(table(t));
  doc.add(paragraph(
      "Threshold: " + fixed(100 * a.options.threshold_fraction, 0) +
      "% of the way from the reward floor to the target's best scratch final (its source run in "
      "the scratch study; without one, its best baseline run), reached when the trailing mean of "
      "up to " +
      std::to_string(a.options.head_episodes) +
      " episode rewards is at or above it. A run that never reaches it within the window is "
      "censored: it counts the window plus one episode and the window's steps (a lower bound), "
      "and the fraction of such runs is shown."));
}

// One variant's transfer measures: ratio per window (with its figure), jump-start, final-window
// gain and forgetting.
void variant_measures(ReportDoc& doc, const Analysis& a, const VariantMeasures& m) {
  const auto& o = a.options;
  for (const auto& [w, mat] : m.ratio) {
    doc.add(heading(
        3, "Transfer ratio, variant " + m.variant + ", first " + std::to_string(w) + " episodes"));
    doc.add(table(matrix_table(a, mat, 2)));
    if (m.ratio_iqm.count(w))
      doc.add(
          paragraph("Interquartile mean over pairs: " + with_interval(m.ratio_iqm.at(w), 2) + "."));
    doc.figure("ratio_" + m.variant + "_W" + std::to_string(w));
  }
  doc.add(heading(3, "Jump-start (mean reward of the first " + std::to_string(o.head_episodes) +
                         " episodes, transfer minus scratch), variant " + m.variant));
  doc.add(table(matrix_table(a, m.jump_start, 1)));
  for (const auto& [w, mat] : m.final_gain) {
    doc.add(heading(3, "Final-window gain (mean reward of episodes " +
                           std::to_string(w - std::min(w, o.head_episodes) + 1) + "-" +
                           std::to_string(w) + ", transfer minus scratch), variant " + m.variant));
    doc.add(table(matrix_table(a, mat, 1)));
  }
  for (const auto& [w, mat] : m.forgetting) {
    doc.add(heading(3, "Forgetting by episode " + std::to_string(w) +
                           " (jump-start minus final-window gain), variant " + m.variant));
    doc.add(table(matrix_table(a, mat, 1)));
  }
  saturation_measures(doc, a, m);
}

void transfer_section(ReportDoc& doc, const Analysis& a) {
  if (a.transfer.empty()) return;
  doc.add(heading(2, "Transfer"));
  for (const auto& m : a.transfer) variant_measures(doc, a, m);
  baseline_section(doc, a);
  doc.figure("curves_");
}

void improvement_section(ReportDoc& doc, const Analysis& a) {
  if (a.improvement.empty()) return;
  doc.add(heading(2, "Probability of improvement"));
  Table t{{"better", "than", "window", "pairs", "P(better) [95% CI]"}, {}};
  for (const auto& i : a.improvement)
    t.rows.push_back({i.better, i.worse, std::to_string(i.window), std::to_string(i.pairs),
                      with_interval(i.probability, 2)});
  doc.add(table(t));
}

void correlation_section(ReportDoc& doc, const Analysis& a) {
  if (a.correlation.empty()) return;
  doc.add(heading(2, "Similarity against transfer ratio"));
  Table t{{"encoder", "variant", "window", "target", "pairs", "Spearman [95% CI]",
           "Pearson [95% CI]", "Mantel p (one-sided)"},
          {}};
  uint64_t permutations = 0;
  for (const auto& c : a.correlation) {
    permutations = std::max(permutations, c.mantel.permutations);
    t.rows.push_back({c.encoder, c.variant, std::to_string(c.window),
                      c.target.empty() ? "pooled" : short_name(c.target), std::to_string(c.points),
                      with_interval(c.spearman, 2), with_interval(c.pearson, 2),
                      c.target.empty() ? fixed(c.mantel.p_greater, 4) : ""});
  }
  doc.add(table(t));
  doc.add(paragraph("Mantel p: the share of " + std::to_string(permutations) +
                    " relabellings of the similarity matrix's activities (rows and columns "
                    "together) whose Spearman rho is at least the observed, with the +1 "
                    "correction; pairs sharing a source or a target stay dependent as in the "
                    "data. Per-target rows: over that target's sources."));
  doc.figure("scatter_");
  doc.figure("correlations_");
}

void selection_section(ReportDoc& doc, const Analysis& a) {
  if (a.selection.empty()) return;
  doc.add(heading(2, "Source selection by similarity"));
  Table t{{"encoder", "variant", "window", "targets", "top-1 [95% CI]", "random top-1",
           "top-5 [95% CI]", "random top-5", "regret [95% CI]", "random regret"},
          {}};
  for (const auto& s : a.selection)
    t.rows.push_back({s.encoder, s.variant, std::to_string(s.window), std::to_string(s.rows.size()),
                      with_interval(s.top1_ci, 2), fixed(s.random_top1, 2),
                      with_interval(s.top5_ci, 2), fixed(s.random_top5, 2),
                      with_interval(s.regret_ci, 3), fixed(s.random_regret, 3)});
  doc.add(table(t));
  doc.add(paragraph(
      "top-1: how often the most similar measured source is a best measured source (top-5: "
      "among the five highest ratios); regret: the best ratio minus the chosen source's; random: "
      "the exact expectation for a source chosen uniformly among the measured ones. Intervals: "
      "bootstrap over targets."));
}

}  // namespace

// The report's sections in reading order.
void write_report(const fs::path& dir, const Analysis& a, const StudyData& data,
                  const FigureLayout& layout, const std::vector<Figure>& figures,
                  const std::string& figures_note, const nlohmann::json& provenance) {
  const std::string title = "lithe study report: " + study_name(provenance);
  ReportDoc doc{{}, figures};
  doc.add(heading(1, title));
  summary_section(doc, a);
  options_section(doc, a, data);
  missing_section(doc, a);
  left_out_section(doc, provenance);
  labels_section(doc, layout, data);
  scratch_section(doc, a, data);
  similarity_section(doc, data);
  transfer_section(doc, a);
  improvement_section(doc, a);
  correlation_section(doc, a);
  selection_section(doc, a);
  if (figures.empty()) {
    doc.add(heading(2, "Figures"));
    doc.add(paragraph(figures_note.empty() ? "No figures." : figures_note));
  }
  write_atomically(dir / "report.md", render_markdown(doc.blocks));
  write_atomically(dir / "report.html", render_html(doc.blocks, dir, title));
}

}  // namespace lithe::study
