#include "lithe/study/analysis.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <set>
#include <tuple>

#include "lithe/sdk/error.h"
#include "transfer_measures.h"

namespace lithe::study {

using detail::mean_ratio;
using detail::PairRuns;
using detail::RunFigures;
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

// Each statistic gets its own bootstrap stream, so its interval does not depend on which other
// statistics were computed before it.
stats::BootstrapOptions stream(const stats::BootstrapOptions& base, const std::string& label) {
  uint64_t h = 1469598103934665603ULL;  // FNV-1a
  for (unsigned char c : label) h = (h ^ c) * 1099511628211ULL;
  stats::BootstrapOptions o = base;
  o.seed = stats::Rng(base.seed ^ h).next();
  return o;
}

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
    if (c.study == Phase::similarity)
      throw InvalidArgument("curve of unknown study 'similarity' (valid: scratch, transfer)");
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
      r.final_over_runs = stats::bootstrap(
          {r.finals}, [](const Groups& g) { return stats::mean(g[0]); },
          stream(opt.bootstrap, "scratch " + a));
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

// Every transfer measure (transfer_measures()) of one pair, at every window it reaches.
void measure_pair(const std::vector<const Curve*>& tr, const std::vector<const Curve*>& sc,
                  size_t s, size_t t, const std::string& label, const AnalysisOptions& opt,
                  VariantMeasures& m, std::map<uint64_t, std::vector<PairData>>& measured,
                  std::vector<std::string>& missing) {
  bool once_done = false;
  for (uint64_t w : opt.windows) {
    PairRuns p{detail::figures_of(tr, w, opt), detail::figures_of(sc, w, opt), w, &opt};
    if (p.transfer.too_short || p.scratch.too_short)
      missing.push_back(label + " W" + std::to_string(w) + ": " +
                        std::to_string(p.transfer.too_short) + " transfer and " +
                        std::to_string(p.scratch.too_short) +
                        " scratch runs shorter than the window, left out");
    if (p.transfer.area.empty() || p.scratch.area.empty()) continue;
    const std::string tag = label + " W" + std::to_string(w);
    for (const detail::TransferMeasure& measure : detail::transfer_measures()) {
      if (measure.by_window)
        (m.*measure.by_window)[w][s][t] =
            measure.measure(p, stream(opt.bootstrap, std::string(measure.tag) + " " + tag));
      else if (!once_done)
        (m.*measure.once)[s][t] =
            measure.measure(p, stream(opt.bootstrap, std::string(measure.tag) + " " + label));
    }
    once_done = true;
    measured[w].push_back(PairData{s, t, std::move(p.transfer), std::move(p.scratch)});
  }
}

// The interquartile mean of the ratio over the measured pairs, with its interval over seeds.
Estimate ratio_iqm(const std::vector<PairData>& ps, const stats::BootstrapOptions& stream) {
  Tasks tasks;
  for (const auto& p : ps) tasks.push_back({p.transfer.area, p.scratch.area});
  return stats::bootstrap_tasks(
      tasks,
      [](const Tasks& ts) {
        std::vector<double> r;
        for (const auto& g : ts) r.push_back(mean_ratio(g));
        if (std::any_of(r.begin(), r.end(), [](double x) { return std::isnan(x); })) return kNaN;
        return stats::interquartile_mean(r);
      },
      stream, false);
}

// One variant's measures over every (source, target) pair it was run on.
VariantMeasures measure_variant(const std::string& v, const Indexed& ix, const AnalysisOptions& opt,
                                Analysis& a, std::map<uint64_t, std::vector<PairData>>& measured) {
  const size_t ns = a.sources.size(), nt = a.targets.size();
  VariantMeasures m;
  m.variant = v;
  const EstimateMatrix empty(ns, std::vector<Estimate>(nt));
  for (const detail::TransferMeasure& measure : detail::transfer_measures()) {
    if (measure.once) m.*measure.once = empty;
    if (measure.by_window)
      for (uint64_t w : opt.windows) (m.*measure.by_window)[w] = empty;
  }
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
      measure_pair(tr, sc, s, t, label, opt, m, measured, a.missing);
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
void add_improvement(const std::string& better, const std::string& worse, uint64_t w,
                     MeasuredPairs& pairs, const AnalysisOptions& opt, Analysis& a) {
  Tasks tasks;
  for (const auto& p : pairs[better][w]) {
    const std::vector<double>* other = nullptr;
    if (worse == kScratchVariant) {
      other = &p.scratch.area;
    } else {
      for (const auto& q : pairs[worse][w])
        if (q.source == p.source && q.target == p.target) other = &q.transfer.area;
    }
    if (other) tasks.push_back({p.transfer.area, *other});
  }
  if (tasks.empty()) return;
  Improvement imp{better, worse, w, tasks.size(), {}};
  imp.probability = stats::bootstrap_tasks(
      tasks,
      [](const Tasks& ts) {
        double sum = 0;
        for (const auto& g : ts) sum += stats::probability_of_improvement(g[0], g[1]);
        return sum / static_cast<double>(ts.size());
      },
      stream(opt.bootstrap, "poi " + better + " > " + worse + " W" + std::to_string(w)), false);
  a.improvement.push_back(imp);
}

// (similarity, ratio) over pairs: groups {similarity}, transfer areas, scratch areas.
std::pair<std::vector<double>, std::vector<double>> similarity_and_ratio(const Tasks& ts) {
  std::vector<double> x, y;
  for (const auto& g : ts) {
    x.push_back(g[0][0]);
    y.push_back(mean_ratio({g[1], g[2]}));
  }
  return {x, y};
}

// The correlation of similarity with the ratio over the measured pairs of `target` ("": all).
void add_correlation(const SimilarityMatrix& sim, const std::string& v, uint64_t w,
                     const std::string& target, const std::vector<PairData>& ps,
                     const VariantMeasures& m, const AnalysisOptions& opt, Analysis& a) {
  Tasks tasks;
  for (const auto& p : ps) {
    if (!target.empty() && a.targets[p.target] != target) continue;
    const double x = sim.at(a.sources[p.source], a.targets[p.target]);
    if (std::isnan(x) || std::isnan(m.ratio.at(w)[p.source][p.target].value)) continue;
    tasks.push_back({{x}, p.transfer.area, p.scratch.area});
  }
  Correlation c{sim.encoder, v, w, target, tasks.size(), {}, {}};
  if (tasks.size() < 3) return;
  const std::string tag = sim.encoder + " " + v + " W" + std::to_string(w) + " " + target;
  c.spearman = stats::bootstrap_tasks(
      tasks,
      [](const Tasks& ts) {
        auto [x, y] = similarity_and_ratio(ts);
        return stats::spearman(x, y);
      },
      stream(opt.bootstrap, "spearman " + tag), true);
  c.pearson = stats::bootstrap_tasks(
      tasks,
      [](const Tasks& ts) {
        auto [x, y] = similarity_and_ratio(ts);
        return stats::pearson(x, y);
      },
      stream(opt.bootstrap, "pearson " + tag), true);
  auto [x, y] = similarity_and_ratio(tasks);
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
  a.correlation.push_back(c);
}

// Source selection for target t: the most similar measured source against the best one.
// Returns false when fewer than two sources were measured.
bool select_source(const SimilarityMatrix& sim, const EstimateMatrix& ratios, size_t t,
                   const Analysis& a, SelectionRow& row) {
  std::vector<size_t> measured;
  for (size_t s = 0; s < a.sources.size(); ++s)
    if (!std::isnan(ratios[s][t].value) && !std::isnan(sim.at(a.sources[s], a.targets[t])))
      measured.push_back(s);
  if (measured.size() < 2) return false;
  auto ratio = [&](size_t s) { return ratios[s][t].value; };
  auto similarity = [&](size_t s) { return sim.at(a.sources[s], a.targets[t]); };
  double best_ratio = -INFINITY, best_sim = -INFINITY, ratio_sum = 0;
  for (size_t s : measured) {
    best_ratio = std::max(best_ratio, ratio(s));
    best_sim = std::max(best_sim, similarity(s));
    ratio_sum += ratio(s);
  }
  row.target = a.targets[t];
  size_t n_best = 0;
  double chosen_hits = 0, chosen_ratio = 0;
  for (size_t s : measured) {
    const bool is_best = ratio(s) == best_ratio;
    if (is_best) {
      row.best.push_back(a.sources[s]);
      ++n_best;
    }
    if (similarity(s) == best_sim) {
      row.most_similar.push_back(a.sources[s]);
      chosen_hits += is_best ? 1 : 0;
      chosen_ratio += ratio(s);
    }
  }
  const double k = static_cast<double>(row.most_similar.size());
  const double n = static_cast<double>(measured.size());
  row.hit = chosen_hits / k;
  row.regret = best_ratio - chosen_ratio / k;
  row.random_hit = static_cast<double>(n_best) / n;
  row.random_regret = best_ratio - ratio_sum / n;
  return true;
}

Selection selection_of(const SimilarityMatrix& sim, const std::string& v, uint64_t w,
                       const VariantMeasures& m, const Analysis& a) {
  Selection sel{sim.encoder, v, w, {}, kNaN, kNaN, kNaN, kNaN};
  for (size_t t = 0; t < a.targets.size(); ++t) {
    SelectionRow row;
    if (select_source(sim, m.ratio.at(w), t, a, row)) sel.rows.push_back(row);
  }
  if (sel.rows.empty()) return sel;
  double h = 0, r = 0, rh = 0, rr = 0;
  for (const auto& row : sel.rows) {
    h += row.hit;
    r += row.regret;
    rh += row.random_hit;
    rr += row.random_regret;
  }
  const double n = static_cast<double>(sel.rows.size());
  sel.top1 = h / n;
  sel.regret = r / n;
  sel.random_top1 = rh / n;
  sel.random_regret = rr / n;
  return sel;
}

}  // namespace

Analysis analyze(const StudyData& data, const AnalysisOptions& opt) {
  for (uint64_t w : opt.windows)
    if (w == 0) throw InvalidArgument("a transfer window must be at least 1 episode");
  if (opt.head_episodes == 0) throw InvalidArgument("head_episodes must be at least 1");
  Analysis a;
  a.options = opt;
  const Indexed ix = index_curves(data);
  a.scratch = analyze_scratch(data, ix, opt);
  read_design(data, a);

  MeasuredPairs pairs;
  for (const auto& v : a.variants) a.transfer.push_back(measure_variant(v, ix, opt, a, pairs[v]));
  for (uint64_t w : opt.windows)
    for (const auto& v : a.variants) {
      add_improvement(v, kScratchVariant, w, pairs, opt, a);
      for (const auto& u : a.variants)
        if (u != v) add_improvement(v, u, w, pairs, opt, a);
    }
  // Correlation and selection, per encoder, variant and window.
  for (const SimilarityMatrix& sim : data.similarity)
    for (const auto& v : a.variants)
      for (uint64_t w : opt.windows) {
        const VariantMeasures& m = a.transfer[index_of(a.variants, v)];
        add_correlation(sim, v, w, "", pairs[v][w], m, opt, a);
        for (const auto& t : a.targets) add_correlation(sim, v, w, t, pairs[v][w], m, opt, a);
        a.selection.push_back(selection_of(sim, v, w, m, a));
      }
  return a;
}

}  // namespace lithe::study
