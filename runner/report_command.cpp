// lithe report DIR: redraws results.json, the matrices, the figures and the report of a study
// folder from its inputs (curves.csv, similarity.csv, failures.csv) alone.
#include <charconv>
#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "cli.h"
#include "lithe/sdk/error.h"
#include "lithe/study/report.h"
#include "lithe/study/sweep.h"

namespace lithe::runner {

namespace {

// Read as text: CLI11 would wrap -3 into an unsigned 18446744073709551613, and its range check
// prints "Value 0 not in range 0.000000 to 1797693...".
struct ReportArgs {
  std::string dir;
  std::vector<std::string> windows;
  std::string resamples, seed, reward_floor;
};

// An integer of at least `min`, or InvalidArgument in the words of the spec's validation.
uint64_t count_arg(const std::string& option, const std::string& text, int64_t min) {
  int64_t v = 0;
  const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || p != text.data() + text.size())
    throw InvalidArgument(option + ": expected an int, got '" + text + "'");
  if (ec != std::errc() || v < min)
    throw InvalidArgument(option + ": " + text + " is out of range [" + std::to_string(min) +
                          ", inf]");
  return static_cast<uint64_t>(v);
}

// A finite number, or InvalidArgument naming the option.
double real_arg(const std::string& option, const std::string& text) {
  double v = 0;
  const auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || p != text.data() + text.size() || ec != std::errc() || !std::isfinite(v))
    throw InvalidArgument(option + ": expected a finite number, got '" + text + "'");
  return v;
}

std::optional<std::vector<uint64_t>> windows_arg(const std::vector<std::string>& texts) {
  if (texts.empty()) return std::nullopt;
  std::vector<uint64_t> windows;
  for (const auto& t : texts) {
    const uint64_t w = count_arg("--windows", t, 1);
    if (std::find(windows.begin(), windows.end(), w) != windows.end())
      throw InvalidArgument("--windows: window " + std::to_string(w) + " is listed twice");
    windows.push_back(w);
  }
  return windows;
}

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
                  "transfer windows in episodes, each at most a transfer run's length "
                  "(default: as recorded, else the spec's)")
      ->type_name("W...");
  cmd->add_option("--resamples", args->resamples,
                  "bootstrap resamples, at least 1 (default: as recorded, else the spec's)")
      ->type_name("N");
  cmd->add_option("--seed", args->seed, "bootstrap seed (default: as recorded, else the spec's)")
      ->type_name("S");
  cmd->add_option("--reward-floor", args->reward_floor,
                  "the lowest possible episode reward, the transfer ratio's zero (default: as "
                  "recorded, else the spec's analysis.reward_floor, else the paper's -64)")
      ->type_name("F");
  cmd->callback([&ctx, &run, args] {
    run = [&ctx, args] {
      namespace fs = std::filesystem;
      const fs::path dir = args->dir;
      if (report_sweep(dir)) return kExitOk;
      // The command line first: a typing error costs no reading.
      const auto windows = windows_arg(args->windows);
      const auto resamples = args->resamples.empty()
                                 ? std::nullopt
                                 : std::optional(count_arg("--resamples", args->resamples, 1));
      const auto seed =
          args->seed.empty() ? std::nullopt : std::optional(count_arg("--seed", args->seed, 0));
      const auto floor = args->reward_floor.empty()
                             ? std::nullopt
                             : std::optional(real_arg("--reward-floor", args->reward_floor));
      // What an earlier results.json of this spec recorded is kept: the provenance of the
      // runs, their metrics, and the options, so a redraw computes the same numbers.
      study::FolderInputs in = study::read_report_folder(dir);
      if (windows) in.options.windows = *windows;
      if (resamples) in.options.bootstrap.resamples = *resamples;
      if (seed) in.options.bootstrap.seed = *seed;
      if (floor) in.options.reward_floor = *floor;
      study::check_windows(in, in.options.windows,
                           windows ? "--windows" : "the recorded analysis_options.windows");
      auto out = study::write_outputs(dir, in.data, in.options, in.provenance,
                                      ctx.quiet ? nullptr : &std::cerr, in.metrics);
      std::cout << "report: " << (dir / "report.html").string() << " (" << out.figures.size()
                << " figures, " << out.analysis.missing.size() << " missing item(s))\n";
      if (out.figures_failed) {
        std::cerr << "failed: " << out.figures_note << "\n";
        return kExitRunFailure;
      }
      return kExitOk;
    };
  });
}

}  // namespace lithe::runner
