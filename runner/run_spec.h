// How lithe run, lithe validate and lithe rerun read a spec and run it: a plain study or a
// sweep (lithe/study/sweep.h), checked the same way and run into one folder.
#ifndef LITHE_RUNNER_RUN_SPEC_H_
#define LITHE_RUNNER_RUN_SPEC_H_

#include <functional>
#include <optional>

#include "cli.h"
#include "lithe/host/yaml_params.h"
#include "lithe/study/run.h"
#include "lithe/study/spec.h"
#include "lithe/study/sweep.h"

namespace lithe::runner {

struct LoadedSpec {
  study::Spec spec;                   // the study; of a sweep, its first setting
  std::optional<study::Sweep> sweep;  // a spec with a sweep block
};

// Reads the document `fresh()` returns (read anew on every call: a sweep loads each setting on
// its own copy), its plugin_path first.
LoadedSpec load_spec_doc(Context& ctx, const std::function<host::YamlDoc()>& fresh);
// Loads every activity and makes every plugin of every setting (errors at their lines); false
// when the activities' diagnosis found a problem (printed).
bool check_spec(Context& ctx, const LoadedSpec& spec);
// Runs it into opt.out (progress and warnings set here), prints the summary; the exit code.
int run_loaded(Context& ctx, const LoadedSpec& spec, study::RunOptions opt);

}  // namespace lithe::runner

#endif  // LITHE_RUNNER_RUN_SPEC_H_
