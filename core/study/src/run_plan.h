// The plan of a study (run.h): every run, fixed before any starts, and the source policy of
// each transfer run, fixed once the scratch runs are done.
#ifndef LITHE_STUDY_SRC_RUN_PLAN_H_
#define LITHE_STUDY_SRC_RUN_PLAN_H_

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "lithe/host/registry.h"
#include "lithe/study/analysis.h"
#include "lithe/study/spec.h"
#include "run_files.h"
#include "run_inputs.h"

namespace lithe::study::detail {

// One run of the study: a scratch run, a scratch baseline of a transfer target, a transfer
// learner, or a scratch activity's reference run (the random policy, then the planner). Everything
// it needs is fixed before any run starts (but the source policy, fixed after the scratch runs), so
// jobs share nothing mutable.
struct RunPlan {
  Phase study = Phase::scratch;
  std::string source, target, variant;  // as in curves.csv
  uint64_t index = 0;                   // run k, or seed index k
  std::filesystem::path dir;
  RunIdentity id;
  const ActivityChoice* activity = nullptr;  // the activity trained on
  Params learner;
  Budget budget;
  const Params* init_options = nullptr;  // transfer: the variant's init_from options
  std::string source_policy;             // transfer: the source policy's file
  std::string no_source;                 // transfer: why there is no source policy
  std::string label;                     // for progress lines
  bool keep_policy = true;               // keep_policies (docs/specs.md)
  const InputBlocks* blocks = nullptr;   // the study's (StudyPlan::blocks)
};

// The run's inputs (run_inputs.h), as its result.json records them.
nlohmann::json inputs_of(const RunPlan& p);

struct StudyPlan {
  std::vector<RunPlan> scratch;   // the scratch study's runs, activity by activity
  std::vector<RunPlan> transfer;  // the baselines first (targets in spec order), then transfer
  // One per scratch activity (train.references), run in the scratch phase's batch; never a
  // source policy, never among the scratch statistics.
  std::vector<RunPlan> references;
  std::shared_ptr<const InputBlocks> blocks;
  std::shared_ptr<const host::TextChecksum> spec_digest;  // of the resolved spec (older folders)
};

// Every run of `spec` into the folder `out`, its seeds from (spec seed, run index) alone, its
// identity from its own inputs; `resolved` is the resolved spec's text (what result.json files
// of older lithe versions recorded the digest of). With targets by learned_below the transfer
// runs are planned after the scratch phase (plan_transfer).
StudyPlan plan_study(const Spec& spec, const host::Registry& reg, const std::filesystem::path& out,
                     const std::string& resolved);

// The baselines and transfer runs of `spec` with these targets (spec.transfer.targets, or the
// ones select_targets kept), identified with `plan`'s blocks of inputs.
std::vector<RunPlan> plan_transfer(const Spec& spec, const std::vector<std::string>& targets,
                                   const host::Registry& reg, const std::filesystem::path& out,
                                   const StudyPlan& plan);

// The targets of `transfer.targets: {learned_below: R}`: each candidate whose final reward
// (mean over the last 10% of a run's episodes, as for the source policy) averaged over its
// finished scratch runs is below R, in spec order; the others go to `left_out` with that mean
// (a candidate without a finished scratch run too: nothing says scratch fails on it).
std::vector<std::string> select_targets(const Spec& spec, const std::vector<Curve>& scratch_curves,
                                        std::vector<LeftOut>& left_out);

// What an earlier invocation left of the plan's runs: reused, redone, new (run.h, Forecast).
struct EarlierRuns {
  std::vector<const RunPlan*> reused, redone, fresh;
  std::vector<std::string> redo_reasons;  // one per redone run
};

// Checks that every complete run found is this study's (throws SpecError on one that is not),
// before anything is written, so a refused folder is left as it was; reads result.json files
// only. `verify_files`: also the checksums of the files (validate --out's forecast; lithe run
// checks them in each run's job, on the thread pool). Adds to `found`.
void check_earlier_runs(const std::vector<RunPlan>& runs, bool verify_files, EarlierRuns& found);
EarlierRuns check_earlier_runs(const StudyPlan& plan, bool verify_files);

// The source policy of each source activity: its scratch run with the highest final reward (mean
// over the last 10% of its episodes; the lowest run index on ties). Sets each transfer run's
// source_policy and source checksum, or no_source when the source has no finished scratch run.
void choose_source_policies(const Spec& spec, const std::filesystem::path& out,
                            const std::vector<Curve>& scratch_curves,
                            std::vector<RunPlan>& transfer);

}  // namespace lithe::study::detail

#endif  // LITHE_STUDY_SRC_RUN_PLAN_H_
