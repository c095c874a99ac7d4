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
constexpr int kExitRunFailure = 1;  // the work itself failed (a plugin threw while running)
constexpr int kExitUsage = 2;       // bad command line, spec, plugin name or parameter

struct Context {
  std::vector<std::string> plugin_paths;  // --plugin-path, in order
  bool quiet = false;
  // The registry over the search path, built on first use.
  const host::Registry& registry();
  // Prints load problems of scanned plugins once, as warnings on stderr.
  void warn_problems();

 private:
  std::unique_ptr<host::Registry> registry_;
  bool warned_ = false;
};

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

}  // namespace lithe::runner

#endif  // LITHE_RUNNER_CLI_H_
