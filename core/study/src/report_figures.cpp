// The study's figures: one gnuplot script draws every figure twice (SVG, PNG). gnuplot runs as
// a subprocess (one per core, each on its share of the figures); its data files and the script
// stay in figures/data so a figure can be restyled.
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <sstream>

#include "lithe/host/files.h"
#include "lithe/sdk/error.h"
#include "lithe/study/executor.h"
#include "lithe/study/figure_layout.h"
#include "lithe/study/report.h"
#include "parallel.h"
#include "report_util.h"

namespace lithe::study {

namespace fs = std::filesystem;
using namespace detail;

namespace {

constexpr size_t kSmoothing = 10;  // episodes of the curves' trailing moving average

std::string program() {
  const char* p = std::getenv("LITHE_GNUPLOT");  // tests point it elsewhere
  return p && *p ? p : "gnuplot";
}

std::string shell_quote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

// A gnuplot single-quoted string: nothing is interpreted but '' for a quote.
std::string gq(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("''") : std::string(1, c);
  return o + "'";
}

std::string cell(double v) { return std::isnan(v) ? "NaN" : number(v); }

class Script {
 public:
  explicit Script(fs::path data) : data_(std::move(data)) { fs::create_directories(data_); }

  // A data file for the figure being written; returns its quoted path for the script.
  std::string data(const std::string& name, const std::string& text) {
    const fs::path p = data_ / file_stem(name);
    write_atomically(p, text);
    // Relative to the figures folder, where gnuplot runs: the script names no absolute path,
    // so a folder is the same wherever it was made (and moved).
    return gq((data_.filename() / p.filename()).string());
  }

  // `body` draws the figure; it is run once per terminal.
  void figure(const fs::path& /*dir: the figures folder, where gnuplot runs*/, const Figure& named,
              int width, int height, const std::string& body) {
    const Figure f{file_stem(named.name), named.caption};
    std::ostringstream text;
    for (const auto& [term, ext] :
         {std::pair{"svg dynamic", "svg"}, std::pair{"pngcairo", "png"}}) {
      text << "set terminal " << term << " size " << width << "," << height
           << " font 'Sans,12' noenhanced background '#ffffff'\n"
           << "set output " << gq(f.name + "." + ext) << "\n"
           << "reset\n"
           << body << "unset output\n";
    }
    texts_.push_back(text.str());
    figures_.push_back(f);
  }

  // The script of every `parts`-th figure from the `part`-th (each figure starts with a reset,
  // so any subset draws the same); by default, of them all.
  std::string text(size_t part = 0, size_t parts = 1) const {
    std::string s;
    for (size_t i = part; i < texts_.size(); i += parts) s += texts_[i];
    return s;
  }
  const std::vector<Figure>& figures() const { return figures_; }

 private:
  fs::path data_;
  std::vector<std::string> texts_;  // per figure
  std::vector<Figure> figures_;
};

// Matrices with more rows or columns than this are drawn without numbers in the cells, with
// small labels; smaller ones print each cell's value (and interval).
constexpr size_t kAnnotateUpTo = 12;
// Sources drawn in a target's learning-curve figure; beyond it, those with the highest ratio.
constexpr size_t kCurveSources = 8;
// Point shapes that tell a scatter's targets apart (filled, then open).
const int kTargetShapes[] = {7, 5, 9, 11, 13, 15, 6, 4, 8, 10, 12, 14};
const char* const kMuted = "#e4e4e4";  // a cell whose interval includes the centre

std::string label_of(const FigureLayout& l, const std::string& name) {
  const auto it = l.label.find(name);
  return it == l.label.end() ? abbreviate(name) : it->second;
}
std::string color_of(const FigureLayout& l, const std::string& name) {
  const auto it = l.color.find(name);
  return it == l.color.end() ? "#555555" : it->second;
}

size_t index_of(const std::vector<std::string>& names, const std::string& n) {
  return static_cast<size_t>(std::find(names.begin(), names.end(), n) - names.begin());
}

std::string tics(const char* axis, const std::vector<std::string>& names, const FigureLayout& l) {
  std::string s = std::string("set ") + axis + "tics (";
  for (size_t i = 0; i < names.size(); ++i)
    s += (i ? ", " : "") + gq(label_of(l, names[i])) + " " + std::to_string(i);
  return s + ")\n";
}

// The tics of a matrix: long labels turned so they cannot overlap.
std::string matrix_tics(const std::vector<std::string>& rows, const std::vector<std::string>& cols,
                        const FigureLayout& l, bool large) {
  size_t longest = 0;
  for (const auto& c : cols) longest = std::max(longest, label_of(l, c).size());
  std::string s = tics("x", cols, l) + tics("y", rows, l) + "set tics nomirror scale 0\n";
  if (large) return s + "set xtics rotate by 90 right font ',8'\nset ytics font ',8'\n";
  return s + (longest > 10 ? "set xtics rotate by 30 right\n" : "");
}

struct HeatmapStyle {
  double center = stats::kNaN;  // a diverging scale around it (1 for a ratio); NaN: sequential
  bool mute = false;            // cells whose interval includes `center` drawn grey
  bool intervals = false;       // print each cell's interval beside its value
  int digits = 2;
};

// One heatmap's commands and size, so it can stand alone or beside another.
struct Panel {
  std::string body;
  int width = 0, height = 0;
};

// The cells as gnuplot's data: the coloured matrix (NaN where muted or not measured), the muted
// cells, the value labels; and the colour scale's range.
struct HeatmapData {
  std::string matrix, muted, labels;
  double lo = INFINITY, hi = -INFINITY;
};
HeatmapData heatmap_data(const std::vector<std::string>& rows, const std::vector<std::string>& cols,
                         const std::function<stats::Estimate(size_t, size_t)>& at,
                         const HeatmapStyle& st) {
  HeatmapData d;
  for (size_t r = 0; r < rows.size(); ++r) {
    for (size_t c = 0; c < cols.size(); ++c) {
      const stats::Estimate e = at(r, c);
      const bool muted = st.mute && !std::isnan(e.value) && !interval_excludes(e, st.center);
      d.matrix += (c ? " " : "") + (muted ? std::string("NaN") : cell(e.value));
      if (std::isnan(e.value)) continue;
      const std::string xy = std::to_string(c) + " " + std::to_string(r);
      if (muted) d.muted += xy + "\n";
      if (rows[r] != cols[c]) {  // an activity's similarity to itself would flatten the scale
        d.lo = std::min(d.lo, e.value);
        d.hi = std::max(d.hi, e.value);
      }
      d.labels += xy + " " + cell(e.value) + " " + cell(e.low) + " " + cell(e.high) + "\n";
    }
    d.matrix += "\n";
  }
  if (!(d.lo <= d.hi)) d.lo = d.hi = 0;
  if (!std::isnan(st.center)) {
    const double w = std::max({std::abs(d.hi - st.center), std::abs(st.center - d.lo), 1e-6});
    d.lo = st.center - w;
    d.hi = st.center + w;
  } else if (d.hi - d.lo < 1e-9) {
    d.lo -= 0.5;
    d.hi += 0.5;
  }
  return d;
}

// A heatmap, rows from the top; small ones annotated with their values (and intervals).
Panel heatmap_panel(Script& sc, const std::string& name, const std::string& title,
                    const std::vector<std::string>& rows, const std::vector<std::string>& cols,
                    const std::function<stats::Estimate(size_t, size_t)>& at,
                    const HeatmapStyle& st, const FigureLayout& l) {
  const bool large = rows.size() > kAnnotateUpTo || cols.size() > kAnnotateUpTo;
  const HeatmapData d = heatmap_data(rows, cols, at, st);
  const std::string mfile = sc.data(name + ".matrix", d.matrix);
  std::ostringstream b;
  b << (st.mute ? "set key above\n" : "unset key\n") << "set title " << gq(title) << "\n"
    << "set tmargin 5\n"  // the same in every heatmap: panels side by side align
    << matrix_tics(rows, cols, l, large) << "set xrange [-0.5:" << cols.size() - 0.5
    << "]\nset yrange [" << rows.size() - 0.5 << ":-0.5]\n"
    << "set xlabel 'target'\nset ylabel 'source'\n"
    << "set cbrange [" << number(d.lo) << ":" << number(d.hi) << "]\n"
    << (std::isnan(st.center) ? "set palette defined (0 '#f7fbff', 1 '#3f88c5')\n"
                              : "set palette defined (0 '#3b4cc0', 0.5 '#f4f4f4', 1 '#b40426')\n")
    << "plot " << mfile << " matrix with image pixels notitle";  // pixels: a browser blurs images
  if (st.mute) {
    const std::string fill = large ? "fs solid 1 noborder" : "fs pattern 4 border lc rgb '#b0b0b0'";
    b << ", keyentry with boxes " << fill << " fc rgb '" << kMuted
      << "' title 'grey: the 95% interval includes " << number(st.center) << "'";
    if (!d.muted.empty())
      b << ", " << sc.data(name + ".muted", d.muted)
        << " using 1:2:(0.5):(0.5) with boxxyerror fs solid 1 noborder lc rgb '" << kMuted
        << "' notitle";
    if (!d.muted.empty() && !large)
      b << ", " << sc.data(name + ".muted", d.muted)
        << " using 1:2:(0.5):(0.5) with boxxyerror fs transparent pattern 4 noborder lc rgb "
           "'#b0b0b0' notitle";
  }
  const bool show_ci = st.intervals && !large && d.labels.find("nan") == std::string::npos;
  if (!large && !d.labels.empty()) {
    const std::string p = "%." + std::to_string(st.digits) + "f";
    b << ", " << sc.data(name + ".labels", d.labels) << " using 1:2:"
      << (show_ci ? "(sprintf(\"" + p + "\\n[%.2f, %.2f]\", $3, $4, $5))"
                  : "(sprintf(\"" + p + "\", $3))")
      << " with labels font ',11' notitle";
  }
  b << "\n";
  const int cw = large ? 13 : 130, ch = large ? 13 : (show_ci ? 80 : 60);
  const int extra_w = large ? 330 : 260, extra_h = large ? 330 : 240;
  return {b.str(), std::max(extra_w + cw * static_cast<int>(cols.size()), 560),
          std::max(extra_h + ch * static_cast<int>(rows.size()), 420)};
}

void draw(Script& sc, const fs::path& dir, const Figure& f, const Panel& p) {
  sc.figure(dir, f, p.width, p.height, p.body);
}

// Two panels side by side, the same order on their axes.
void draw_beside(Script& sc, const fs::path& dir, const Figure& f, const Panel& left,
                 const Panel& right) {
  sc.figure(dir, f, left.width + right.width, std::max(left.height, right.height),
            "set multiplot layout 1,2\n" + left.body + right.body + "unset multiplot\n");
}

// A tic step that puts at most about six tics over `span`: 1, 2 or 5 times a power of ten.
double tic_step(double span) {
  const double raw = std::max(span, 1e-9) / 6;
  const double p = std::pow(10, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

// A bar per activity, sorted, from `from` (1 for a ratio) to its value.
struct Bars {
  std::string title, xlabel;
  double from = 1;
  std::vector<std::pair<std::string, double>> values;  // by activity
};
Panel bars_panel(Script& sc, const std::string& name, Bars bars, const FigureLayout& l) {
  auto& v = bars.values;
  std::stable_sort(v.begin(), v.end(),
                   [](const auto& x, const auto& y) { return x.second > y.second; });
  std::string text, labels;
  double lo = bars.from, hi = bars.from;
  for (size_t i = 0; i < v.size(); ++i) {
    text += std::to_string(i) + " " + cell(v[i].second) + " 0x" +
            color_of(l, v[i].first).substr(1) + "\n";
    labels += (i ? ", " : "") + gq(label_of(l, v[i].first)) + " " + std::to_string(i);
    lo = std::min(lo, v[i].second);
    hi = std::max(hi, v[i].second);
  }
  const std::string file = sc.data(name, text), from = number(bars.from);
  const bool large = v.size() > kAnnotateUpTo;
  std::ostringstream b;
  b << "unset key\nset title " << gq(bars.title) << "\nset ytics (" << labels << ")"
    << (large ? " font ',8'" : "") << "\nset yrange [" << v.size() - 0.5 << ":-0.5]\nset xlabel "
    << gq(bars.xlabel) << "\nset grid x\nset xtics " << number(tic_step(hi - lo)) << "\n"
    << "set offsets graph 0.12, graph 0.12, 0, 0\n"  // room for the values at the bars' ends
    << "set arrow 1 from first " << from << ", graph 0 to first " << from
    << ", graph 1 nohead lc rgb '#555555'\n"
    << "plot " << file << " using 2:1:(" << from
    << "):2:($1-0.38):($1+0.38):3 with boxxyerror fs solid 0.8 lc rgb variable, " << file
    << " using ($2 >= " << from << " ? $2 : NaN):1:(sprintf('%.2f', $2)) with labels left offset "
    << "0.5,0 font ',8', " << file << " using ($2 < " << from
    << " ? $2 : NaN):1:(sprintf('%.2f', $2)) with labels right offset -0.5,0 font ',8'\n";
  return {b.str(), 560, 160 + (large ? 13 : 30) * static_cast<int>(v.size())};
}

// Mean lines with min..max bands, one per series.
struct Series {
  std::string title;
  Band band;
  std::string color;
};
void curves(Script& sc, const fs::path& dir, const Figure& f, const std::string& title,
            const std::vector<Series>& series) {
  const bool many = series.size() > kAnnotateUpTo;  // the key below, in columns
  std::ostringstream b;
  b << "set title " << gq(title) << "\n"
    << (many ? "set key below maxcols 6 font ',8'\n" : "set key outside right top\n")
    << "set grid\nset xlabel 'episode'\nset ylabel 'episode reward (" << kSmoothing
    << "-episode moving average)'\nset style fill transparent solid 0.18 noborder\nplot ";
  for (size_t i = 0; i < series.size(); ++i) {
    std::string text;
    const Band& band = series[i].band;
    for (size_t e = 0; e < band.mean.size(); ++e)
      text += std::to_string(e + 1) + " " + cell(band.mean[e]) + " " + cell(band.low[e]) + " " +
              cell(band.high[e]) + "\n";
    const std::string file = sc.data(f.name + "." + std::to_string(i), text);
    const std::string& color = series[i].color;
    b << (i ? ", " : "") << file << " using 1:3:4 with filledcurves lc rgb '" << color
      << "' notitle, " << file << " using 1:2 with lines lw 2 lc rgb '" << color << "' title "
      << gq(series[i].title);
  }
  b << "\n";
  const int key_rows = many ? static_cast<int>((series.size() + 5) / 6) : 0;
  sc.figure(dir, f, 1000, 520 + 16 * key_rows, b.str());
}

// Scratch learning curves of every activity, one figure; beyond kAnnotateUpTo activities (too
// many curves to tell apart) their final rewards as sorted bars instead.
void scratch_figure(Script& sc, const fs::path& figdir, const Analysis& a, const StudyData& data,
                    const FigureLayout& l) {
  if (a.scratch.size() > kAnnotateUpTo) {
    Bars bars{"Scratch: final mean reward, mean over runs", "final mean reward", 0, {}};
    for (const auto& r : a.scratch)
      if (!std::isnan(r.final_over_runs.value))
        bars.values.emplace_back(r.activity, r.final_over_runs.value);
    draw(sc, figdir,
         {"scratch_finals", "Scratch: final mean reward of each activity (mean over runs), sorted"},
         bars_panel(sc, "scratch_finals", bars, l));
    return;
  }
  std::vector<Series> s;
  for (const auto& r : a.scratch)
    s.push_back({label_of(l, r.activity),
                 curve_band(data, Phase::scratch, "", r.activity, kScratchVariant, kSmoothing),
                 color_of(l, r.activity)});
  curves(sc, figdir, {"scratch_curves", "Scratch learning curves (mean over runs, band: min..max)"},
         "Scratch learning curves", s);
}

// One heatmap per encoder: rows sources, columns targets as in the paper; the whole matrix
// without a transfer study.
void similarity_figures(Script& sc, const fs::path& figdir, const Analysis& a,
                        const StudyData& data, const FigureLayout& l) {
  for (const auto& sim : data.similarity) {
    const auto rows = l.ordered(a.sources.empty() ? sim.activities : a.sources);
    const auto cols = l.ordered(a.targets.empty() ? sim.activities : a.targets);
    const std::string name = "similarity_" + sim.encoder;
    const Panel p = heatmap_panel(
        sc, name, "Similarity (" + sim.encoder + ")", rows, cols,
        [&](size_t r, size_t c) { return stats::Estimate{sim.at(rows[r], cols[c])}; },
        {stats::kNaN, false, false, similarity_digits(sim)}, l);
    draw(sc, figdir,
         {name, "Similarity of the descriptions (" + sim.encoder + ")" +
                    (l.clustered ? ", activities ordered by clustering" : "")},
         p);
  }
}

// Per source the mean ratio over its targets (good sources), per target over its sources
// (targets that transfer helps).
void marginal_figure(Script& sc, const fs::path& figdir, const Figure& f, const Analysis& a,
                     const EstimateMatrix& m, const FigureLayout& l) {
  std::vector<std::pair<std::string, double>> by_source, by_target;
  std::vector<double> tsum(a.targets.size(), 0), tn(a.targets.size(), 0);
  for (size_t s = 0; s < a.sources.size(); ++s) {
    double sum = 0, n = 0;
    for (size_t t = 0; t < a.targets.size(); ++t)
      if (!std::isnan(m[s][t].value)) {
        sum += m[s][t].value;
        ++n;
        tsum[t] += m[s][t].value;
        ++tn[t];
      }
    if (n > 0) by_source.emplace_back(a.sources[s], sum / n);
  }
  for (size_t t = 0; t < a.targets.size(); ++t)
    if (tn[t] > 0) by_target.emplace_back(a.targets[t], tsum[t] / tn[t]);
  if (by_source.size() < 2 || by_target.size() < 2) return;
  draw_beside(
      sc, figdir, f,
      bars_panel(sc, f.name + ".sources",
                 {"Sources: mean over their targets", "mean transfer ratio", 1, by_source}, l),
      bars_panel(sc, f.name + ".targets",
                 {"Targets: mean over their sources", "mean transfer ratio", 1, by_target}, l));
}

// One heatmap per variant and window (beside the headline similarity when clustered), and the
// per-source and per-target means.
void ratio_figures(Script& sc, const fs::path& figdir, const Analysis& a, const StudyData& data,
                   const FigureLayout& l) {
  const auto rows = l.ordered(a.sources), cols = l.ordered(a.targets);
  for (const auto& m : a.transfer)
    for (const auto& [w, mat] : m.ratio) {
      const std::string name = "ratio_" + m.variant + "_W" + std::to_string(w);
      const EstimateMatrix& ratio = mat;  // captured below: no structured binding (clang < 16)
      const Panel p = heatmap_panel(
          sc, name, "Transfer ratio, first " + std::to_string(w) + " episodes (" + m.variant + ")",
          rows, cols,
          [&](size_t r, size_t c) {
            return ratio[index_of(a.sources, rows[r])][index_of(a.targets, cols[c])];
          },
          {1.0, true, true, 2}, l);
      const std::string caption = "Transfer ratio, first " + std::to_string(w) + " episodes (" +
                                  m.variant +
                                  "); coloured where the 95% interval excludes 1, grey where it "
                                  "includes 1, blank: not measured";
      if (l.clustered && !data.similarity.empty()) {
        const SimilarityMatrix& sim = data.similarity[0];
        const Panel s = heatmap_panel(
            sc, name + ".similarity", "Similarity (" + sim.encoder + ")", rows, cols,
            [&](size_t r, size_t c) { return stats::Estimate{sim.at(rows[r], cols[c])}; },
            {stats::kNaN, false, false, similarity_digits(sim)}, l);
        draw_beside(sc, figdir,
                    {name, caption + "; beside the similarity (" + sim.encoder +
                               "), both ordered by clustering"},
                    s, p);
      } else {
        draw(sc, figdir, {name, caption}, p);
      }
      marginal_figure(sc, figdir,
                      {name + "_means", "Mean transfer ratio per source and per target, first " +
                                            std::to_string(w) + " episodes (" + m.variant + ")"},
                      a, ratio, l);
    }
}

// The sources a target's curve figure draws: all, or the kCurveSources with the highest ratio at
// the largest window.
std::vector<std::string> curve_sources(const Analysis& a, const VariantMeasures* m, size_t t) {
  if (a.sources.size() <= kCurveSources || !m || m->ratio.empty()) return a.sources;
  const EstimateMatrix& r = m->ratio.rbegin()->second;
  std::vector<size_t> idx;
  for (size_t s = 0; s < a.sources.size(); ++s)
    if (!std::isnan(r[s][t].value)) idx.push_back(s);
  std::stable_sort(idx.begin(), idx.end(),
                   [&](size_t x, size_t y) { return r[x][t].value > r[y][t].value; });
  idx.resize(std::min(idx.size(), kCurveSources));
  std::vector<std::string> out;
  out.reserve(idx.size());
  for (size_t s : idx) out.push_back(a.sources[s]);
  return out;
}

// One figure per variant and target: scratch against each source.
void transfer_curve_figures(Script& sc, const fs::path& figdir, const Analysis& a,
                            const StudyData& data, const FigureLayout& l) {
  for (const auto& v : a.variants) {
    const VariantMeasures* m = nullptr;
    for (const auto& x : a.transfer)
      if (x.variant == v) m = &x;
    for (size_t t = 0; t < a.targets.size(); ++t) {
      const std::string& target = a.targets[t];
      std::vector<Series> s{
          {"scratch", curve_band(data, Phase::transfer, "", target, kScratchVariant, kSmoothing),
           "#000000"}};
      const auto sources = curve_sources(a, m, t);
      for (const auto& src : sources) {
        Band b = curve_band(data, Phase::transfer, src, target, v, kSmoothing);
        if (!b.mean.empty())
          s.push_back({"from " + label_of(l, src), std::move(b), color_of(l, src)});
      }
      const std::string which =
          sources.size() < a.sources.size()
              ? "the " + std::to_string(sources.size()) + " sources with the highest ratio"
              : "each source";
      curves(sc, figdir,
             {"curves_" + target + "_" + v, "Learning " + target + ": scratch against " + which +
                                                " (" + v + ", mean over seeds, band: min..max)"},
             label_of(l, target) + ": scratch and " + which + " (" + v + ")", s);
    }
  }
}

// Similarity against transfer ratio for one pooled correlation: coloured by source (as in every
// figure), shaped by target; a large study's pairs as plain points. Nothing without points.
void scatter_figure(Script& sc, const fs::path& figdir, const Analysis& a, const Correlation& c,
                    const VariantMeasures& m, const SimilarityMatrix& sim, const FigureLayout& l) {
  const std::string w = std::to_string(c.window);
  const std::string name = "scatter_" + c.encoder + "_" + c.variant + "_W" + w;
  const bool large = a.sources.size() > kAnnotateUpTo || a.targets.size() > kAnnotateUpTo;
  std::string plots, keys;
  std::vector<bool> target_seen(a.targets.size(), false);
  double xmin = INFINITY, xmax = -INFINITY;
  for (size_t s = 0; s < a.sources.size(); ++s) {
    std::string text;
    for (size_t t = 0; t < a.targets.size(); ++t) {
      const auto& e = m.ratio.at(c.window)[s][t];
      const double x = sim.at(a.sources[s], a.targets[t]);
      if (std::isnan(e.value) || std::isnan(x)) continue;
      xmin = std::min(xmin, x);
      xmax = std::max(xmax, x);
      target_seen[t] = true;
      text += cell(x) + " " + cell(e.value) + " " + cell(std::isnan(e.low) ? e.value : e.low) +
              " " + cell(std::isnan(e.high) ? e.value : e.high) + " " +
              std::to_string(kTargetShapes[t % std::size(kTargetShapes)]) + "\n";
    }
    if (text.empty()) continue;
    const std::string file = sc.data(name + "." + std::to_string(s), text);
    const std::string color = "lc rgb '" + color_of(l, a.sources[s]) + "'";
    if (large) {
      plots += ", " + file + " using 1:2 with points pt 7 ps 0.5 " + color + " notitle";
      continue;
    }
    plots += ", " + file + " using 1:2:3:4 with yerrorbars pt -1 " + color + " notitle, " + file +
             " using 1:2:5 with points pt variable ps 1.4 " + color + " notitle";
    keys +=
        ", keyentry with lines lw 4 " + color + " title " + gq("from " + label_of(l, a.sources[s]));
  }
  if (plots.empty()) return;
  for (size_t t = 0; t < a.targets.size() && !large; ++t)
    if (target_seen[t])
      keys += ", keyentry with points pt " +
              std::to_string(kTargetShapes[t % std::size(kTargetShapes)]) +
              " ps 1.4 lc rgb '#333333' title " + gq("to " + label_of(l, a.targets[t]));
  std::ostringstream b;
  b << "set title "
    << gq("Similarity (" + c.encoder + ") and transfer ratio, first " + w + " episodes: Spearman " +
          fixed(c.spearman.value, 2) + ", Pearson " + fixed(c.pearson.value, 2))
    << "\n"
    << (large ? "set key top left\n" : "set key outside right top\n")
    << "set grid\nset xlabel 'similarity'\nset format x '%." << similarity_digits(sim) << "f'\n"
    << "set ylabel 'transfer ratio" << (large ? "" : " (95% CI)")
    << "'\nset offsets graph 0.05, graph 0.05, graph 0.1, graph 0.1\n"
    << "set arrow 1 from graph 0, first 1 to graph 1, first 1 nohead lc rgb '#999999'\n"
    << "plot " << plots.substr(2);
  if (!std::isnan(c.slope))
    b << ", [" << number(xmin) << ":" << number(xmax) << "] " << number(c.slope) << "*x+"
      << number(c.intercept) << " with lines lw 2 dt 2 lc rgb '#333333' title 'least squares'";
  b << keys << "\n";
  sc.figure(
      figdir,
      {name, "Similarity (" + c.encoder + ") against transfer ratio, first " + w + " episodes (" +
                 c.variant + ")" + (large ? "" : "; colour: source, shape: target")},
      1000, 560, b.str());
}

// One scatter per encoder, variant and window: the pooled correlations (no target).
void scatter_figures(Script& sc, const fs::path& figdir, const Analysis& a, const StudyData& data,
                     const FigureLayout& l) {
  for (const auto& c : a.correlation) {
    if (!c.target.empty()) continue;
    const VariantMeasures* m = nullptr;
    for (const auto& x : a.transfer)
      if (x.variant == c.variant) m = &x;
    const SimilarityMatrix* sim = nullptr;
    for (const auto& x : data.similarity)
      if (x.encoder == c.encoder) sim = &x;
    if (!m || !sim) continue;
    scatter_figure(sc, figdir, a, c, *m, *sim, l);
  }
}

// Targets below this have too few per-target correlations for a histogram to say anything.
constexpr size_t kHistogramTargets = 8;

// Per encoder, variant and window: how the per-target rank correlations (each over that
// target's sources) spread, in bins of 0.1 on [-1, 1], with the pooled rho marked; a study's
// answer rests on whether most targets agree, not only on the pooled figure.
void correlation_histograms(Script& sc, const fs::path& figdir, const Analysis& a) {
  constexpr int kBins = 20;
  for (const auto& pooled : a.correlation) {
    if (!pooled.target.empty()) continue;
    std::vector<int> count(kBins, 0);
    size_t n = 0;
    for (const auto& c : a.correlation) {
      if (c.target.empty() || c.encoder != pooled.encoder || c.variant != pooled.variant ||
          c.window != pooled.window || std::isnan(c.spearman.value))
        continue;
      ++count[std::clamp(static_cast<int>(std::floor((c.spearman.value + 1) * kBins / 2)), 0,
                         kBins - 1)];
      ++n;
    }
    if (n < kHistogramTargets) continue;
    std::string text;
    for (int b = 0; b < kBins; ++b)
      text += number(-1 + (b + 0.5) * 2.0 / kBins) + " " + std::to_string(count[b]) + "\n";
    const std::string w = std::to_string(pooled.window);
    const std::string name = "correlations_" + pooled.encoder + "_" + pooled.variant + "_W" + w;
    const std::string file = sc.data(name, text);
    std::ostringstream b;
    b << "unset key\nset title " << gq("Per-target Spearman rho, " + pooled.encoder + ", W" + w)
      << "\nset xrange [-1:1]\nset xlabel "
      << gq("Spearman rho of similarity and ratio over a target's sources")
      << "\nset ylabel 'targets'\nset grid y\nset style fill solid 0.7\n";
    if (!std::isnan(pooled.spearman.value))
      b << "set arrow 1 from first " << number(pooled.spearman.value) << ", graph 0 to first "
        << number(pooled.spearman.value) << ", graph 1 nohead front lw 2 lc rgb '#c0392b'\n";
    b << "plot " << file << " using 1:2:(" << number(2.0 / kBins * 0.9)
      << ") with boxes lc rgb '#4c72b0'\n";
    sc.figure(figdir,
              {name, "The " + std::to_string(n) + " targets' rank correlations (" + pooled.encoder +
                         ", variant " + pooled.variant + ", first " + w +
                         " episodes); the red line is the pooled rho over all pairs."},
              760, 420, b.str());
  }
}

// Runs gnuplot on `script` (in figures/data) in the figures folder, its output in `log`.
void gnuplot_on(const fs::path& figdir, const std::string& script, const std::string& log) {
  // Run in the figures folder: the script's paths are relative to it.
  const fs::path data = figdir / "data";
  const int status =
      std::system(("cd " + shell_quote(figdir.string()) + " && " + shell_quote(program()) + " " +
                   shell_quote((fs::path("data") / script).string()) + " >" +
                   shell_quote(fs::absolute(data / log).string()) + " 2>&1")
                      .c_str());
  if (status != 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw Error("gnuplot failed on " + (data / script).string() + ":\n" +
                host::read_text(data / log));
}

// Runs gnuplot on the script in the figures folder and checks that every figure was written.
// figures.gp draws them all (what restyling a figure edits); they are drawn by one gnuplot per
// core, each on its share of them (figures_K.gp), as a large study has a hundred. The shares'
// scripts and logs go once drawn (their logs joined in gnuplot.log), so the folder holds the same
// files for any core count; a failed share's stay, for its log.
void run_gnuplot(const fs::path& figdir, const Script& sc) {
  const fs::path data = figdir / "data";
  write_atomically(data / "figures.gp", sc.text());
  const size_t parts =
      std::min(sc.figures().size(), static_cast<size_t>(std::max(1, default_threads())));
  auto share = [](const char* stem, size_t k, const char* ext) {
    return std::string(stem) + "_" + std::to_string(k + 1) + ext;
  };
  if (parts <= 1) {
    gnuplot_on(figdir, "figures.gp", "gnuplot.log");
  } else {
    for (size_t k = 0; k < parts; ++k)
      write_atomically(data / share("figures", k, ".gp"), sc.text(k, parts));
    detail::parallel_for(parts, static_cast<int>(parts), [&](size_t k) {
      gnuplot_on(figdir, share("figures", k, ".gp"), share("gnuplot", k, ".log"));
    });
    std::string log;
    for (size_t k = 0; k < parts; ++k) {
      log += host::read_text(data / share("gnuplot", k, ".log"));
      fs::remove(data / share("gnuplot", k, ".log"));
      fs::remove(data / share("figures", k, ".gp"));
    }
    write_atomically(data / "gnuplot.log", log);
  }
  for (const auto& f : sc.figures())
    for (const char* ext : {".svg", ".png"})
      if (!fs::exists(figdir / (f.name + ext)) || fs::file_size(figdir / (f.name + ext)) == 0)
        throw Error("gnuplot wrote no " + (figdir / (f.name + ext)).string() +
                    " (log: " + (data / "gnuplot.log").string() + ")");
}

}  // namespace

bool gnuplot_available() {
  return std::system(("command -v " + shell_quote(program()) + " >/dev/null 2>&1").c_str()) == 0;
}

// Every figure of a study in the report's order.
std::vector<Figure> draw_figures(const fs::path& dir, const Analysis& a, const StudyData& data) {
  return draw_figures(dir, a, data, figure_layout(a, data));
}

std::vector<Figure> draw_figures(const fs::path& dir, const Analysis& a, const StudyData& data,
                                 const FigureLayout& l) {
  if (!gnuplot_available())
    throw Error("gnuplot ('" + program() +
                "') is not installed: install Debian's gnuplot-nox (scripts/setup.sh does) and run "
                "`lithe report " +
                dir.string() + "` to draw the figures");
  const fs::path figdir = dir / "figures";
  Script sc(figdir / "data");
  if (!a.scratch.empty()) scratch_figure(sc, figdir, a, data, l);
  similarity_figures(sc, figdir, a, data, l);
  ratio_figures(sc, figdir, a, data, l);
  transfer_curve_figures(sc, figdir, a, data, l);
  scatter_figures(sc, figdir, a, data, l);
  correlation_histograms(sc, figdir, a);
  if (sc.figures().empty()) return {};
  run_gnuplot(figdir, sc);
  return sc.figures();
}

}  // namespace lithe::study
