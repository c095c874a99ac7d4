// `lithe run --trace`: every step a learner takes, written beside its run's episodes.csv.
#ifndef LITHE_STUDY_SRC_STEP_TRACE_H_
#define LITHE_STUDY_SRC_STEP_TRACE_H_

#include <filesystem>
#include <memory>
#include <mutex>
#include <string>

#include "lithe/host/files.h"
#include "lithe/sdk/simulator.h"

namespace lithe::study::detail {

// One run's steps.csv (docs/specs.md, "Traces"), shared by the simulators of the run's
// environments. Rows are buffered and written when an episode ends, and at close.
class StepTrace {
 public:
  explicit StepTrace(const std::filesystem::path& path);
  void add(const std::string& row, bool episode_ended);
  void close();

 private:
  std::mutex mutex_;
  host::AppendFile out_;
  std::string pending_;
};

// A simulator that passes every call to `inner` and records each step in `trace`: the action by
// name, whether it was executable and succeeded, the reward, the subgoals, and the facts it made
// true (+) and false (-). It asks `inner` for the facts too; what the learner asked for is
// still there, so the learner's numbers do not change (study_cli_test compares them).
class TracingSimulator : public Simulator {
 public:
  TracingSimulator(std::unique_ptr<Simulator> inner, std::shared_ptr<StepTrace> trace, int env);
  const Spaces& spaces() const override { return inner_->spaces(); }
  const StepResult& reset(uint64_t seed, const Params& options, uint32_t obs_parts) override;
  const StepResult& step(Action action, uint32_t obs_parts) override;

 private:
  std::string changes(const std::vector<Fact>& now) const;

  std::unique_ptr<Simulator> inner_;
  std::shared_ptr<StepTrace> trace_;
  int env_;
  int64_t episode_ = -1;
  std::vector<Fact> facts_;  // the facts before the step, sorted
};

}  // namespace lithe::study::detail

#endif  // LITHE_STUDY_SRC_STEP_TRACE_H_
