// Running a study: every (activity, run) pair trains one learner from scratch; results go to
// an output folder, written as they are produced, so a killed study loses at most the run in
// progress and a rerun with the same spec resumes where it stopped.
//
// <out>/spec.yaml                          the resolved spec (all parameters, versions)
// <out>/runs/<activity>/run_<k>/episodes.csv   one line per finished episode, flushed
// <out>/runs/<activity>/run_<k>/policy         the learner's saved policy
// <out>/runs/<activity>/run_<k>/result.json    written last: the run is complete
// <out>/runs/<activity>/run_<k>/error.txt      why a run failed (the study goes on)
// <out>/summary.csv, <out>/summary.json        per activity, over its runs
#ifndef LITHE_STUDY_RUN_H_
#define LITHE_STUDY_RUN_H_

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "lithe/host/registry.h"
#include "lithe/sdk/activity.h"
#include "lithe/study/spec.h"

namespace lithe::study {

// The activity plugin (with its default parameters) serving `name`. Throws InvalidArgument
// with a did-you-mean when none does, or when several do.
ActivityChoice find_activity(const host::Registry& registry, const std::string& name);

// The activity a choice names, completed (options, texts, display names, abilities) the way
// every simulator receives it.
ActivityData load_activity(const host::Registry& registry, const ActivityChoice& choice);
inline ActivityData load_activity(const host::Registry& registry, const std::string& name) {
  return load_activity(registry, find_activity(registry, name));
}

struct RunOptions {
  std::filesystem::path out;       // output folder
  std::ostream* progress = nullptr;  // progress lines (nullptr = silent)
};

struct StudyOutcome {
  size_t runs_total = 0;
  size_t runs_done = 0;     // run now
  size_t runs_resumed = 0;  // complete from an earlier invocation, skipped
  std::vector<std::string> failures;  // "<activity> run <k>: <error>"
};

// Runs `spec`. Throws SpecError when `out` holds results of a different spec.
StudyOutcome run_study(const Spec& spec, const host::Registry& registry, const RunOptions& options);

}  // namespace lithe::study

#endif  // LITHE_STUDY_RUN_H_
