// forecast_study (run.h): what lithe run would reuse, redo and run new in a folder.
#include <algorithm>
#include <map>
#include <set>

#include "run_plan.h"
#include "run_studies.h"

namespace lithe::study {

namespace fs = std::filesystem;
using namespace detail;

namespace {

std::string group_of(const RunPlan& p) {
  if (p.study == Phase::scratch) return p.target;
  if (p.study == Phase::reference) return "reference " + p.target;
  if (p.source.empty()) return "baseline " + p.target;
  return p.variant + " -> " + p.target;
}

// The group of each run, in plan order.
class Groups {
 public:
  RunGroup& of(const RunPlan& p) {
    const std::string g = group_of(p);
    auto [it, added] = index_.try_emplace(g, groups_.size());
    if (added) groups_.push_back(RunGroup{p.study, g});
    return groups_[it->second];
  }
  std::vector<RunGroup> take() { return std::move(groups_); }

 private:
  std::vector<RunGroup> groups_;
  std::map<std::string, size_t> index_;
};

// The sources whose scratch runs are all reused: their policy choice is already fixed.
std::set<std::string> settled_sources(const StudyPlan& plan, const EarlierRuns& found) {
  std::set<std::string> unsettled;
  for (const auto* runs : {&found.redone, &found.fresh})
    for (const RunPlan* p : *runs)
      if (p->study == Phase::scratch) unsettled.insert(p->target);
  std::set<std::string> settled;
  for (const RunPlan& p : plan.scratch)
    if (!unsettled.count(p.target)) settled.insert(p.target);
  return settled;
}

}  // namespace

Forecast forecast_study(const Spec& spec, const host::Registry& reg, const fs::path& out) {
  check_same_study(spec, out, out / "spec.yaml");
  StudyPlan plan = plan_study(spec, reg, out, resolved_spec_text(spec, reg));
  EarlierRuns found = check_earlier_runs(plan, true);
  Forecast f;
  // The source policies a resume would choose, from the scratch runs that stay.
  std::vector<Curve> curves;
  for (const RunPlan* p : found.reused)
    if (p->study == Phase::scratch)
      curves.push_back(read_curve(p->dir, Curve{p->study, "", p->target, p->variant, p->index}));
  // Targets by learned_below: known now only if the whole screening is reused.
  if (spec.runs_transfer() && spec.transfer.learned_below) {
    if (found.redone.empty() && found.fresh.empty()) {
      std::vector<LeftOut> left_out;
      plan.transfer = plan_transfer(spec, select_targets(spec, curves, left_out), reg, out, plan);
      check_earlier_runs(plan.transfer, true, found);
    } else {
      f.note =
          "the transfer runs are planned after the scratch screening (learned_below), which "
          "has runs to do";
    }
  }
  for (size_t i = 0; i < found.redo_reasons.size() && i < 3; ++i)
    f.redo_reasons.push_back(found.redone[i]->label + ": " + found.redo_reasons[i]);
  choose_source_policies(spec, out, curves, plan.transfer);
  const std::set<std::string> settled = settled_sources(plan, found);

  Groups groups;
  std::set<const RunPlan*> reused(found.reused.begin(), found.reused.end());
  std::set<const RunPlan*> redone(found.redone.begin(), found.redone.end());
  for (const auto* runs : {&plan.scratch, &plan.references, &plan.transfer})
    for (const RunPlan& p : *runs) {
      RunGroup& g = groups.of(p);
      if (redone.count(&p)) {
        ++g.redone;
      } else if (!reused.count(&p)) {
        ++g.fresh;
      } else if (p.source.empty()) {
        ++g.reused;
      } else if (!settled.count(p.source)) {
        ++g.pending;
      } else {
        const Verified v = verify_run(p.dir, p.id, true, [&p] { return inputs_of(p); });
        ++(v.stats ? g.reused : g.redone);
        if (!v.stats && f.redo_reasons.size() < 3)
          f.redo_reasons.push_back(p.label + ": " + v.redo_reason);
      }
    }
  f.groups = groups.take();
  for (const RunGroup& g : f.groups) f.redone_total += g.redone;
  return f;
}

RunGroup Forecast::total(Phase phase) const {
  RunGroup t{phase, "all"};
  for (const auto& g : groups)
    if (g.phase == phase) {
      t.reused += g.reused;
      t.redone += g.redone;
      t.fresh += g.fresh;
      t.pending += g.pending;
    }
  return t;
}

}  // namespace lithe::study
