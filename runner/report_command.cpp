// lithe report DIR: redraws results.json, the matrices, the figures and the report of a study
// folder from its inputs (curves.csv, similarity.csv, failures.csv) alone.
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli.h"
#include "lithe/sdk/error.h"
#include "lithe/study/report.h"
#include "lithe/study/sweep.h"

namespace lithe::runner {

namespace {

struct ReportArgs {
  std::string dir;
  std::vector<uint64_t> windows;
  uint64_t resamples = 0;
  int64_t seed = -1;
};

// A sweep's folder (its results.json names the settings): the best-setting tables from the
// settings' curves; each setting is a study folder `lithe report` redraws on its own.
bool report_sweep(const std::filesystem::path& dir) {
  const std::filesystem::path file = dir / "results.json";
  if (!std::filesystem::exists(file)) return false;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(std::ifstream(file));
  } catch (const nlohmann::json::exception&) {
    return false;  // the study's own reading says what is wrong with it
  }
  if (!j.contains("sweep") || !j.contains("provenance")) return false;
  study::write_sweep_outputs(dir, j["sweep"], j["provenance"]);
  std::cout << "report: " << (dir / "report.md").string() << " (a sweep of "
            << j["sweep"]["settings"].size()
            << " settings; lithe report DIR/settings/setting_K redraws one)\n";
  return true;
}

}  // namespace

void add_report_command(CLI::App& app, Context& ctx, Action& run) {
  auto args = std::make_shared<ReportArgs>();
  auto* cmd = app.add_subcommand(
      "report",
      "redraw results.json, matrices, figures and report of a study folder from its curves");
  cmd->add_option("DIR", args->dir, "the study's output folder")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--windows", args->windows,
                  "transfer windows in episodes (default: as recorded, else 80 160)")
      ->type_name("W...");
  cmd->add_option("--resamples", args->resamples,
                  "bootstrap resamples (default: as recorded, else 10000)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--seed", args->seed, "bootstrap seed (default: as recorded, else 0)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([&ctx, &run, args] {
    run = [&ctx, args] {
      namespace fs = std::filesystem;
      const fs::path dir = args->dir;
      if (report_sweep(dir)) return kExitOk;
      const study::StudyData data = study::read_study_folder(dir);
      // What an earlier results.json recorded is kept: the provenance of the runs, their
      // metrics, and the options, so a redraw computes the same numbers.
      nlohmann::json provenance = study::folder_provenance(dir);
      study::AnalysisOptions options;
      nlohmann::json metrics;
      const fs::path previous = dir / "results.json";
      if (fs::exists(previous)) {
        nlohmann::json j;
        try {
          j = nlohmann::json::parse(std::ifstream(previous));
        } catch (const nlohmann::json::exception& e) {
          throw InvalidArgument(previous.string() + ": not valid JSON (" + e.what() +
                                "); delete it to redraw with default options");
        }
        if (j.contains("provenance")) provenance = j["provenance"];
        if (j.contains("metrics")) metrics = j["metrics"];
        if (j.contains("analysis_options"))
          options = study::options_from_json(j["analysis_options"], previous.string());
      }
      if (!args->windows.empty()) options.windows = args->windows;
      if (args->resamples) options.bootstrap.resamples = args->resamples;
      if (args->seed >= 0) options.bootstrap.seed = static_cast<uint64_t>(args->seed);
      auto out = study::write_outputs(dir, data, options, provenance,
                                      ctx.quiet ? nullptr : &std::cerr, metrics);
      std::cout << "report: " << (dir / "report.html").string() << " (" << out.figures.size()
                << " figures, " << out.analysis.missing.size() << " missing item(s))\n";
      return kExitOk;
    };
  });
}

}  // namespace lithe::runner
