// Running a study (docs/specs.md): the scratch runs (every (activity, run) pair trains one
// learner from scratch), the source choice (each source activity's scratch run with the highest
// final reward), the transfer runs (for each (source, target, variant, seed) a learner starts
// from the source policy and trains on the target; a scratch baseline trains on each target
// with the same seeds), the similarity matrices, and then the analysis, figures and report
// (report.h), results.json last. Runs are jobs (executor.h). Results go to an output folder,
// written as they are produced, so a killed study loses at most the runs in progress and a
// rerun with the same spec resumes where it stopped (docs/specs.md, "What a results folder
// guarantees": the lock, what counts as complete, what resume verifies). A run is identified by
// its own inputs, so a grown spec reuses every run whose inputs did not change (docs/specs.md,
// "Growing a study").
//
// <out>/.lock                              flock(2) of the process running the study (its pid)
// <out>/spec.yaml                          the resolved spec (all parameters, versions)
// <out>/runs/<activity>/run_<k>/episodes.csv   one line per finished episode, written through
// <out>/runs/<activity>/run_<k>/policy         the learner's saved policy (keep_policies)
// <out>/runs/<activity>/run_<k>/result.json    written last, atomically: the run is complete;
//                                              its inputs and their digest, job, activity,
//                                              run, seed, checksums
// <out>/runs/<activity>/run_<k>/error.txt      why a run failed (the study goes on)
// <out>/reference/<activity>/...              a scratch activity's reference run: the random
//                                              policy's episodes.csv, and result.json with the
//                                              planner's solution (docs/analysis.md, "References")
// <out>/baseline/<target>/seed_<k>/...        a transfer target's scratch baseline (same files)
// <out>/transfer/<variant>/<source>/<target>/seed_<k>/...   a transfer run (same files; its
//                                              result.json also records the source policy's
//                                              checksum, and a changed source redoes it)
// <out>/summary.csv, <out>/summary.json        per activity, over its scratch runs
// <out>/curves.csv, similarity.csv, failures.csv, matrices/, figures/, report.md, report.html,
// <out>/results.json                           the analysis (report.h), results.json last
#ifndef LITHE_STUDY_RUN_H_
#define LITHE_STUDY_RUN_H_

#include <filesystem>
#include <iosfwd>
#include <string>
#include <utility>
#include <vector>

#include "lithe/host/registry.h"
#include "lithe/study/activities.h"
#include "lithe/study/spec.h"

namespace lithe::study {

struct RunOptions {
  std::filesystem::path out;         // output folder
  std::ostream* progress = nullptr;  // progress lines (nullptr = silent)
  std::ostream* warnings = nullptr;  // runs found damaged and redone (nullptr = silent)
  bool trace = false;                // every run it trains writes steps.csv (docs/specs.md)
};

// One activity's figures over its complete runs (the rows of summary.csv).
struct ActivitySummary {
  std::string activity;
  size_t runs = 0;
  double mean_reward = 0, mean_reward_sd = 0;    // per-run mean episode reward
  double final_reward = 0, final_reward_sd = 0;  // per-run mean over the last 10% of episodes
  double success_rate = 0, invalid_action_rate = 0;
};

struct StudyOutcome {
  std::vector<ActivitySummary> summary;  // one per activity, spec order
  size_t runs_total = 0;
  size_t runs_done = 0;     // run now
  size_t runs_resumed = 0;  // complete from an earlier invocation, skipped
  size_t runs_redone = 0;   // of runs_done: found complete, but with other inputs or damaged files
  // The reference runs (train.references: a random policy and the planner per scratch
  // activity), counted apart from the learner's runs above.
  size_t references_total = 0, references_done = 0, references_resumed = 0;
  std::vector<std::string> failures;  // "<run>: <error>", "summary: <error>"
  std::vector<std::string> missing;   // what the analysis could not compute, and why
  size_t figures = 0;                 // figures drawn
  std::string figures_note;           // why there are none, if there are none
  bool interrupted = false;           // a stop was requested (SIGINT, SIGTERM): rerun to resume
  size_t runs_interrupted = 0;        // not finished because of it (redone on resume)
};

// Runs `spec`, its runs on `spec.threads` threads (and over MPI ranks, executor.h). Throws
// SpecError when `out` holds results of another study (another name, a sweep), or a result.json
// that is not JSON or not this run's (another job, activity or run index); lithe::Error when
// another process holds the folder; host::WriteError when the spec cannot be written. A run whose
// files cannot be written is a failed run, and a summary that cannot be written a failure too (both
// in `failures`).
StudyOutcome run_study(const Spec& spec, const host::Registry& registry, const RunOptions& options);

// What run_study would do with a folder (lithe validate --out, docs/specs.md "Growing a
// study"), per phase and group of runs (scratch: activity; transfer: a target's baselines, or
// a variant's runs on a target): how many runs it would reuse, redo (their inputs changed or
// their files did not verify), run new, and, for transfer runs that verify, how many wait on a
// source whose scratch runs are not all reused (reused if the source policy chosen comes out
// the same). Reads, never writes. Throws what run_study throws for a foreign folder.
struct RunGroup {
  Phase phase = Phase::scratch;
  // "storing_food", "reference storing_food", "baseline storing_food", "paper -> storing_food"
  std::string group;
  size_t reused = 0, redone = 0, fresh = 0, pending = 0;
};
struct Forecast {
  std::vector<RunGroup> groups;
  std::vector<std::string> redo_reasons;  // why runs are redone, the first few
  size_t redone_total = 0;
  std::string note;  // what cannot be told yet (transfer runs planned after the screening)
  RunGroup total(Phase phase) const;  // the sums over the phase's groups, as group "all"
};
Forecast forecast_study(const Spec& spec, const host::Registry& registry,
                        const std::filesystem::path& out);

}  // namespace lithe::study

#endif  // LITHE_STUDY_RUN_H_
