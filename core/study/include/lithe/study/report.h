// The files a study leaves for people and programs: results.json, curves.csv, the matrices as
// CSV, figures drawn with gnuplot (SVG and PNG), report.md and a self-contained report.html.
// `read_study_folder` reads back what `write_inputs` wrote, so `lithe report DIR` redraws every
// output from the folder alone. Layout and schema: docs/specs.md.
//
// <dir>/curves.csv                   every learning curve, long form (the analysis' input)
// <dir>/similarity/<encoder>.csv     one similarity matrix per encoder (input)
// <dir>/failures.csv                 runs that failed, and why (input; absent when none did)
// <dir>/results.json                 provenance, options and every figure of the analysis
// <dir>/matrices/*.csv               the transfer matrices (means, ci_low, ci_high)
// <dir>/figures/*.svg, *.png         heatmaps, learning curves, scatter plots
// <dir>/report.md, report.html       the report
#ifndef LITHE_STUDY_REPORT_H_
#define LITHE_STUDY_REPORT_H_

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lithe/study/analysis.h"
#include "lithe/study/figure_layout.h"

namespace lithe::study {

// The paper's Table 1 (final mean reward of the scratch learner), for comparison.
struct PaperFinal {
  const char* activity;
  const char* short_name;
  double final_reward;
};
const std::vector<PaperFinal>& paper_table1();

// Writes the analysis' inputs: curves.csv, similarity/<encoder>.csv, failures.csv.
void write_inputs(const std::filesystem::path& dir, const StudyData& data);
// Reads them back; errors name the file, line and column. A folder without curves.csv but with
// a scratch study's runs/ (run.h) is read from those: complete runs as curves, the others as
// failures with their error.txt.
StudyData read_study_folder(const std::filesystem::path& dir);
StudyData read_scratch_runs(const std::filesystem::path& dir);

// Provenance every results.json carries besides what the caller adds (resolved spec, plugins):
// lithe's version, the SDK ABI version, the git revision built from, the compiler.
nlohmann::json build_provenance();

// results.json (write_outputs writes the matrices/*.csv before it).
// `metrics`: run-time figures the study records besides the analysis (the encoder caches'
// hits and misses), written as results.json's `metrics` when not null.
void write_results(const std::filesystem::path& dir, const Analysis& a, const StudyData& data,
                   const nlohmann::json& provenance, const nlohmann::json& metrics);

// Figures through gnuplot (a subprocess). Throws lithe::Error naming the package when gnuplot
// is not installed. Returns the figures' base names (without extension), in report order.
struct Figure {
  std::string name;  // file stem in <dir>/figures
  std::string caption;
};
// `layout`: figure_layout(a, data), which the report's label key shares (computed once).
std::vector<Figure> draw_figures(const std::filesystem::path& dir, const Analysis& a,
                                 const StudyData& data, const FigureLayout& layout);
std::vector<Figure> draw_figures(const std::filesystem::path& dir, const Analysis& a,
                                 const StudyData& data);
bool gnuplot_available();

// report.md and report.html; `figures` may be empty (then the report says why); `layout` as the
// figures were drawn with.
void write_report(const std::filesystem::path& dir, const Analysis& a, const StudyData& data,
                  const FigureLayout& layout, const std::vector<Figure>& figures,
                  const std::string& figures_note, const nlohmann::json& provenance);

// Everything after the runs: analysis, matrices, figures, report, and results.json last. `log` gets
// one line per step (nullptr: silent). A missing gnuplot is reported in the report and the
// log, not thrown: the numbers are still written; so is gnuplot failing, but that is marked
// `figures_failed` for the caller to fail. Matrices and figures an earlier write left that this one
// does not produce (other windows) are removed, and temporaries of killed processes.
struct ReportOutcome {
  Analysis analysis;
  std::vector<Figure> figures;
  std::string figures_note;     // why there are no figures, if there are none
  bool figures_failed = false;  // gnuplot is installed and failed: the figures are a failure
};
ReportOutcome write_outputs(const std::filesystem::path& dir, const StudyData& data,
                            const AnalysisOptions& options, const nlohmann::json& provenance,
                            std::ostream* log, const nlohmann::json& metrics);

// What `lithe report DIR` redraws a study folder with: its data (read_study_folder), the options
// and provenance of its results.json when that was written for the folder's spec.yaml, else the
// spec's own options (transfer.windows, the analysis block) and the spec as provenance. Throws
// InvalidArgument for another study's results.json (the first line where the specs differ) and
// what the bounded YAML reader throws for a spec.yaml it refuses.
struct FolderInputs {
  StudyData data;
  AnalysisOptions options;
  nlohmann::json provenance, metrics;
  uint64_t transfer_episodes = 0;  // a transfer run's length (0: no transfer study)
  std::string episodes_from;       // where that length comes from, for messages
};
FolderInputs read_report_folder(const std::filesystem::path& dir);
// Refuses a window longer than the transfer runs, as the spec's validation does; `given_as`
// names where the windows came from (--windows).
void check_windows(const FolderInputs& in, const std::vector<uint64_t>& windows,
                   const std::string& given_as);

// Analysis options recorded in results.json, so a redraw computes the same numbers.
nlohmann::json options_json(const AnalysisOptions& o);
AnalysisOptions options_from_json(const nlohmann::json& j, const std::string& file);

}  // namespace lithe::study

#endif  // LITHE_STUDY_REPORT_H_
