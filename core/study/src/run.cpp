#include "lithe/study/run.h"

#include <chrono>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>

#include "folder_spec.h"
#include "lithe/host/files.h"
#include "lithe/host/sentence_encoder.h"
#include "lithe/host/spec_error.h"
#include "lithe/sdk/encoder_cache.h"
#include "lithe/study/executor.h"
#include "lithe/study/similarity.h"
#include "lithe/world/solve.h"
#include "recorder.h"
#include "references.h"
#include "run_files.h"
#include "run_plan.h"
#include "run_studies.h"
#include "step_trace.h"
#include "study_files.h"

namespace lithe::study {

namespace fs = std::filesystem;
using namespace detail;

namespace {

// Makes simulators of one activity for a learner; with a trace, each records its steps there.
class RegistryEnvSource : public EnvSource {
 public:
  RegistryEnvSource(const host::Registry& reg, const PluginChoice& sim, const ActivityData& act,
                    std::shared_ptr<detail::StepTrace> trace)
      : reg_(reg), sim_(sim), activity_(act), trace_(std::move(trace)) {}
  std::unique_ptr<Simulator> make() override {
    auto sim = reg_.make_simulator(sim_.name, sim_.params, activity_);
    if (!trace_) return sim;
    return std::make_unique<detail::TracingSimulator>(std::move(sim), trace_, made_++);
  }

 private:
  const host::Registry& reg_;
  const PluginChoice& sim_;
  const ActivityData& activity_;
  std::shared_ptr<detail::StepTrace> trace_;
  int made_ = 0;
};

// Progress lines from runs that may execute at once on several threads: one line at a time.
void say(std::ostream* os, const std::string& line) {
  if (!os) return;
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  *os << line << std::flush;
}

// A run's cache counters (its own view: the same on any thread and rank count), and what the
// encoder cache shared by the process's runs held and saved when it ended (those depend on what
// ran before and beside it, so they stay in result.json, out of results.json).
nlohmann::json cache_json(const CachedEncoder& cache) {
  const CachedEncoder::Stats c = cache.stats();
  nlohmann::json j{
      {"hits", c.hits}, {"misses", c.misses}, {"hit_rate", c.hit_rate()}, {"bytes", c.bytes}};
  if (const EncodingStore* store = cache.store()) {
    const EncodingStore::Stats s = store->stats();
    j["shared"] = {{"hits", s.hits},
                   {"encoded", s.misses},
                   {"texts", s.size},
                   {"bytes", s.bytes},
                   {"folder_hits", s.folder_hits},
                   {"folder_writes", s.folder_writes},
                   {"folder_errors", s.folder_errors}};
  }
  return j;
}

// Removes everything in `dir` (not `dir` itself).
void clear_folder(const fs::path& dir) {
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(dir)) entries.push_back(e.path());
  for (const auto& e : entries) fs::remove_all(e);
}

// A reference run's planner (docs/analysis.md, "References"): the solution from the start of
// episode `seed` on the world model with the study simulator's shared parameters, executed in the
// study's simulator; "none" with the reason for a simulator without the household world, and an
// error recorded as the planner's, so the random policy's figures stay.
nlohmann::json reference_plan(const Spec& spec, const host::Registry& reg,
                              const ActivityData& activity, int64_t seed) {
  const PluginChoice& sim = spec.simulator;
  const auto& lib = reg.get(Kind::Simulator, sim.name);
  if (!world::declares_world(lib.params()))
    return {{"result", "none"},
            {"plan_found", false},
            {"goal_reached", false},
            {"reason", "simulator '" + sim.name +
                           "' is no household simulator (it does not declare the world's "
                           "parameters): no world model to plan in"}};
  world::PlanOptions options;
  options.max_expansions = kReferencePlanStates;
  options.full_reward = true;  // the return the reward gives at most
  try {
    const Params params = Params::checked(lib.params(), sim.params, lib.label());
    const world::Solution s = world::solve(
        activity, world::household_config(params),
        [&] { return reg.make_simulator(sim.name, sim.params, activity); },
        static_cast<uint64_t>(seed), options);
    return world::solution_json(s);
  } catch (const std::exception& e) {
    return {
        {"result", "error"}, {"plan_found", false}, {"goal_reached", false}, {"reason", e.what()}};
  }
}

// What a run's job returns to the collector: its statistics, cache counters and, for a
// reference run, the planner's record.
std::string job_summary(const nlohmann::json& result, bool reused, bool redone) {
  nlohmann::json j{{"reused", reused},
                   {"redone", redone},
                   {"stats", result.at("stats")},
                   {"encoder_cache", result.value("encoder_cache", nlohmann::json())}};
  if (result.contains("planner")) j["planner"] = result["planner"];
  return j.dump();
}

// The job of a run: reuse a verified complete one, else train, and write result.json last.
// Throws on failure, after recording why in error.txt.
std::string do_run(const RunPlan& p, const Spec& spec, const host::Registry& reg,
                   const activity::Taxonomy* taxonomy, const RunOptions& opt) {
  const fs::path& dir = p.dir;
  const bool transfer = p.init_options != nullptr;
  bool redone = false;
  if (fs::exists(dir / "result.json")) {
    Verified v = verify_run(dir, p.id, transfer, [&p] { return inputs_of(p); });
    if (v.stats) return job_summary(v.result, true, false);
    redone = true;
    // A changed input is what growing a study means; a damaged file is worth a warning.
    if (!v.inputs_changed) say(opt.warnings, "warning: " + v.redo_reason + "; run redone\n");
  }
  // Redone from scratch: nothing of an earlier attempt stays (result.json first: not complete
  // while it is redone; an old policy or episodes.csv would look like this attempt's).
  fs::create_directories(dir);
  fs::remove(dir / "result.json");
  clear_folder(dir);
  try {
    if (transfer && p.source_policy.empty()) throw Error(p.no_source);
    const ActivityData activity = load_activity(reg, *p.activity, taxonomy);
    auto encoder = reg.make_encoder(spec.encoder.name, spec.encoder.params);
    const auto* cache = host::encoder_cache(*encoder);
    auto trace = opt.trace ? std::make_shared<detail::StepTrace>(dir / "steps.csv") : nullptr;
    RegistryEnvSource envs(reg, spec.simulator, activity, trace);
    auto learner = reg.make_learner(
        p.study == Phase::reference ? kReferenceLearner : spec.learner.name, p.learner);
    if (transfer) learner->init_from(p.source_policy, *p.init_options);
    Recorder recorder(dir / "episodes.csv", p.label, p.budget.max_episodes, opt.progress != nullptr,
                      cache);
    const auto start = std::chrono::steady_clock::now();
    learner->train(envs, *encoder, p.budget, recorder);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    recorder.close();
    if (trace) trace->close();
    // Stopped by a signal: what is on disk is partial, so it never gets a result.json.
    if (recorder.stopped())
      throw Error(std::string(kInterrupted) + ": stopped after " +
                  std::to_string(recorder.episodes()) + " episodes");
    learner->save((dir / "policy").string());
    host::sync_tree(dir / "policy");
    const std::string policy_checksum = host::checksum(dir / "policy");
    // keep_policies: the policy's checksum stays in result.json, its bytes go (before
    // result.json: a run is complete only in its final form).
    if (!p.keep_policy) fs::remove_all(dir / "policy");
    recorder.print(true);
    RunStats st = stats_of(dir / "episodes.csv");
    nlohmann::json result{{"inputs_digest", p.id.inputs_digest},
                          {"inputs", inputs_of(p)},
                          {"job", p.id.job},
                          {"study", name(p.study)},
                          {"source", p.source},
                          {"target", p.target},
                          {"variant", p.variant},
                          {"activity", p.id.activity},
                          {"activity_version", activity.version},
                          {"run", p.index},
                          {"seed", p.id.seed},
                          {"episodes_checksum", host::checksum(dir / "episodes.csv")},
                          {"policy_checksum", policy_checksum},
                          {"policy_kept", p.keep_policy},
                          {"stats", stats_json(st)},
                          {"encoder_cache", cache ? cache_json(*cache) : nlohmann::json()},
                          {"episode_metrics", recorder.metric_sums()},
                          {"wall_seconds", seconds}};
    if (transfer) result["source_policy_checksum"] = p.id.source_checksum;
    if (p.study == Phase::reference)
      result["planner"] = reference_plan(spec, reg, activity, p.id.seed);
    host::write_file_atomic(dir / "result.json", result.dump(2) + "\n");
    return job_summary(result, false, redone);
  } catch (const std::exception& e) {
    if (stop_requested()) throw;  // interrupted, not failed: no error.txt
    std::string why = e.what();
    // No policy in a failed run's folder (a save that failed midway); its episodes.csv holds
    // only this attempt's episodes before the failure, beside error.txt.
    std::error_code ignored;
    fs::remove_all(dir / "policy", ignored);
    try {
      host::write_file_atomic(dir / "error.txt", why + "\n");
    } catch (const std::exception& also) {
      why += " (and " + std::string(also.what()) + ")";
    }
    progress_note("  " + p.label + ": FAILED: " + why);
    throw Error(why);
  }
}

// Runs the plans of a phase of every study as one batch of jobs (one thread pool, the MPI
// ranks) and gathers what they produced into each study: curves, statistics, cache counters,
// failures and the counts of its outcome.
class Collector {
 public:
  Collector(const host::Registry& reg, const RunOptions& opt, std::string name)
      : reg_(reg), opt_(opt), name_(std::move(name)) {}

  void run(const std::vector<StudyState*>& studies, Phase phase) {
    std::vector<Job> jobs;
    std::vector<std::pair<StudyState*, const RunPlan*>> owners;
    for (StudyState* st : studies)
      for (const auto* runs : phase == Phase::scratch
                                  ? std::vector{&st->plan.scratch, &st->plan.references}
                                  : std::vector{&st->plan.transfer})
        for (const RunPlan& p : *runs) {
          const RunPlan* plan = &p;
          const Spec* spec = st->spec;
          const activity::Taxonomy* taxonomy = st->taxonomy ? &*st->taxonomy : nullptr;
          jobs.push_back({st->job_prefix + p.id.job, [plan, spec, taxonomy, this] {
                            return do_run(*plan, *spec, reg_, taxonomy, opt_);
                          }});
          owners.emplace_back(st, plan);
        }
    if (jobs.empty()) return;
    ExecOptions eo;
    eo.threads = studies.front()->spec->threads;
    eo.label = name_ + " (" + name(phase) + ")";
    eo.progress = opt_.progress;
    const std::vector<JobOutcome> outs = execute_jobs(jobs, eo);
    for (size_t i = 0; i < owners.size(); ++i)
      collect(*owners[i].first, *owners[i].second, outs.at(i),
              phase == Phase::scratch ? owners[i].first->scratch_curves
                                      : owners[i].first->transfer_curves);
  }

 private:
  static void collect(StudyState& st, const RunPlan& p, const JobOutcome& o,
                      std::vector<Curve>& curves) {
    StudyOutcome& outcome = st.outcome;
    if (!o.ok && is_interrupted(o)) {
      outcome.interrupted = true;
      if (p.study != Phase::reference)
        ++outcome.runs_interrupted;  // the learner's runs only, as runs_total
      return;
    }
    if (!o.ok) {
      st.results.data.failures.push_back(
          {p.study, p.source, p.target, p.variant, p.index, o.error});
      outcome.failures.push_back(st.job_prefix + p.label + ": " + o.error);
      return;
    }
    const auto j = nlohmann::json::parse(o.summary);
    if (p.study == Phase::reference) {
      ++(j.value("reused", false) ? outcome.references_resumed : outcome.references_done);
      st.references.push_back(reference_of(p, j));
      return;
    }
    ++(j.value("reused", false) ? outcome.runs_resumed : outcome.runs_done);
    if (j.value("redone", false)) ++outcome.runs_redone;
    // The table lithe run prints, from the job summaries rather than every episodes.csv again.
    if (p.study == Phase::scratch)
      st.results.scratch_stats[p.target].push_back(stats_from_json(j.at("stats")));
    curves.push_back(
        read_curve(p.dir, Curve{p.study, p.source, p.target, p.variant, p.index, {}, {}}));
    st.results.cache.add_run(st.spec->encoder.name, p.study, j.at("encoder_cache"));
  }

  // A reference run's figures: the random policy's episodes and the planner's record.
  static Reference reference_of(const RunPlan& p, const nlohmann::json& summary) {
    const Curve c = read_curve(p.dir, Curve{Phase::scratch, "", p.target, p.variant, 0, {}, {}});
    return Reference{p.target, p.id.seed, c.reward, c.success,
                     planner_outcome(summary.value("planner", nlohmann::json::object()))};
  }

  const host::Registry& reg_;
  const RunOptions& opt_;
  std::string name_;
};

// Similarity of the activities' descriptions, per encoder: cheap, computed here each time. An
// encoder that fails is a failure of the study, recorded, not thrown.
void add_similarity(const Spec& spec, const host::Registry& reg, const activity::Taxonomy* taxonomy,
                    StudyResults& results, StudyOutcome& outcome) {
  if (spec.encoders.empty()) return;
  std::vector<std::string> names, texts;
  for (const auto& a : spec.activities) {
    names.push_back(a.label);
    texts.push_back(load_activity(reg, a, taxonomy).description_text);
  }
  for (const auto& e : spec.encoders) {
    try {
      auto enc = reg.make_encoder(e.plugin.name, e.plugin.params);
      SimilarityMatrix m{e.label, names, cosine_similarity(*enc, texts)};
      if (const auto* cache = host::encoder_cache(*enc)) {
        const CachedEncoder::Stats s = cache->stats();
        results.cache.similarity[e.label] = CacheCount{e.plugin.name, 1, s.hits, s.misses};
      }
      results.data.similarity.push_back(std::move(m));
    } catch (const std::exception& ex) {
      results.data.failures.push_back({Phase::similarity, "", "", e.label, 0, ex.what()});
      outcome.failures.push_back("similarity under " + e.label + ": " + ex.what());
    }
  }
}

}  // namespace

namespace detail {

std::string resolved_spec_text(const Spec& spec, const host::Registry& reg) {
  YAML::Emitter e;
  e << resolved_spec(spec, reg);
  return std::string(e.c_str()) + "\n";
}

void check_same_spec(const Spec& spec, const fs::path& out, const fs::path& spec_file,
                     const std::string& resolved) {
  if (!fs::exists(spec_file)) return;
  const std::string before = host::read_text(spec_file);
  if (before != resolved)
    throw host::SpecError(
        host::SourceLocation{spec.file, 0, 0}, "",
        "the output folder " + out.string() + " holds results of a different spec (" +
            first_difference(before, resolved, "the folder's spec.yaml", "this spec") +
            "); choose another --out or delete the folder");
}

// A study grows in its folder under any spec of its name (its runs say what they were made
// from); a folder of another study is refused before any of its runs is touched.
void check_same_study(const Spec& spec, const fs::path& out, const fs::path& spec_file) {
  if (!fs::exists(spec_file)) return;
  const FolderSpec before = read_folder_spec(out);
  if (before.root["sweep"])
    throw host::SpecError(host::SourceLocation{spec.file, 0, 0}, "",
                          "the output folder " + out.string() + " holds the results of a sweep '" +
                              before.name + "'; choose another --out or delete the folder");
  if (before.name != spec.name)
    throw host::SpecError(host::SourceLocation{spec.file, 0, 0}, "name",
                          "the output folder " + out.string() + " holds results of study '" +
                              before.name + "', not '" + spec.name +
                              "'; choose another --out or delete the folder");
}

void prepare_study(StudyState& st, const host::Registry& reg, bool lock) {
  const Spec& spec = *st.spec;
  st.resolved = resolved_spec_text(spec, reg);
  const fs::path spec_file = st.out / "spec.yaml";
  // With MPI every rank builds the same jobs; rank 0 alone locks, checks and writes the
  // study-level files, the others only run jobs into their run folders.
  const bool writer = writes_results();
  if (writer) {
    fs::create_directories(st.out);
    // One process per results folder: two would compute the same runs into the same files.
    if (lock) st.lock.emplace(st.out);
    check_same_study(spec, st.out, spec_file);
  }
  st.plan = plan_study(spec, reg, st.out, st.resolved);
  check_earlier_runs(st.plan, false);
  // A grown spec: the study-level files of the old one go before its spec.yaml is replaced, so
  // a results.json never sits beside another spec than its own.
  if (writer && (!fs::exists(spec_file) || host::read_text(spec_file) != st.resolved)) {
    remove_study_claims(st.out);
    host::write_file_atomic(spec_file, st.resolved);
  }
  st.results.left_out = spec.left_out;
  if (!spec.taxonomy.empty()) st.taxonomy = activity::Taxonomy::load(spec.taxonomy);
  st.outcome.runs_total = st.plan.scratch.size() + st.plan.transfer.size();
  st.outcome.references_total = st.plan.references.size();
}

namespace {

// Targets by learned_below: the transfer runs planned from the finished scratch phase (every
// rank has its curves), the same plan on every rank and every resume. An interrupted scratch
// phase plans none: targets are never chosen on part of the screening.
void plan_screened_transfer(StudyState& st, const host::Registry& reg) {
  if (!st.spec->transfer.learned_below || st.outcome.interrupted) return;
  const std::vector<std::string> targets =
      select_targets(*st.spec, st.scratch_curves, st.results.left_out);
  st.plan.transfer = plan_transfer(*st.spec, targets, reg, st.out, st.plan);
  EarlierRuns found;
  check_earlier_runs(st.plan.transfer, false, found);
  st.outcome.runs_total += st.plan.transfer.size();
}

}  // namespace

void run_studies(const std::vector<StudyState*>& studies, const host::Registry& reg,
                 const RunOptions& opt, const std::string& name) {
  Collector collector(reg, opt, name);
  collector.run(studies, Phase::scratch);
  for (StudyState* st : studies) {
    plan_screened_transfer(*st, reg);
    if (!st->plan.transfer.empty())
      choose_source_policies(*st->spec, st->out, st->scratch_curves, st->plan.transfer);
  }
  collector.run(studies, Phase::transfer);
}

void finish_study(StudyState& st, const host::Registry& reg, const RunOptions& opt) {
  // Baselines first (the plan's order), then the scratch study, then the transfer learners.
  std::vector<Curve>& curves = st.results.data.curves;
  for (auto& c : st.transfer_curves)
    if (c.source.empty()) curves.push_back(std::move(c));
  for (auto& c : st.scratch_curves) curves.push_back(std::move(c));
  for (auto& c : st.transfer_curves)
    if (!c.source.empty()) curves.push_back(std::move(c));
  st.results.data.references = std::move(st.references);
  add_similarity(*st.spec, reg, st.taxonomy ? &*st.taxonomy : nullptr, st.results, st.outcome);
  write_study_files(st.out, *st.spec, reg, st.resolved, st.plan, st.results, opt.progress,
                    st.outcome);
}

}  // namespace detail

StudyOutcome run_study(const Spec& spec, const host::Registry& reg, const RunOptions& opt) {
  StudyState st;
  st.spec = &spec;
  st.out = opt.out;
  prepare_study(st, reg, true);
  run_studies({&st}, reg, opt, spec.name);
  if (writes_results()) finish_study(st, reg, opt);
  return st.outcome;
}

}  // namespace lithe::study
