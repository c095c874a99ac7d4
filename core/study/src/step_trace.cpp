#include "step_trace.h"

#include <algorithm>
#include <tuple>

#include "csv_number.h"

namespace lithe::study::detail {

namespace {

constexpr const char* kStepsHeader =
    "env,episode,step,primitive,object,executable,succeeded,reward,subgoals_satisfied,"
    "subgoals_total,terminated,truncated,changes\n";

bool fact_less(const Fact& x, const Fact& y) {
  return std::tuple(x.predicate, x.a, x.b) < std::tuple(y.predicate, y.a, y.b);
}

}  // namespace

StepTrace::StepTrace(const std::filesystem::path& path) : out_(path) { out_.append(kStepsHeader); }

void StepTrace::add(const std::string& row, bool episode_ended) {
  std::lock_guard<std::mutex> lock(mutex_);
  pending_ += row;
  if (episode_ended || pending_.size() > (1u << 20)) {
    out_.append(pending_);
    pending_.clear();
  }
}

void StepTrace::close() {
  std::lock_guard<std::mutex> lock(mutex_);
  out_.append(pending_);
  pending_.clear();
  out_.close();
}

TracingSimulator::TracingSimulator(std::unique_ptr<Simulator> inner,
                                   std::shared_ptr<StepTrace> trace, int env)
    : inner_(std::move(inner)), trace_(std::move(trace)), env_(env) {}

const StepResult& TracingSimulator::reset(uint64_t seed, const Params& options,
                                          uint32_t obs_parts) {
  const StepResult& r = inner_->reset(seed, options, obs_parts | kObsFacts);
  ++episode_;
  facts_ = r.observation.facts;
  std::sort(facts_.begin(), facts_.end(), fact_less);
  return r;
}

// The facts `now` holds that the last state did not ("+ontop(rag_1 microwave_1)") and the other
// way round ("-dusty(microwave_1)"), joined by ';'; then `now` becomes the last state.
std::string TracingSimulator::changes(const std::vector<Fact>& now) const {
  const auto& names = inner_->spaces().object_names;
  auto text = [&](char sign, const Fact& f) {
    std::string s =
        sign + std::string(predicate_name(f.predicate)) + "(" + names.at(static_cast<size_t>(f.a));
    if (f.b >= 0) s += " " + names.at(static_cast<size_t>(f.b));
    return s + ")";
  };
  std::vector<Fact> made, lost;
  std::set_difference(now.begin(), now.end(), facts_.begin(), facts_.end(),
                      std::back_inserter(made), fact_less);
  std::set_difference(facts_.begin(), facts_.end(), now.begin(), now.end(),
                      std::back_inserter(lost), fact_less);
  std::string out;
  for (const Fact& f : made) out += (out.empty() ? "" : ";") + text('+', f);
  for (const Fact& f : lost) out += (out.empty() ? "" : ";") + text('-', f);
  return out;
}

const StepResult& TracingSimulator::step(Action action, uint32_t obs_parts) {
  const StepResult& r = inner_->step(action, obs_parts | kObsFacts);
  std::vector<Fact> now = r.observation.facts;
  std::sort(now.begin(), now.end(), fact_less);
  const Spaces& s = inner_->spaces();
  const Info& i = r.info;
  std::string row = std::to_string(env_) + "," + std::to_string(episode_) + "," +
                    std::to_string(i.episode_step) + "," +
                    s.primitive_names.at(static_cast<size_t>(action.primitive)) + "," +
                    s.object_names.at(static_cast<size_t>(action.object)) + "," +
                    (i.action_executable ? "1" : "0") + "," + (i.action_succeeded ? "1" : "0") +
                    "," + csv_number(r.reward) + "," + std::to_string(i.subgoals_satisfied) + "," +
                    std::to_string(i.subgoals_total) + "," + (r.terminated ? "1" : "0") + "," +
                    (r.truncated ? "1" : "0") + "," + changes(now) + "\n";
  facts_ = std::move(now);
  trace_->add(row, r.terminated || r.truncated);
  return r;
}

}  // namespace lithe::study::detail
