#include "lithe/study/analysis.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <set>
#include <tuple>

#include "lithe/sdk/error.h"
#include "mantel.h"
#include "parallel.h"
#include "selection.h"
#include "transfer_measures.h"

namespace lithe::study {

using detail::mean_estimate;
using detail::mean_ratio;
using detail::PairRuns;
using detail::RunFigures;
using detail::stream;
using stats::Estimate;
using stats::Groups;
using stats::kNaN;
using stats::Tasks;

double SimilarityMatrix::at(const std::string& row, const std::string& col) const {
  auto index = [&](const std::string& n) {
    auto it = std::find(activities.begin(), activities.end(), n);
    return it == activities.end() ? activities.size()
                                  : static_cast<size_t>(it - activities.begin());
  };
  const size_t r = index(row), c = index(col);
  if (r >= activities.size() || c >= activities.size()) return kNaN;
  return values.at(r).at(c);
}

size_t best_run(const std::vector<double>& finals) {
  size_t best = 0;
  for (size_t i = 1; i < finals.size(); ++i)
    if (finals[i] > finals[best]) best = i;
  return best;
}

double final_reward(const std::vector<double>& reward, double fraction) {
  if (reward.empty()) return kNaN;
  const auto tail = std::max<size_t>(
      1, static_cast<size_t>(std::floor(static_cast<double>(reward.size()) * fraction + 1e-9)));
  const std::vector<double> last(reward.end() - static_cast<std::ptrdiff_t>(tail), reward.end());
  return stats::mean(last);
}

namespace {

std::string pair_label(const std::string& s, const std::string& t) { return s + " -> " + t; }

template <typename T>
void add_unique(std::vector<T>& v, const T& x) {
  if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
}

size_t index_of(const std::vector<std::string>& v, const std::string& x) {
  return static_cast<size_t>(std::find(v.begin(), v.end(), x) - v.begin());
}

struct Indexed {
  using Key = std::tuple<Phase, std::string, std::string, std::string>;
  std::map<Key, std::vector<const Curve*>> runs;  // by (study, source, target, variant)
  const std::vector<const Curve*>& get(const Key& k) const {
    static const std::vector<const Curve*> none;
    auto it = runs.find(k);
    return it == runs.end() ? none : it->second;
  }
};

Indexed index_curves(const StudyData& data) {
  Indexed ix;
  std::set<std::tuple<Phase, std::string, std::string, std::string, uint64_t>> seen;
  for (const Curve& c : data.curves) {
    if (c.study == Phase::similarity || c.study == Phase::reference)
      throw InvalidArgument("curve of unknown study '" + name(c.study) +
                            "' (valid: scratch, transfer)");
    const bool baseline = c.source.empty();
    if ((c.variant == kScratchVariant) != baseline || (c.study == Phase::scratch && !baseline))
      throw InvalidArgument("curve " + name(c.study) + " '" + c.source + "' -> '" + c.target +
                            "' variant '" + c.variant + "' run " + std::to_string(c.run) +
                            ": scratch learners have no source and the variant '" +
                            kScratchVariant +
                            "', transfer learners a source and another variant ('" +
                            kScratchVariant + "' is reserved)");
    if (!seen.insert({c.study, c.source, c.target, c.variant, c.run}).second)
      throw InvalidArgument("two curves for " + name(c.study) + " " +
                            pair_label(c.source, c.target) + " variant " + c.variant + " run " +
                            std::to_string(c.run));
    ix.runs[{c.study, c.source, c.target, c.variant}].push_back(&c);
  }
  for (auto& [k, v] : ix.runs)
    std::sort(v.begin(), v.end(), [](const Curve* a, const Curve* b) { return a->run < b->run; });
  return ix;
}

std::vector<ScratchResult> analyze_scratch(const StudyData& data, const Indexed& ix,
                                           const AnalysisOptions& opt) {
  std::vector<std::string> activities;
  for (const Curve& c : data.curves)
    if (c.study == Phase::scratch) add_unique(activities, c.target);
  std::vector<ScratchResult> out;
  for (const auto& a : activities) {
    ScratchResult r;
    r.activity = a;
    for (const Curve* c : ix.get({Phase::scratch, "", a, kScratchVariant})) {
      if (c->reward.empty()) continue;
      r.runs.push_back(c->run);
      r.finals.push_back(final_reward(c->reward, opt.final_fraction));
    }
    if (!r.finals.empty()) {
      const size_t best = best_run(r.finals);
      r.chosen_run = r.runs[best];
      r.final_mean_reward = r.finals[best];
      r.final_over_runs = stats::bootstrap_pure(
          {r.finals}, [](const Groups& g) { return stats::mean(g[0]); },
          stream(opt.bootstrap, "scratch " + a));
    }
    out.push_back(r);
  }
  return out;
}

// The random policy's mean episode reward, with its interval over episodes, beside the planner.
std::vector<ReferenceResult> analyze_references(const StudyData& data, const AnalysisOptions& opt) {
  std::vector<ReferenceResult> out;
  for (const Reference& ref : data.references) {
    ReferenceResult r{ref.activity, ref.seed,    ref.random_reward.size(),
                      {},           stats::kNaN, ref.planner};
    if (!ref.random_reward.empty()) {
      r.random_reward = stats::bootstrap(
          {ref.random_reward}, [](const Groups& g) { return stats::mean(g[0]); },
          stream(opt.bootstrap, "random policy " + ref.activity));
      double successes = 0;
      for (uint8_t s : ref.random_success) successes += s;
      if (!ref.random_success.empty())
        r.random_success = successes / static_cast<double>(ref.random_success.size());
    }
    out.push_back(r);
  }
  return out;
}

// The measured figures of one pair at one window, for the statistics over pairs.
struct PairData {
  size_t source = 0, target = 0;
  RunFigures transfer, scratch;
};

// pairs[variant][window]: the measured pairs.
using MeasuredPairs = std::map<std::string, std::map<uint64_t, std::vector<PairData>>>;

// The transfer design: sources, targets and variants in the order the activities first appear
// (the scratch study's order), and every failure as a line of `missing`.
void read_design(const StudyData& data, Analysis& a) {
  for (const Curve& c : data.curves) {
    if (c.study != Phase::transfer || c.source.empty()) continue;
    add_unique(a.sources, c.source);
    add_unique(a.targets, c.target);
    add_unique(a.variants, c.variant);
  }
  std::vector<std::string> order;
  for (const Curve& c : data.curves) {
    add_unique(order, c.target);
    if (!c.source.empty()) add_unique(order, c.source);
  }
  auto by_order = [&](const std::string& x, const std::string& y) {
    return index_of(order, x) < index_of(order, y);
  };
  std::sort(a.sources.begin(), a.sources.end(), by_order);
  std::sort(a.targets.begin(), a.targets.end(), by_order);
  for (const Failure& f : data.failures)
    if (f.study == Phase::similarity)
      a.missing.push_back("similarity under encoder " + f.variant + " failed: " + f.reason);
    else
      a.missing.push_back(name(f.study) + " " + (f.source.empty() ? "" : f.source + " -> ") +
                          f.target + (f.variant.empty() ? "" : " (" + f.variant + ")") + " run " +
                          std::to_string(f.run) + " failed: " + f.reason);
}

// Every transfer measure (transfer_measures()) of one pair, at every window it reaches: computed
// on its own (a worker thread), merged into the matrices in pair order.
struct PairOutcome {
  struct Value {
    const detail::TransferMeasure* measure;
    uint64_t window;
    Estimate estimate;
  };
  std::vector<Value> values;
  std::map<uint64_t, PairData> measured;
  std::vector<std::string> missing;
};

PairOutcome measure_pair(const std::vector<const Curve*>& tr, const std::vector<const Curve*>& sc,
                         size_t s, size_t t, const std::string& label, const AnalysisOptions& opt,
                         double threshold) {
  PairOutcome out;
  bool once_done = false;
  for (uint64_t w : opt.windows) {
    PairRuns p{detail::figures_of(tr, w, opt, threshold), detail::figures_of(sc, w, opt, threshold),
               w, &opt};
    if (p.transfer.too_short || p.scratch.too_short)
      out.missing.push_back(label + " W" + std::to_string(w) + ": " +
                            std::to_string(p.transfer.too_short) + " transfer and " +
                            std::to_string(p.scratch.too_short) +
                            " scratch runs shorter than the window, left out");
    if (p.transfer.area.empty() || p.scratch.area.empty()) continue;
    const std::string tag = label + " W" + std::to_string(w);
    for (const detail::TransferMeasure& measure : detail::transfer_measures()) {
      if (measure.by_window)
        out.values.push_back(
            {&measure, w,
             measure.measure(p, stream(opt.bootstrap, std::string(measure.tag) + " " + tag))});
      else if (!once_done)
        out.values.push_back(
            {&measure, w,
             measure.measure(p, stream(opt.bootstrap, std::string(measure.tag) + " " + label))});
    }
    once_done = true;
    out.measured[w] = PairData{s, t, std::move(p.transfer), std::move(p.scratch)};
  }
  return out;
}

// Per target, the reward its threshold measures use: threshold_fraction of the way from the
// reward floor to its best scratch final (the scratch study's source run; without a scratch
// study, the best final of its baseline runs). NaN when that best is not above the floor.
std::vector<double> thresholds_of(const Indexed& ix, const AnalysisOptions& opt,
                                  const Analysis& a) {
  std::vector<double> out;
  for (const auto& t : a.targets) {
    double best = kNaN;
    for (const auto& s : a.scratch)
      if (s.activity == t) best = s.final_mean_reward;
    if (std::isnan(best))
      for (const Curve* c : ix.get({Phase::transfer, "", t, kScratchVariant}))
        if (!c->reward.empty())
          best = std::isnan(best) ? final_reward(c->reward, opt.final_fraction)
                                  : std::max(best, final_reward(c->reward, opt.final_fraction));
    out.push_back(best > opt.reward_floor
                      ? opt.reward_floor + opt.threshold_fraction * (best - opt.reward_floor)
                      : kNaN);
  }
  return out;
}

// The saturation measures of each target's scratch baseline, beside which the transfer
// learners' are read.
std::vector<BaselineMeasures> baseline_measures(const Indexed& ix, const AnalysisOptions& opt,
                                                const std::vector<double>& thresholds,
                                                const Analysis& a) {
  std::vector<BaselineMeasures> out;
  for (size_t t = 0; t < a.targets.size(); ++t) {
    BaselineMeasures b;
    b.target = a.targets[t];
    b.threshold = thresholds[t];
    const auto& sc = ix.get({Phase::transfer, "", b.target, kScratchVariant});
    for (uint64_t w : opt.windows) {
      const RunFigures f = detail::figures_of(sc, w, opt, b.threshold);
      if (f.area.empty()) continue;
      const std::string tag = " baseline " + b.target + " W" + std::to_string(w);
      b.threshold_episodes[w] =
          mean_estimate(f.threshold_episodes, stream(opt.bootstrap, "threshold_episodes" + tag));
      b.threshold_steps[w] =
          mean_estimate(f.threshold_steps, stream(opt.bootstrap, "threshold_steps" + tag));
      b.success_area[w] =
          mean_estimate(f.success_rate, stream(opt.bootstrap, "success_area" + tag));
      b.length_area[w] = mean_estimate(f.length_area, stream(opt.bootstrap, "length_area" + tag));
      b.censored[w] = stats::mean(f.censored);
    }
    out.push_back(std::move(b));
  }
  return out;
}

// The interquartile mean of the ratio over the measured pairs (those with a defined ratio: a
// target whose scratch area is not positive has none), with its interval over seeds.
Estimate ratio_iqm(const std::vector<PairData>& ps, const stats::BootstrapOptions& stream) {
  Tasks tasks;
  for (const auto& p : ps)
    if (!std::isnan(detail::ratio_of_means(p.transfer.area, p.scratch.area)))
      tasks.push_back({p.transfer.area, p.scratch.area});
  return stats::bootstrap_per_task(
      tasks,
      {mean_ratio,
       [](const stats::DrawnTasks& d) {
         const std::vector<double>& r = d.value;
         if (std::any_of(r.begin(), r.end(), [](double x) { return std::isnan(x); })) return kNaN;
         return stats::interquartile_mean(r);
       }},
      stream, false);
}

// One variant's measures over every (source, target) pair it was run on.
VariantMeasures measure_variant(const std::string& v, const Indexed& ix, const AnalysisOptions& opt,
                                const std::vector<double>& thresholds, Analysis& a,
                                std::map<uint64_t, std::vector<PairData>>& measured) {
  const size_t ns = a.sources.size(), nt = a.targets.size();
  VariantMeasures m;
  m.variant = v;
  const EstimateMatrix empty(ns, std::vector<Estimate>(nt));
  for (const detail::TransferMeasure& measure : detail::transfer_measures()) {
    if (measure.once) m.*measure.once = empty;
    if (measure.by_window)
      for (uint64_t w : opt.windows) (m.*measure.by_window)[w] = empty;
  }
  struct Job {
    size_t s, t;
    const std::vector<const Curve*>*tr, *sc;
    std::string label;
  };
  std::vector<Job> jobs;
  for (size_t s = 0; s < ns; ++s)
    for (size_t t = 0; t < nt; ++t) {
      const auto& src = a.sources[s];
      const auto& tgt = a.targets[t];
      const auto& tr = ix.get({Phase::transfer, src, tgt, v});
      if (tr.empty()) continue;
      const auto& sc = ix.get({Phase::transfer, "", tgt, kScratchVariant});
      const std::string label = pair_label(src, tgt) + " (" + v + ")";
      if (sc.empty()) {
        add_unique(a.missing,
                   "transfer " + tgt + ": no scratch baseline runs, so no measure of " + label);
        continue;
      }
      jobs.push_back({s, t, &tr, &sc, label});
    }
  std::vector<PairOutcome> outcomes(jobs.size());
  detail::parallel_for(jobs.size(), opt.threads, [&](size_t i) {
    const Job& j = jobs[i];
    outcomes[i] = measure_pair(*j.tr, *j.sc, j.s, j.t, j.label, opt, thresholds[j.t]);
  });
  for (size_t i = 0; i < jobs.size(); ++i) {
    for (const auto& [measure, w, e] : outcomes[i].values)
      if (measure->by_window)
        (m.*measure->by_window)[w][jobs[i].s][jobs[i].t] = e;
      else
        (m.*measure->once)[jobs[i].s][jobs[i].t] = e;
    for (auto& [w, pd] : outcomes[i].measured) measured[w].push_back(std::move(pd));
    a.missing.insert(a.missing.end(), outcomes[i].missing.begin(), outcomes[i].missing.end());
  }
  for (uint64_t w : opt.windows) {
    const auto& ps = measured[w];
    if (!ps.empty())
      m.ratio_iqm[w] = ratio_iqm(ps, stream(opt.bootstrap, "iqm " + v + " W" + std::to_string(w)));
  }
  return m;
}

// Probability of improvement, on the area under the curve over the window (the scratch
// baseline of a target is the ratio's common denominator, so comparing areas compares ratios).
std::optional<Improvement> improvement_of(const std::string& better, const std::string& worse,
                                          uint64_t w, const MeasuredPairs& pairs,
                                          const AnalysisOptions& opt) {
  static const std::vector<PairData> none;
  auto measured = [&](const std::string& v) -> const std::vector<PairData>& {
    const auto by_variant = pairs.find(v);
    if (by_variant == pairs.end()) return none;
    const auto it = by_variant->second.find(w);
    return it == by_variant->second.end() ? none : it->second;
  };
  std::map<std::pair<size_t, size_t>, const std::vector<double>*> other_areas;
  for (const auto& q : measured(worse)) other_areas[{q.source, q.target}] = &q.transfer.area;
  Tasks tasks;
  for (const auto& p : measured(better)) {
    const std::vector<double>* other = nullptr;
    if (worse == kScratchVariant) {
      other = &p.scratch.area;
    } else {
      const auto it = other_areas.find({p.source, p.target});
      if (it != other_areas.end()) other = it->second;
    }
    if (other) tasks.push_back({p.transfer.area, *other});
  }
  if (tasks.empty()) return std::nullopt;
  Improvement imp{better, worse, w, tasks.size(), {}};
  imp.probability = stats::bootstrap_per_task(
      tasks,
      {[](const Groups& g) { return stats::probability_of_improvement(g[0], g[1]); },
       [](const stats::DrawnTasks& d) {
         double sum = 0;
         for (double p : d.value) sum += p;
         return sum / static_cast<double>(d.value.size());
       }},
      stream(opt.bootstrap, "poi " + better + " > " + worse + " W" + std::to_string(w)), false);
  return imp;
}

// Every probability of improvement: per window, each variant over scratch and over each other
// variant, computed in parallel and kept in that order.
void add_improvements(const MeasuredPairs& pairs, const AnalysisOptions& opt, Analysis& a) {
  struct Job {
    std::string better, worse;
    uint64_t window;
  };
  std::vector<Job> jobs;
  for (uint64_t w : opt.windows)
    for (const auto& v : a.variants) {
      jobs.push_back({v, kScratchVariant, w});
      for (const auto& u : a.variants)
        if (u != v) jobs.push_back({v, u, w});
    }
  std::vector<std::optional<Improvement>> out(jobs.size());
  detail::parallel_for(jobs.size(), opt.threads, [&](size_t i) {
    out[i] = improvement_of(jobs[i].better, jobs[i].worse, jobs[i].window, pairs, opt);
  });
  for (auto& imp : out)
    if (imp) a.improvement.push_back(std::move(*imp));
}

// A correlation over pairs (tasks: groups {similarity}, transfer areas, scratch areas) of the
// similarity with the ratio, as a statistic over the drawn pairs: Pearson's, or Spearman's with
// the similarity's ranks counted (the pairs' similarities are fixed, only which are drawn varies).
stats::PerTaskStatistic similarity_against_ratio(const Tasks& tasks, bool ranks) {
  auto ratio = [](const Groups& g) { return detail::ratio_of_means(g[1], g[2]); };
  std::vector<double> x(tasks.size());
  for (size_t t = 0; t < tasks.size(); ++t) x[t] = tasks[t][0][0];
  if (ranks)
    return {ratio, [x_ranks = stats::DrawnRanks(x)](const stats::DrawnTasks& d) {
              return stats::pearson(x_ranks(d.task), stats::average_ranks(d.value));
            }};
  return {ratio, [x = std::move(x)](const stats::DrawnTasks& d) {
            std::vector<double> drawn(d.task.size());
            for (size_t i = 0; i < drawn.size(); ++i) drawn[i] = x[d.task[i]];
            return stats::pearson(drawn, d.value);
          }};
}

// The Mantel test of the pooled correlation: the similarity matrix over every activity that is a
// source or a target of a measured pair, and the measured cells' ratios.
MantelTest mantel_of(const SimilarityMatrix& sim, const std::vector<PairData>& ps,
                     const EstimateMatrix& ratio, const std::string& tag,
                     const AnalysisOptions& opt, const Analysis& a) {
  std::vector<std::string> labels;
  std::vector<detail::MatrixCell> cells;
  for (const auto& p : ps) {
    const std::string &src = a.sources[p.source], &tgt = a.targets[p.target];
    const double r = ratio[p.source][p.target].value;
    if (std::isnan(sim.at(src, tgt)) || std::isnan(r)) continue;
    add_unique(labels, src);
    add_unique(labels, tgt);
    cells.push_back({index_of(labels, src), index_of(labels, tgt), r});
  }
  std::vector<std::vector<double>> x(labels.size(), std::vector<double>(labels.size()));
  for (size_t i = 0; i < labels.size(); ++i)
    for (size_t j = 0; j < labels.size(); ++j) x[i][j] = sim.at(labels[i], labels[j]);
  const uint64_t seed = stream(opt.bootstrap, "mantel " + tag).seed;
  return detail::mantel_spearman(x, cells, opt.permutations, seed, 1).test;
}

// The correlation of similarity with the ratio over the measured pairs of `target` ("": all,
// with its Mantel test); nothing below three pairs.
std::optional<Correlation> correlation_of(const SimilarityMatrix& sim, const std::string& v,
                                          uint64_t w, const std::string& target,
                                          const std::vector<PairData>& ps, const VariantMeasures& m,
                                          const AnalysisOptions& opt, const Analysis& a) {
  Tasks tasks;
  for (const auto& p : ps) {
    if (!target.empty() && a.targets[p.target] != target) continue;
    const double x = sim.at(a.sources[p.source], a.targets[p.target]);
    if (std::isnan(x) || std::isnan(m.ratio.at(w)[p.source][p.target].value)) continue;
    tasks.push_back({{x}, p.transfer.area, p.scratch.area});
  }
  Correlation c{sim.encoder, v, w, target, tasks.size(), {}, {}};
  if (tasks.size() < 3) return std::nullopt;
  const std::string tag = sim.encoder + " " + v + " W" + std::to_string(w) + " " + target;
  c.spearman = stats::bootstrap_per_task(tasks, similarity_against_ratio(tasks, true),
                                         stream(opt.bootstrap, "spearman " + tag), true);
  c.pearson = stats::bootstrap_per_task(tasks, similarity_against_ratio(tasks, false),
                                        stream(opt.bootstrap, "pearson " + tag), true);
  std::vector<double> x, y;
  for (const auto& g : tasks) {
    x.push_back(g[0][0]);
    y.push_back(detail::ratio_of_means(g[1], g[2]));
  }
  const double mx = stats::mean(x), my = stats::mean(y);
  double sxy = 0, sxx = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  if (sxx > 0) {
    c.slope = sxy / sxx;
    c.intercept = my - c.slope * mx;
  }
  if (target.empty()) c.mantel = mantel_of(sim, ps, m.ratio.at(w), tag, opt, a);
  return c;
}

// Every correlation, per encoder, variant, window and target (pooled first), computed in
// parallel and kept in that order.
void add_correlations(const StudyData& data, MeasuredPairs& pairs, const AnalysisOptions& opt,
                      Analysis& a) {
  struct Job {
    const SimilarityMatrix* sim;
    size_t variant;
    uint64_t window;
    std::string target;
  };
  std::vector<Job> jobs;
  for (const SimilarityMatrix& sim : data.similarity)
    for (size_t v = 0; v < a.variants.size(); ++v)
      for (uint64_t w : opt.windows) {
        jobs.push_back({&sim, v, w, ""});
        for (const auto& t : a.targets) jobs.push_back({&sim, v, w, t});
      }
  for (const auto& v : a.variants) (void)pairs[v];  // no insertion below, while threads read
  std::vector<std::optional<Correlation>> out(jobs.size());
  detail::parallel_for(jobs.size(), opt.threads, [&](size_t i) {
    const Job& j = jobs[i];
    const std::string& v = a.variants[j.variant];
    const auto& by_window = pairs.at(v);
    static const std::vector<PairData> none;
    const auto it = by_window.find(j.window);
    out[i] =
        correlation_of(*j.sim, v, j.window, j.target, it == by_window.end() ? none : it->second,
                       a.transfer[j.variant], opt, a);
  });
  for (auto& c : out)
    if (c) a.correlation.push_back(std::move(*c));
}

}  // namespace

std::vector<PairEstimate> ratios_excluding_one(const Analysis& a, const EstimateMatrix& ratio) {
  std::vector<PairEstimate> above, below;
  for (size_t s = 0; s < ratio.size() && s < a.sources.size(); ++s)
    for (size_t t = 0; t < ratio[s].size() && t < a.targets.size(); ++t) {
      const Estimate& e = ratio[s][t];
      if (e.low > 1) above.push_back({a.sources[s], a.targets[t], e});
      if (e.high < 1) below.push_back({a.sources[s], a.targets[t], e});
    }
  auto by_value = [](const PairEstimate& x, const PairEstimate& y) {
    return x.estimate.value > y.estimate.value;
  };
  std::stable_sort(above.begin(), above.end(), by_value);
  std::stable_sort(below.begin(), below.end(), by_value);
  above.insert(above.end(), below.begin(), below.end());
  return above;
}

namespace {

FloorCheck check_floor(const StudyData& data, double floor) {
  FloorCheck f;
  for (const Curve& c : data.curves) {
    if (c.study != Phase::transfer) continue;
    for (double r : c.reward) {
      ++f.episodes;
      f.below += r < floor;
      if (!(r >= f.lowest)) f.lowest = r;  // the first, then any lower
    }
  }
  return f;
}

}  // namespace

Analysis analyze(const StudyData& data, const AnalysisOptions& opt) {
  for (uint64_t w : opt.windows)
    if (w == 0) throw InvalidArgument("a transfer window must be at least 1 episode");
  if (opt.head_episodes == 0) throw InvalidArgument("head_episodes must be at least 1");
  Analysis a;
  a.options = opt;
  a.floor_check = check_floor(data, opt.reward_floor);
  const Indexed ix = index_curves(data);
  a.scratch = analyze_scratch(data, ix, opt);
  a.references = analyze_references(data, opt);
  read_design(data, a);

  MeasuredPairs pairs;
  const std::vector<double> thresholds = thresholds_of(ix, opt, a);
  for (const auto& v : a.variants)
    a.transfer.push_back(measure_variant(v, ix, opt, thresholds, a, pairs[v]));
  if (!a.variants.empty()) a.baseline = baseline_measures(ix, opt, thresholds, a);
  add_improvements(pairs, opt, a);
  add_correlations(data, pairs, opt, a);
  // Source selection, per encoder, variant and window.
  for (const SimilarityMatrix& sim : data.similarity)
    for (const auto& v : a.variants)
      for (uint64_t w : opt.windows)
        a.selection.push_back(
            detail::selection_of(sim, v, w, a.transfer[index_of(a.variants, v)], a, opt.bootstrap));
  return a;
}

}  // namespace lithe::study
