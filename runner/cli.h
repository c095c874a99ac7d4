// The lithe command line: shared state of the subcommands and how each one is added.
#ifndef LITHE_RUNNER_CLI_H_
#define LITHE_RUNNER_CLI_H_

#include <CLI/CLI.hpp>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lithe/host/registry.h"

namespace lithe::runner {

// Exit codes (docs/cli.md).
constexpr int kExitOk = 0;
constexpr int kExitRunFailure = 1;     // the work itself failed (a plugin threw while running)
constexpr int kExitUsage = 2;          // bad command line, spec, plugin name or parameter
constexpr int kExitUndecided = 3;      // a bounded check ran out of budget without deciding
constexpr int kExitDiffers = 4;        // lithe rerun: the rerun's numbers differ from the record
constexpr int kExitInterrupted = 130;  // stopped by SIGINT/SIGTERM; rerunning resumes (128 + 2)

struct Context {
  std::vector<std::string> plugin_paths;  // --plugin-path, in order
  bool quiet = false;
  // The registry over the search path, built on first use.
  const host::Registry& registry();
  bool has_registry() const { return registry_ != nullptr; }
  // Prints load problems of scanned plugins once, as warnings on stderr.
  void warn_problems();

 private:
  std::unique_ptr<host::Registry> registry_;
  bool warned_ = false;
};

// A check for an unsigned count or seed option: digits only, at least `min`. CLI11 would read
// "-5" into an unsigned as 18446744073709551611, and its PositiveNumber names a range of doubles.
inline CLI::Validator whole_number(uint64_t min = 0) {
  return CLI::Validator(
      [min](std::string& text) -> std::string {
        const bool digits = !text.empty() && text.size() <= 20 &&
                            text.find_first_not_of("0123456789") == std::string::npos;
        std::string want = "expected a whole number" +
                           (min > 0 ? " of at least " + std::to_string(min) : std::string()) +
                           ", got '" + text.substr(0, 40) + "'";
        if (!digits) return want;
        try {
          if (std::stoull(text) < min) return want;
        } catch (const std::out_of_range&) {
          return "'" + text + "' is too large (at most 18446744073709551615)";
        }
        return "";
      },
      min > 0 ? "INT>=" + std::to_string(min) : "INT>=0");
}

// --seed: a whole number (whole_number), its default shown in the help.
inline CLI::Option* add_seed_option(CLI::App* cmd, uint64_t& seed, const std::string& what) {
  return cmd->add_option("--seed", seed, what)->capture_default_str()->check(whole_number());
}

// Each subcommand registers itself and sets `run` when it was chosen.
using Action = std::function<int()>;
void add_plugins_commands(CLI::App& app, Context& ctx, Action& run);
void add_run_commands(CLI::App& app, Context& ctx, Action& run);
void add_activities_commands(CLI::App& app, Context& ctx, Action& run);
void add_solve_command(CLI::App& app, Context& ctx, Action& run);
void add_bench_commands(CLI::App& app, Context& ctx, Action& run);
// `lithe bench learner` (learner_bench.cpp), under the bench command.
void add_learner_bench(CLI::App* bench_cmd, Context& ctx, Action& run);
void add_scene_commands(CLI::App& app, Context& ctx, Action& run);
void add_report_command(CLI::App& app, Context& ctx, Action& run);
void add_findings_command(CLI::App& app, Context& ctx, Action& run);
void add_rerun_command(CLI::App& app, Context& ctx, Action& run);
void add_encoder_commands(CLI::App& app, Context& ctx, Action& run);
// lithe bench encoder, under the bench command.
void add_encoder_bench(CLI::App* bench, Context& ctx, Action& run);

}  // namespace lithe::runner

#endif  // LITHE_RUNNER_CLI_H_
