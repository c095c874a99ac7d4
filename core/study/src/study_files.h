// The study-level files of a results folder (run.h): summary.csv and summary.json over the scratch
// runs, then the analysis inputs and outputs (report.h) with the study's provenance and the
// encoder cache's counters.
#ifndef LITHE_STUDY_SRC_STUDY_FILES_H_
#define LITHE_STUDY_SRC_STUDY_FILES_H_

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "lithe/host/registry.h"
#include "lithe/study/run.h"
#include "run_plan.h"

namespace lithe::study::detail {

// The encoder cache's counters of one encoder.
struct CacheCount {
  std::string encoder;
  uint64_t runs = 0, hits = 0, misses = 0;
  uint64_t max_bytes = 0;  // the largest cache one run held
};

// The encoder cache's counters of a study (results.json's metrics.encoder_cache): summed over the
// policy runs, and per similarity encoder (by label).
struct CacheTotals {
  std::optional<CacheCount> policy;
  std::map<std::string, CacheCount> phases;  // the policy runs' counters per phase
  std::map<std::string, CacheCount> similarity;
  // A run's "encoder_cache" (its hits, misses and bytes; not an object: the encoder has no
  // cache), counted in the study's total and in its phase's.
  void add_run(const std::string& encoder, Phase phase, const nlohmann::json& counters);
  nlohmann::json json() const;
};

// Everything the study-level files are made of, once the runs are done.
struct StudyResults {
  std::map<std::string, std::vector<RunStats>> scratch_stats;  // per activity, finished runs
  StudyData data;
  CacheTotals cache;
  std::vector<LeftOut> left_out;  // by the spec's rules, then the screening: excluded.csv
};

// Writes summary.csv/json (scratch studies), the inputs and the outputs (report.h) into `out`;
// `resolved` is the resolved spec's text. A failure is recorded in outcome.failures
// ("summary: ..."), never thrown.
void write_study_files(const std::filesystem::path& out, const Spec& spec,
                       const host::Registry& reg, const std::string& resolved,
                       const StudyPlan& plan, const StudyResults& results, std::ostream* progress,
                       StudyOutcome& outcome);

// Removes what claims the study's runs are analysed (results.json, report, curves.csv, ...):
// an interrupted study, or a spec that grew, must not leave an analysis of other runs.
void remove_study_claims(const std::filesystem::path& out);

}  // namespace lithe::study::detail

#endif  // LITHE_STUDY_SRC_STUDY_FILES_H_
