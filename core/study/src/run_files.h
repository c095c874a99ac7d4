// A run's own files (run.h's layout): the figures of its episodes.csv, its result.json's
// statistics, and the verification of a complete run found on resume.
#ifndef LITHE_STUDY_SRC_RUN_FILES_H_
#define LITHE_STUDY_SRC_RUN_FILES_H_

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "lithe/host/files.h"
#include "lithe/study/analysis.h"

namespace lithe::study::detail {

constexpr const char* kEpisodesHeader =
    "episode,total_steps,reward,length,success,truncated,invalid_actions,subgoals_satisfied,"
    "subgoals_total";

struct RunStats {
  uint64_t episodes = 0, steps = 0;
  double mean_reward = 0, final_reward = 0, success_rate = 0, invalid_rate = 0, mean_length = 0;
};

// The run's figures, from the episode file as it is on disk (memory does not grow with the
// number of episodes).
RunStats stats_of(const std::filesystem::path& csv);
nlohmann::json stats_json(const RunStats& s);
RunStats stats_from_json(const nlohmann::json& j);

// What a complete run says it is; resume checks a result.json against it. The job, activity and
// run index say which run of the plan a folder holds; the inputs digest what it was made from
// (run_inputs.h): the same job with other inputs is redone, another job is refused.
struct RunIdentity {
  std::string inputs_digest;  // of the run's inputs (run_inputs.h)
  // Of the resolved spec: what result.json recorded before lithe recorded inputs (0.x folders
  // still resume under their own spec).
  std::shared_ptr<const host::TextChecksum> spec_digest;
  std::string job, activity;
  uint64_t run = 0;
  int64_t seed = 0;
  std::string source_checksum;  // transfer runs: the source policy they started from
};

// A result.json found on resume: the run's figures when it verifies, else why it is redone
// (`inputs_changed`: its inputs are not this spec's; else a file did not verify).
// A result.json that is not this run's (another job, activity or run index) or is not JSON is
// an error: something else wrote into the folder, and guessing would mix results silently.
struct Verified {
  std::optional<RunStats> stats;
  nlohmann::json result;
  std::string redo_reason;
  bool inputs_changed = false;
};

// Reads <dir>/result.json and checks that it is this run's and was made from these inputs,
// without reading the run's other files (throws SpecError when it is not this run's). `inputs`
// (computed only when needed) names the first differing input. No stats in the result.
Verified check_identity(const std::filesystem::path& dir, const RunIdentity& want,
                        const std::function<nlohmann::json()>& inputs);

// check_identity, then the checksums of episodes.csv and of the policy (when result.json says
// it was kept, docs/specs.md "keep_policies"). `check_source`: also require the source policy
// recorded to be want.source_checksum (known only once the scratch runs are done); a different
// one means the run is redone.
Verified verify_run(const std::filesystem::path& dir, const RunIdentity& want, bool check_source,
                    const std::function<nlohmann::json()>& inputs);

// A complete run's learning curve: `c` (study, source, target, variant, run) with its rewards and
// steps read back from <dir>/episodes.csv.
Curve read_curve(const std::filesystem::path& dir, Curve c);

}  // namespace lithe::study::detail

#endif  // LITHE_STUDY_SRC_RUN_FILES_H_
