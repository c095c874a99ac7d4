// Running studies (run.h) in steps, so that a sweep (sweep.h) runs the runs of all its settings
// in one batch per phase: one thread pool and the MPI ranks for every setting.
#ifndef LITHE_STUDY_SRC_RUN_STUDIES_H_
#define LITHE_STUDY_SRC_RUN_STUDIES_H_

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "lithe/activity/taxonomy.h"
#include "lithe/host/files.h"
#include "lithe/host/registry.h"
#include "lithe/study/run.h"
#include "run_plan.h"
#include "study_files.h"

namespace lithe::study::detail {

// One study of an invocation: a plain spec, or one setting of a sweep.
struct StudyState {
  const Spec* spec = nullptr;
  std::filesystem::path out;
  std::string job_prefix;  // "" or the setting's folder and '/': job ids unique over the batch
  std::string resolved;    // the resolved spec's text
  StudyPlan plan;
  std::optional<host::FolderLock> lock;
  std::optional<activity::Taxonomy> taxonomy;
  StudyResults results;
  StudyOutcome outcome;
  std::vector<Curve> scratch_curves, transfer_curves;
  std::vector<Reference> references;  // the reference runs', spec order
};

// The resolved spec's text: what spec.yaml holds and each result.json's digest covers.
std::string resolved_spec_text(const Spec& spec, const host::Registry& reg);
// Throws SpecError when `spec_file` holds another text than `resolved`, naming the first
// differing line.
void check_same_spec(const Spec& spec, const std::filesystem::path& out,
                     const std::filesystem::path& spec_file, const std::string& resolved);

// Throws SpecError when `spec_file` is of another study (another name): a study grows in its
// folder under any spec of its name, its runs saying what they were made from.
void check_same_study(const Spec& spec, const std::filesystem::path& out,
                      const std::filesystem::path& spec_file);

// Resolves, (locks when `lock`,) checks that `out` holds this study's results or none, plans,
// checks that the runs found are this study's, writes spec.yaml when it is new or grew, removing
// the old spec's analysis first (rank 0 alone checks and writes, with MPI).
void prepare_study(StudyState& study, const host::Registry& reg, bool lock);
// The scratch runs of every study as one batch, the source policies, the transfer runs as one
// batch; `name` labels the progress lines.
void run_studies(const std::vector<StudyState*>& studies, const host::Registry& reg,
                 const RunOptions& opt, const std::string& name);
// The study-level files (rank 0): the curves in order, the similarity, summary and analysis.
void finish_study(StudyState& study, const host::Registry& reg, const RunOptions& opt);

}  // namespace lithe::study::detail

#endif  // LITHE_STUDY_SRC_RUN_STUDIES_H_
