// analysis_bench [--activities N] [--seeds K] [--episodes E] [--resamples B]
//                [--permutations P] [--threads T] [--out DIR]
// The analysis of a synthetic all-pairs study (N x (N - 1) pairs, default 91: the all-pairs
// BEHAVIOR-100 study's size), timed: analyze() with the given resamples and permutations on T
// threads, and, with --out, the whole `lithe report` path (curves.csv written, read back,
// analysed, results.json, matrices and report written) in DIR. One JSON line: wall seconds, and
// the process's CPU seconds (gnuplot, a child, not included) of each stage.
#include <chrono>
#include <cstring>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lithe/sdk/cpu_clock.h"
#include "lithe/study/analysis.h"
#include "lithe/study/report.h"
#include "lithe/study/test/synthetic_all_pairs.h"

using namespace lithe;

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

int run(int argc, char** argv) {
  test::AllPairsShape shape;
  shape.activities = 91;
  study::AnalysisOptions opt;
  std::string out;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i], value = argv[i + 1];
    if (key == "--activities")
      shape.activities = std::stoul(value);
    else if (key == "--seeds")
      shape.seeds = std::stoull(value);
    else if (key == "--episodes")
      shape.episodes = std::stoul(value);
    else if (key == "--resamples")
      opt.bootstrap.resamples = std::stoull(value);
    else if (key == "--permutations")
      opt.permutations = std::stoull(value);
    else if (key == "--threads")
      opt.threads = std::stoi(value);
    else if (key == "--out")
      out = value;
    else {
      std::cerr << "analysis_bench: unknown option " << key
                << " (valid: --activities --seeds --episodes --resamples --permutations "
                   "--threads --out)\n";
      return 2;
    }
  }
  const study::StudyData data = test::synthetic_all_pairs(shape);
  auto t0 = std::chrono::steady_clock::now();
  double cpu0 = process_cpu_seconds();
  const study::Analysis a = study::analyze(data, opt);
  const double analyze_s = seconds_since(t0), analyze_cpu = process_cpu_seconds() - cpu0;
  nlohmann::json j{
      {"activities", shape.activities},
      {"pairs", shape.activities * (shape.activities - 1)},
      {"seeds", shape.seeds},
      {"episodes", shape.episodes},
      {"resamples", opt.bootstrap.resamples},
      {"permutations", opt.permutations},
      {"threads", opt.threads},
      {"analyze_seconds", analyze_s},
      {"analyze_cpu_seconds", analyze_cpu},
      {"pooled_spearman", a.correlation.empty() ? 0.0 : a.correlation[0].spearman.value},
      // Its interval: a check that a faster analysis computes the same numbers.
      {"pooled_spearman_ci",
       a.correlation.empty()
           ? std::vector<double>{}
           : std::vector<double>{a.correlation[0].spearman.low, a.correlation[0].spearman.high}},
      {"mantel_p", a.correlation.empty() ? 0.0 : a.correlation[0].mantel.p_greater}};
  if (!out.empty()) {
    study::write_inputs(out, data);
    t0 = std::chrono::steady_clock::now();
    cpu0 = process_cpu_seconds();
    const study::StudyData back = study::read_study_folder(out);
    j["read_seconds"] = seconds_since(t0);
    j["read_cpu_seconds"] = process_cpu_seconds() - cpu0;
    study::write_outputs(out, back, opt, study::build_provenance(), nullptr, nullptr);
    j["report_seconds"] = seconds_since(t0);  // reading, analysis, figures, files
    j["report_cpu_seconds"] = process_cpu_seconds() - cpu0;
  }
  std::cout << j.dump() << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "analysis_bench: " << e.what() << "\n";
    return 1;
  }
}
