// The study's figures: one gnuplot script draws every figure twice (SVG, PNG). gnuplot runs as
// a subprocess; its data files and the script stay in figures/data so a figure can be restyled.
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>

#include "lithe/host/files.h"
#include "lithe/sdk/error.h"
#include "lithe/study/report.h"
#include "report_util.h"

namespace lithe::study {

namespace fs = std::filesystem;
using namespace detail;

namespace {

const char* const kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                               "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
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
    for (const auto& [term, ext] :
         {std::pair{"svg dynamic", "svg"}, std::pair{"pngcairo", "png"}}) {
      text_ << "set terminal " << term << " size " << width << "," << height
            << " font 'Sans,12' noenhanced background '#ffffff'\n"
            << "set output " << gq(f.name + "." + ext) << "\n"
            << "reset\n"
            << body << "unset output\n";
    }
    figures_.push_back(f);
  }

  std::string text() const { return text_.str(); }
  const std::vector<Figure>& figures() const { return figures_; }

 private:
  fs::path data_;
  std::ostringstream text_;
  std::vector<Figure> figures_;
};

std::string tics(const char* axis, const std::vector<std::string>& names) {
  std::string s = std::string("set ") + axis + "tics (";
  for (size_t i = 0; i < names.size(); ++i)
    s += (i ? ", " : "") + gq(short_name(names[i])) + " " + std::to_string(i);
  return s + ")\n";
}

// A heatmap annotated with its values (and intervals when given), rows from the top.
void heatmap(Script& sc, const fs::path& dir, const Figure& f, const std::vector<std::string>& rows,
             const std::vector<std::string>& cols, const EstimateMatrix& m, bool intervals,
             double center) {
  std::string matrix, labels;
  double lo = INFINITY, hi = -INFINITY;
  for (size_t r = 0; r < rows.size(); ++r) {
    for (size_t c = 0; c < cols.size(); ++c) {
      const auto& e = m[r][c];
      matrix += (c ? " " : "") + cell(e.value);
      if (std::isnan(e.value)) continue;
      if (rows[r] != cols[c]) {  // an activity's similarity to itself would flatten the scale
        lo = std::min(lo, e.value);
        hi = std::max(hi, e.value);
      }
      labels += std::to_string(c) + " " + std::to_string(r) + " " + cell(e.value) + " " +
                cell(e.low) + " " + cell(e.high) + "\n";
    }
    matrix += "\n";
  }
  if (!(lo <= hi)) lo = hi = 0;
  if (!std::isnan(center)) {  // diverging around `center`, e.g. 1 for a ratio
    const double d = std::max({std::abs(hi - center), std::abs(center - lo), 1e-6});
    lo = center - d;
    hi = center + d;
  } else if (hi - lo < 1e-9) {
    lo -= 0.5;
    hi += 0.5;
  }
  const std::string mfile = sc.data(f.name + ".matrix", matrix);
  const std::string lfile =
      sc.data(f.name + ".labels", labels.empty() ? "0 0 NaN NaN NaN\n" : labels);
  const bool show_ci = intervals && labels.find("NaN") == std::string::npos;
  std::ostringstream b;
  b << "set title " << gq(f.caption) << "\nunset key\n"
    << tics("x", cols) << tics("y", rows) << "set tics nomirror scale 0\n"
    << "set xrange [-0.5:" << cols.size() - 0.5 << "]\nset yrange [" << rows.size() - 0.5
    << ":-0.5]\n"
    << "set xlabel 'target'\nset ylabel 'source'\n"
    << "set cbrange [" << number(lo) << ":" << number(hi) << "]\n"
    << "set palette defined (0 '#3b4cc0', 0.5 '#f4f4f4', 1 '#b40426')\n"
    << "plot " << mfile << " matrix with image, " << lfile << " using 1:2:"
    << (show_ci ? "(sprintf(\"%.2f\\n[%.2f, %.2f]\", $3, $4, $5))" : "(sprintf(\"%.2f\", $3))")
    << " with labels font ',11'\n";
  const int width = 260 + 130 * static_cast<int>(cols.size());
  const int height = 200 + (show_ci ? 80 : 60) * static_cast<int>(rows.size());
  sc.figure(dir, f, std::max(width, 560), std::max(height, 420), b.str());
}

// Mean lines with min..max bands, one per series.
struct Series {
  std::string title;
  Band band;
  const char* color = nullptr;  // nullptr: the next of kColors
};
void curves(Script& sc, const fs::path& dir, const Figure& f, const std::vector<Series>& series) {
  std::ostringstream b;
  b << "set title " << gq(f.caption) << "\nset key outside right top\nset grid\n"
    << "set xlabel 'episode'\nset ylabel 'episode reward (" << kSmoothing
    << "-episode moving average)'\nset style fill transparent solid 0.18 noborder\nplot ";
  for (size_t i = 0; i < series.size(); ++i) {
    std::string text;
    const Band& band = series[i].band;
    for (size_t e = 0; e < band.mean.size(); ++e)
      text += std::to_string(e + 1) + " " + cell(band.mean[e]) + " " + cell(band.low[e]) + " " +
              cell(band.high[e]) + "\n";
    const std::string file = sc.data(f.name + "." + std::to_string(i), text);
    const char* color = series[i].color ? series[i].color : kColors[i % std::size(kColors)];
    b << (i ? ", " : "") << file << " using 1:3:4 with filledcurves lc rgb '" << color
      << "' notitle, " << file << " using 1:2 with lines lw 2 lc rgb '" << color << "' title "
      << gq(series[i].title);
  }
  b << "\n";
  sc.figure(dir, f, 1000, 520, b.str());
}

// Scratch learning curves of every activity, one figure.
void scratch_figure(Script& sc, const fs::path& figdir, const Analysis& a, const StudyData& data) {
  std::vector<Series> s;
  for (const auto& r : a.scratch)
    s.push_back({short_name(r.activity),
                 curve_band(data, Phase::scratch, "", r.activity, kScratchVariant, kSmoothing)});
  curves(sc, figdir, {"scratch_curves", "Scratch learning curves (mean over runs, band: min..max)"},
         s);
}

// One heatmap per encoder: rows sources, columns targets as in the paper; the whole matrix
// without a transfer study.
void similarity_figures(Script& sc, const fs::path& figdir, const Analysis& a,
                        const StudyData& data) {
  for (const auto& sim : data.similarity) {
    const auto& rows = a.sources.empty() ? sim.activities : a.sources;
    const auto& cols = a.targets.empty() ? sim.activities : a.targets;
    EstimateMatrix m(rows.size(), std::vector<stats::Estimate>(cols.size()));
    for (size_t r = 0; r < rows.size(); ++r)
      for (size_t c = 0; c < cols.size(); ++c) m[r][c].value = sim.at(rows[r], cols[c]);
    heatmap(sc, figdir,
            {"similarity_" + sim.encoder, "Similarity of the descriptions (" + sim.encoder + ")"},
            rows, cols, m, false, stats::kNaN);
  }
}

// One heatmap per variant and window.
void ratio_figures(Script& sc, const fs::path& figdir, const Analysis& a) {
  for (const auto& m : a.transfer)
    for (const auto& [w, mat] : m.ratio)
      heatmap(
          sc, figdir,
          {"ratio_" + m.variant + "_W" + std::to_string(w),
           "Transfer ratio, first " + std::to_string(w) + " episodes (" + m.variant + ", 95% CI)"},
          a.sources, a.targets, mat, true, 1.0);
}

// One figure per variant and target: scratch against each source.
void transfer_curve_figures(Script& sc, const fs::path& figdir, const Analysis& a,
                            const StudyData& data) {
  for (const auto& v : a.variants)
    for (const auto& t : a.targets) {
      std::vector<Series> s{{"scratch",
                             curve_band(data, Phase::transfer, "", t, kScratchVariant, kSmoothing),
                             "#000000"}};
      for (const auto& src : a.sources) {
        Band b = curve_band(data, Phase::transfer, src, t, v, kSmoothing);
        if (!b.mean.empty()) s.push_back({"from " + short_name(src), std::move(b)});
      }
      curves(sc, figdir,
             {"curves_" + t + "_" + v, "Learning " + short_name(t) +
                                           ": scratch against each source (" + v +
                                           ", mean over seeds, band: min..max)"},
             s);
    }
}

// Similarity against transfer ratio for one pooled correlation (encoder, variant, window), one
// point series per target; nothing when it has no points.
void scatter_figure(Script& sc, const fs::path& figdir, const Analysis& a, const Correlation& c,
                    const VariantMeasures& m, const SimilarityMatrix& sim) {
  const std::string name =
      "scatter_" + c.encoder + "_" + c.variant + "_W" + std::to_string(c.window);
  std::ostringstream b;
  b << "set title "
    << gq("Similarity (" + c.encoder + ") against transfer ratio, first " +
          std::to_string(c.window) + " episodes: Spearman " + fixed(c.spearman.value, 2) +
          ", Pearson " + fixed(c.pearson.value, 2))
    << "\nset key outside right top\nset grid\nset xlabel 'similarity'\n"
    << "set ylabel 'transfer ratio (95% CI)'\nset offsets graph 0.05, graph 0.05, graph 0.1, "
       "graph 0.1\nplot ";
  double xmin = INFINITY, xmax = -INFINITY;
  size_t k = 0;
  for (size_t t = 0; t < a.targets.size(); ++t) {
    std::string text;
    for (size_t s = 0; s < a.sources.size(); ++s) {
      const auto& e = m.ratio.at(c.window)[s][t];
      const double x = sim.at(a.sources[s], a.targets[t]);
      if (std::isnan(e.value) || std::isnan(x)) continue;
      xmin = std::min(xmin, x);
      xmax = std::max(xmax, x);
      text += cell(x) + " " + cell(e.value) + " " + cell(std::isnan(e.low) ? e.value : e.low) +
              " " + cell(std::isnan(e.high) ? e.value : e.high) + "\n";
    }
    if (text.empty()) continue;
    const std::string file = sc.data(name + "." + std::to_string(t), text);
    b << (k ? ", " : "") << file << " using 1:2:3:4 with yerrorbars pt 7 ps 1.2 lc rgb '"
      << kColors[k % std::size(kColors)] << "' title " << gq("to " + short_name(a.targets[t]));
    ++k;
  }
  if (k == 0) return;
  if (!std::isnan(c.slope))
    b << ", [" << number(xmin) << ":" << number(xmax) << "] " << number(c.slope) << "*x+"
      << number(c.intercept) << " with lines lw 2 dt 2 lc rgb '#333333' title 'least squares'";
  b << ", 1 with lines lc rgb '#999999' notitle\n";
  sc.figure(figdir,
            {name, "Similarity (" + c.encoder + ") against transfer ratio, first " +
                       std::to_string(c.window) + " episodes (" + c.variant + ")"},
            1000, 560, b.str());
}

// One scatter per encoder, variant and window: the pooled correlations (no target).
void scatter_figures(Script& sc, const fs::path& figdir, const Analysis& a, const StudyData& data) {
  for (const auto& c : a.correlation) {
    if (!c.target.empty()) continue;
    const VariantMeasures* m = nullptr;
    for (const auto& x : a.transfer)
      if (x.variant == c.variant) m = &x;
    const SimilarityMatrix* sim = nullptr;
    for (const auto& x : data.similarity)
      if (x.encoder == c.encoder) sim = &x;
    if (!m || !sim) continue;
    scatter_figure(sc, figdir, a, c, *m, *sim);
  }
}

// Runs gnuplot on the script in the figures folder and checks that every figure was written.
void run_gnuplot(const fs::path& figdir, const Script& sc) {
  const fs::path script = figdir / "data" / "figures.gp";
  const fs::path log = figdir / "data" / "gnuplot.log";
  write_atomically(script, sc.text());
  // Run in the figures folder: the script's paths are relative to it.
  const int status =
      std::system(("cd " + shell_quote(figdir.string()) + " && " + shell_quote(program()) + " " +
                   shell_quote((fs::path("data") / "figures.gp").string()) + " >" +
                   shell_quote(fs::absolute(log).string()) + " 2>&1")
                      .c_str());
  if (status != 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw Error("gnuplot failed on " + script.string() + ":\n" + host::read_text(log));
  for (const auto& f : sc.figures())
    for (const char* ext : {".svg", ".png"})
      if (!fs::exists(figdir / (f.name + ext)) || fs::file_size(figdir / (f.name + ext)) == 0)
        throw Error("gnuplot wrote no " + (figdir / (f.name + ext)).string() +
                    " (log: " + log.string() + ")");
}

}  // namespace

bool gnuplot_available() {
  return std::system(("command -v " + shell_quote(program()) + " >/dev/null 2>&1").c_str()) == 0;
}

// Every figure of a study in the report's order.
std::vector<Figure> draw_figures(const fs::path& dir, const Analysis& a, const StudyData& data) {
  if (!gnuplot_available())
    throw Error("gnuplot ('" + program() +
                "') is not installed: install Debian's gnuplot-nox (scripts/setup.sh does) and run "
                "`lithe report " +
                dir.string() + "` to draw the figures");
  const fs::path figdir = dir / "figures";
  Script sc(figdir / "data");
  if (!a.scratch.empty()) scratch_figure(sc, figdir, a, data);
  similarity_figures(sc, figdir, a, data);
  ratio_figures(sc, figdir, a);
  transfer_curve_figures(sc, figdir, a, data);
  scatter_figures(sc, figdir, a, data);
  if (sc.figures().empty()) return {};
  run_gnuplot(figdir, sc);
  return sc.figures();
}

}  // namespace lithe::study
