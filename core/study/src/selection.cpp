#include "selection.h"

#include <algorithm>
#include <cmath>

#include "transfer_measures.h"

namespace lithe::study::detail {

using stats::Estimate;
using stats::kNaN;

namespace {

constexpr size_t kTopK = 5;

bool overlap(const Estimate& x, const Estimate& y) {
  if (std::isnan(x.low) || std::isnan(y.low) || std::isnan(x.high) || std::isnan(y.high))
    return x.value == y.value;
  return x.low <= y.high && y.low <= x.high;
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
  // A source's rank: how many measured sources have a strictly higher ratio (0: a best one).
  auto rank = [&](size_t s) {
    return static_cast<size_t>(std::count_if(measured.begin(), measured.end(),
                                             [&](size_t o) { return ratio(o) > ratio(s); }));
  };
  double best_ratio = -INFINITY, best_sim = -INFINITY, ratio_sum = 0;
  for (size_t s : measured) {
    best_ratio = std::max(best_ratio, ratio(s));
    best_sim = std::max(best_sim, similarity(s));
    ratio_sum += ratio(s);
  }
  row.target = a.targets[t];
  size_t n_best = 0, n_top = 0;
  double chosen_hits = 0, chosen_top = 0, chosen_ratio = 0;
  for (size_t s : measured) {
    const bool is_best = ratio(s) == best_ratio;
    const bool is_top = rank(s) < kTopK;
    if (is_best) {
      if (row.best.empty()) row.best_ratio = ratios[s][t];
      row.best.push_back(a.sources[s]);
      ++n_best;
    }
    n_top += is_top ? 1 : 0;
    if (similarity(s) == best_sim) {
      if (row.most_similar.empty()) row.chosen_ratio = ratios[s][t];
      row.most_similar.push_back(a.sources[s]);
      chosen_hits += is_best ? 1 : 0;
      chosen_top += is_top ? 1 : 0;
      chosen_ratio += ratio(s);
    }
  }
  const double k = static_cast<double>(row.most_similar.size());
  const double n = static_cast<double>(measured.size());
  row.hit = chosen_hits / k;
  row.top5 = chosen_top / k;
  row.regret = best_ratio - chosen_ratio / k;
  row.random_hit = static_cast<double>(n_best) / n;
  row.random_top5 = static_cast<double>(n_top) / n;
  row.random_regret = best_ratio - ratio_sum / n;
  row.random_ratio = ratio_sum / n;
  row.chosen_overlaps_best = overlap(row.chosen_ratio, row.best_ratio);
  return true;
}

// The mean of a per-target figure with its bootstrap interval over targets.
Estimate over_targets(const std::vector<SelectionRow>& rows, double SelectionRow::*field,
                      const stats::BootstrapOptions& stream) {
  std::vector<double> v(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) v[i] = rows[i].*field;
  return mean_estimate(v, stream);
}

}  // namespace

Selection selection_of(const SimilarityMatrix& sim, const std::string& variant, uint64_t window,
                       const VariantMeasures& measures, const Analysis& a,
                       const stats::BootstrapOptions& bootstrap) {
  Selection sel{sim.encoder, variant, window, {}, kNaN, kNaN, kNaN, kNaN};
  for (size_t t = 0; t < a.targets.size(); ++t) {
    SelectionRow row;
    if (select_source(sim, measures.ratio.at(window), t, a, row)) sel.rows.push_back(row);
  }
  if (sel.rows.empty()) return sel;
  double rh = 0, rr = 0, r5 = 0;
  for (const auto& row : sel.rows) {
    rh += row.random_hit;
    rr += row.random_regret;
    r5 += row.random_top5;
  }
  const double n = static_cast<double>(sel.rows.size());
  sel.random_top1 = rh / n;
  sel.random_regret = rr / n;
  sel.random_top5 = r5 / n;
  const std::string tag = " " + sim.encoder + " " + variant + " W" + std::to_string(window);
  sel.top1_ci = over_targets(sel.rows, &SelectionRow::hit, stream(bootstrap, "top1" + tag));
  sel.top5_ci = over_targets(sel.rows, &SelectionRow::top5, stream(bootstrap, "top5" + tag));
  sel.regret_ci = over_targets(sel.rows, &SelectionRow::regret, stream(bootstrap, "regret" + tag));
  sel.top1 = sel.top1_ci.value;
  sel.regret = sel.regret_ci.value;
  return sel;
}

}  // namespace lithe::study::detail
