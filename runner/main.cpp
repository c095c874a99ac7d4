// lithe: the runner. Loads plugins, validates experiment specs and runs them.
#include <cerrno>
#include <cstring>
#include <iostream>

#include "cli.h"
#include "lithe/host/spec_error.h"
#include "lithe/sdk/error.h"
#include "lithe/study/executor.h"
#include "version.h"

namespace lithe::runner {

const host::Registry& Context::registry() {
  if (!registry_) {
    std::vector<std::filesystem::path> extra(plugin_paths.begin(), plugin_paths.end());
    registry_ = std::make_unique<host::Registry>();
    registry_->scan(host::plugin_search_path(extra));
  }
  return *registry_;
}

void Context::warn_problems() {
  if (warned_ || !registry_) return;
  warned_ = true;
  for (const auto& p : registry_->problems())
    std::cerr << "warning: skipped plugin " << p.path.string() << ": " << p.message << "\n";
}

}  // namespace lithe::runner

int main(int argc, char** argv) {
  using namespace lithe::runner;
  // Started by mpirun/srun: MPI for the whole process (a plain launch never touches MPI).
  lithe::study::MpiSession mpi(&argc, &argv);
  CLI::App app{"lithe: language-informed transfer for household embodied activities"};
  app.require_subcommand(1);
  // Global options (--plugin-path, --quiet) are accepted after the subcommand too.
  app.fallthrough();
  app.set_version_flag("--version", std::string("lithe ") + LITHE_VERSION + "\nSDK ABI version " +
                                        std::to_string(LITHE_SDK_ABI_VERSION) + "\ngit revision " +
                                        LITHE_GIT_REVISION);
  Context ctx;
  app.add_option("--plugin-path", ctx.plugin_paths,
                 "extra folder to load plugins from (after the built-in one, before "
                 "LITHE_PLUGIN_PATH); repeatable")
      ->type_name("DIR")
      ->allow_extra_args(false);  // one folder each, so a positional may follow
  app.add_flag("-q,--quiet", ctx.quiet, "print only results and errors");

  Action run;
  add_plugins_commands(app, ctx, run);
  add_run_commands(app, ctx, run);
  add_activities_commands(app, ctx, run);
  add_solve_command(app, ctx, run);
  add_bench_commands(app, ctx, run);
  add_scene_commands(app, ctx, run);
  add_report_command(app, ctx, run);
  add_findings_command(app, ctx, run);
  add_rerun_command(app, ctx, run);
  add_encoder_commands(app, ctx, run);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int code = app.exit(e);
    return code == 0 ? kExitOk : kExitUsage;
  }
  try {
    int code = run ? run() : kExitUsage;
    ctx.warn_problems();
    // What went to stdout counts as written only if it reached its file (> /dev/full, a full
    // disk, a closed pipe): a command whose output was lost does not exit 0.
    errno = 0;
    std::cout.flush();
    if (!std::cout) {
      std::cerr << "error: cannot write standard output"
                << (errno ? std::string(": ") + std::strerror(errno) : std::string()) << "\n";
      return kExitRunFailure;
    }
    return code;
  } catch (const lithe::host::SpecError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const lithe::host::LoadError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const lithe::host::UnknownPlugin& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const lithe::InvalidArgument& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitRunFailure;
  }
}
