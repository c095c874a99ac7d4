#include "run_plan.h"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "lithe/host/files.h"

namespace lithe::study::detail {

namespace fs = std::filesystem;

namespace {

Params learner_params(const Spec& spec, const host::Registry& reg, uint64_t run) {
  Params p = spec.learner.params;
  const auto& lib = reg.get(Kind::Learner, spec.learner.name);
  for (const auto& s : lib.params()) {
    if (s.name != "seed" || s.type != ParamType::Int) continue;
    // Run k uses seed + k: of the learner block if given there, else of the spec.
    const int64_t base = p.has("seed") ? p.get_int("seed") : static_cast<int64_t>(spec.seed);
    p.set("seed", base + static_cast<int64_t>(run));  // load_spec checked that it fits
  }
  return p;
}

// The seed run k gets (docs/specs.md): the learner's `seed` + k, else the spec's seed + k.
int64_t run_seed(const Spec& spec, const Params& learner, uint64_t run) {
  return learner.has("seed") ? learner.get_int("seed")
                             : static_cast<int64_t>(spec.seed) + static_cast<int64_t>(run);
}

// The run's identity, from its own inputs (the source policy is checked once it is chosen).
void set_identity(RunPlan& p, const std::shared_ptr<const host::TextChecksum>& digest,
                  std::string job, const std::string& activity, uint64_t k, int64_t seed) {
  p.id = RunIdentity{"", digest, std::move(job), activity, k, seed, ""};
  p.id.inputs_digest = inputs_digest(inputs_of(p));  // the seed among them
}

using SpecDigest = std::shared_ptr<const host::TextChecksum>;

std::vector<RunPlan> plan_scratch(const Spec& spec, const host::Registry& reg, const fs::path& out,
                                  const InputBlocks& blocks, const SpecDigest& digest) {
  std::vector<RunPlan> scratch;
  for (const ActivityChoice* choice : spec.scratch_activities())
    for (uint64_t k = 0; k < spec.train.runs; ++k) {
      RunPlan p;
      p.study = Phase::scratch;
      p.target = choice->label;
      p.variant = kScratchVariant;
      p.index = k;
      p.dir = out / "runs" / choice->label / ("run_" + std::to_string(k));
      p.activity = choice;
      p.learner = learner_params(spec, reg, k);
      p.budget = Budget{spec.train.steps, spec.train.episodes};
      p.blocks = &blocks;
      set_identity(p, digest, "scratch/" + choice->label + "/run_" + std::to_string(k),
                   choice->label, k, run_seed(spec, p.learner, k));
      p.label = "scratch " + choice->label + " run " + std::to_string(k);
      scratch.push_back(std::move(p));
    }
  return scratch;
}

// Per scratch activity, the random learner over the scratch budget with the study's seed, in
// the paper's unmasked action space; the planner follows it in the same job (run.cpp).
std::vector<RunPlan> plan_references(const Spec& spec, const fs::path& out,
                                     const InputBlocks& blocks, const SpecDigest& digest) {
  std::vector<RunPlan> references;
  if (!blocks.random) return references;
  for (const ActivityChoice* choice : spec.scratch_activities()) {
    RunPlan p;
    p.study = Phase::reference;
    p.target = choice->label;
    p.variant = kReferenceLearner;
    p.dir = out / "reference" / choice->label;
    p.activity = choice;
    p.learner.set("seed", static_cast<int64_t>(spec.seed));
    p.learner.set("use_mask", false);
    p.budget = Budget{spec.train.steps, spec.train.episodes};
    p.keep_policy = false;
    p.blocks = &blocks;
    set_identity(p, digest, "reference/" + choice->label, choice->label, 0,
                 static_cast<int64_t>(spec.seed));
    p.label = "reference " + choice->label;
    references.push_back(std::move(p));
  }
  return references;
}

// A transfer study's run on `target` with seed index k, before its kind is set.
RunPlan seed_plan(const Spec& spec, const host::Registry& reg, const InputBlocks& blocks,
                  const std::string& target, uint64_t k) {
  RunPlan p;
  p.study = Phase::transfer;
  p.target = target;
  p.index = k;
  p.activity = &spec.activity(target);
  p.learner = learner_params(spec, reg, k);
  p.budget = Budget{0, spec.transfer.episodes};
  p.keep_policy = spec.keep_policies == KeepPolicies::all;  // only scratch runs are sources
  p.blocks = &blocks;
  p.id.activity = target;
  p.id.run = k;
  p.id.seed = run_seed(spec, p.learner, k);
  return p;
}

}  // namespace

std::vector<RunPlan> plan_transfer(const Spec& spec, const std::vector<std::string>& targets,
                                   const host::Registry& reg, const fs::path& out,
                                   const StudyPlan& plan) {
  std::vector<RunPlan> transfer;
  const InputBlocks& blocks = *plan.blocks;
  const SpecDigest& digest = plan.spec_digest;
  TransferSpec t = spec.transfer;
  t.targets = targets;
  const auto pairs = t.pairs();
  std::set<std::string> paired;  // the targets of some pair
  for (const auto& pr : pairs) paired.insert(pr.second);
  // Baselines first, targets in spec order: the analysis orders activities by first sight.
  for (const auto& target : t.targets) {
    if (!paired.count(target)) continue;
    for (uint64_t k = 0; k < t.seeds; ++k) {
      RunPlan p = seed_plan(spec, reg, blocks, target, k);
      p.variant = kScratchVariant;
      p.dir = out / "baseline" / target / ("seed_" + std::to_string(k));
      set_identity(p, digest, "baseline/" + target + "/seed_" + std::to_string(k), target, k,
                   p.id.seed);
      p.label = "baseline " + target + " seed " + std::to_string(k);
      transfer.push_back(std::move(p));
    }
  }
  for (const auto& v : spec.transfer.variants)
    for (const auto& pr : pairs)
      for (uint64_t k = 0; k < t.seeds; ++k) {
        RunPlan p = seed_plan(spec, reg, blocks, pr.second, k);
        p.source = pr.first;
        p.variant = v.name;
        p.init_options = &v.options;
        p.dir = out / "transfer" / v.name / pr.first / pr.second / ("seed_" + std::to_string(k));
        set_identity(
            p, digest,
            "transfer/" + v.name + "/" + pr.first + "/" + pr.second + "/seed_" + std::to_string(k),
            pr.second, k, p.id.seed);
        p.label = "transfer " + pr.first + " -> " + pr.second + " (" + v.name + ") seed " +
                  std::to_string(k);
        transfer.push_back(std::move(p));
      }
  return transfer;
}

nlohmann::json inputs_of(const RunPlan& p) {
  return run_inputs(*p.blocks,
                    RunInputsOf{p.activity->label, p.learner, p.id.seed, p.budget.max_episodes,
                                p.budget.max_steps, p.init_options, p.study == Phase::reference});
}

StudyPlan plan_study(const Spec& spec, const host::Registry& reg, const fs::path& out,
                     const std::string& resolved) {
  StudyPlan plan;
  plan.blocks = std::make_shared<const InputBlocks>(input_blocks(spec, reg));
  plan.spec_digest = std::make_shared<const host::TextChecksum>(resolved);
  if (spec.runs_scratch()) {
    plan.scratch = plan_scratch(spec, reg, out, *plan.blocks, plan.spec_digest);
    plan.references = plan_references(spec, out, *plan.blocks, plan.spec_digest);
  }
  // With targets by learned_below the transfer runs are planned after the scratch phase.
  if (spec.runs_transfer() && !spec.transfer.learned_below)
    plan.transfer = plan_transfer(spec, spec.transfer.targets, reg, out, plan);
  return plan;
}

std::vector<std::string> select_targets(const Spec& spec, const std::vector<Curve>& scratch_curves,
                                        std::vector<LeftOut>& left_out) {
  const double fraction = AnalysisOptions().final_fraction;
  const double below = spec.transfer.learned_below.value_or(0);
  std::vector<std::string> kept;
  for (const auto& target : spec.transfer.targets) {
    double sum = 0;
    size_t runs = 0;
    for (const Curve& c : scratch_curves)
      if (c.target == target && !c.reward.empty()) {
        sum += final_reward(c.reward, fraction);
        ++runs;
      }
    const double mean = runs ? sum / static_cast<double>(runs) : 0;
    if (runs && mean < below) {
      kept.push_back(target);
      continue;
    }
    std::ostringstream why;
    why << "transfer.targets.learned_below " << below << ": ";
    if (runs)
      why << "scratch already learns it (final reward " << mean << ", mean of " << runs << " runs)";
    else
      why << "no scratch run of it finished";
    left_out.push_back({target, "transfer.targets", why.str()});
  }
  return kept;
}

void check_earlier_runs(const std::vector<RunPlan>& runs, bool verify_files, EarlierRuns& found) {
  for (const RunPlan& p : runs) {
    if (!fs::exists(p.dir / "result.json")) {
      found.fresh.push_back(&p);
      continue;
    }
    const auto inputs = [&p] { return inputs_of(p); };
    const Verified v =
        verify_files ? verify_run(p.dir, p.id, false, inputs) : check_identity(p.dir, p.id, inputs);
    if (v.redo_reason.empty()) {
      found.reused.push_back(&p);
    } else {
      found.redone.push_back(&p);
      found.redo_reasons.push_back(v.redo_reason);
    }
  }
}

EarlierRuns check_earlier_runs(const StudyPlan& plan, bool verify_files) {
  EarlierRuns found;
  check_earlier_runs(plan.scratch, verify_files, found);
  check_earlier_runs(plan.references, verify_files, found);
  check_earlier_runs(plan.transfer, verify_files, found);
  return found;
}

void choose_source_policies(const Spec& spec, const fs::path& out,
                            const std::vector<Curve>& scratch_curves,
                            std::vector<RunPlan>& transfer) {
  const double fraction = AnalysisOptions().final_fraction;
  std::map<std::string, std::pair<fs::path, std::string>> policy;  // source -> (file, checksum)
  for (const auto& source : spec.transfer.sources) {
    std::vector<double> finals;
    std::vector<const Curve*> runs;
    for (const Curve& c : scratch_curves)
      if (c.target == source && !c.reward.empty()) {
        finals.push_back(final_reward(c.reward, fraction));
        runs.push_back(&c);
      }
    if (finals.empty()) continue;
    const Curve* best = runs[best_run(finals)];
    const fs::path file = out / "runs" / source / ("run_" + std::to_string(best->run)) / "policy";
    policy[source] = {file, host::checksum(file)};
  }
  for (RunPlan& p : transfer) {
    if (p.source.empty()) continue;
    auto it = policy.find(p.source);
    if (it == policy.end()) {
      p.no_source = "no source policy: no scratch run of " + p.source + " finished";
      continue;
    }
    p.source_policy = it->second.first.string();
    p.id.source_checksum = it->second.second;
  }
}

}  // namespace lithe::study::detail
