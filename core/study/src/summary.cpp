#include "summary.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "lithe/study/stats.h"
#include "report_util.h"

namespace lithe::study::detail {

namespace {

constexpr size_t kListed = 20;  // ratios excluding 1 listed in the summary; the rest counted

const Selection* selection_for(const Analysis& a, const std::string& encoder,
                               const std::string& variant, uint64_t w) {
  for (const auto& s : a.selection)
    if (s.encoder == encoder && s.variant == variant && s.window == w) return &s;
  return nullptr;
}

const Correlation* pooled(const Analysis& a, const std::string& encoder, const std::string& variant,
                          uint64_t w) {
  for (const auto& c : a.correlation)
    if (c.encoder == encoder && c.variant == variant && c.window == w && c.target.empty())
      return &c;
  return nullptr;
}

std::vector<std::string> encoders_of(const Analysis& a) {
  std::vector<std::string> out;
  for (const auto& s : a.selection)
    if (std::find(out.begin(), out.end(), s.encoder) == out.end()) out.push_back(s.encoder);
  return out;
}

std::string names(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& n : v) s += (s.empty() ? "" : " = ") + short_name(n);
  return s;
}

// The similarity pick of one target under one encoder: "window 1.20 [0.9, 1.4]: the best".
std::string pick_cell(const SelectionRow& r) {
  std::string verdict;
  if (r.hit == 1)
    verdict = "the best";
  else if (r.hit > 0)
    verdict = "tied, partly the best";
  else if (r.chosen_overlaps_best)
    verdict = "one of the best (intervals overlap)";
  else
    verdict = "not the best";
  return names(r.most_similar) + " " + with_interval(r.chosen_ratio, 2) + ": " + verdict;
}

std::string p_text(double p, uint64_t permutations) {
  std::ostringstream os;
  os << "Mantel p = " << fixed(p, p < 0.01 ? 4 : 3) << " (one-sided, " << permutations
     << " permutations of the activity labels)";
  return os.str();
}

// "; within each target (91 targets, ...): median rho 0.05, 12 with an interval above 0 and 3
// below 0": the per-target correlations (the histogram figure) in words; empty with none.
std::string within_targets(const Analysis& a, const std::string& e, const std::string& v,
                           uint64_t w) {
  std::vector<double> rho;
  size_t above = 0, below = 0;
  for (const auto& c : a.correlation) {
    if (c.encoder != e || c.variant != v || c.window != w || c.target.empty()) continue;
    if (std::isnan(c.spearman.value)) continue;
    rho.push_back(c.spearman.value);
    above += c.spearman.low > 0;
    below += c.spearman.high < 0;
  }
  if (rho.empty()) return "";
  const size_t n = rho.size();
  const double median = stats::quantile(std::move(rho), 0.5);
  return "; within each target (" + std::to_string(n) +
         " targets, its sources' pairs): median rho " + fixed(median, 2) + ", " +
         std::to_string(above) + " with an interval above 0 and " + std::to_string(below) +
         " below 0";
}

std::string encoder_sentence(const Analysis& a, const std::string& e, const std::string& v,
                             uint64_t w) {
  const Correlation* c = pooled(a, e, v, w);
  const Selection* s = selection_for(a, e, v, w);
  std::ostringstream os;
  os << "Encoder " << e << ": ";
  if (!c) {
    os << "fewer than three measured pairs, no correlation.";
    return os.str();
  }
  const std::string verdict = similarity_verdict(*c);
  os << (verdict == "predicted"     ? "similarity predicted transfer"
         : verdict == "no evidence" ? "no evidence that similarity predicted transfer"
                                    : "weak evidence that similarity predicted transfer")
     << ": Spearman rho = " << with_interval(c->spearman, 2) << " over " << c->points << " pairs, "
     << p_text(c->mantel.p_greater, c->mantel.permutations) << within_targets(a, e, v, w);
  if (s && !s->rows.empty()) {
    const double hits = s->top1 * static_cast<double>(s->rows.size());
    os << "; the most similar source was the best for "
       << fixed(hits, std::abs(hits - std::round(hits)) < 1e-9 ? 0 : 1) << " of the "
       << s->rows.size() << " targets (top-1 " << with_interval(s->top1_ci, 2)
       << ", a random source " << fixed(s->random_top1, 2) << "; top-5 "
       << with_interval(s->top5_ci, 2) << ", random " << fixed(s->random_top5, 2) << "), regret "
       << with_interval(s->regret_ci, 3) << " against " << fixed(s->random_regret, 3)
       << " for a random source";
  }
  os << ".";
  return os.str();
}

}  // namespace

std::string similarity_verdict(const Correlation& c) {
  const bool significant = c.mantel.p_greater < 0.05;
  const bool above_zero = c.spearman.low > 0;
  if (significant && above_zero) return "predicted";
  if (!significant && !above_zero) return "no evidence";
  return "mixed";
}

Summary summarize(const Analysis& a) {
  Summary out;
  if (a.transfer.empty() || a.options.windows.empty()) return out;
  const VariantMeasures& m = a.transfer[0];
  const uint64_t w = *std::max_element(a.options.windows.begin(), a.options.windows.end());
  if (!m.ratio.count(w)) return out;
  out.scope = "Variant " + m.variant + ", transfer ratio over the first " + std::to_string(w) +
              " episodes (the longest window), 95% intervals over seeds.";
  const std::vector<std::string> encoders = encoders_of(a);
  out.header = {"target", "best source: ratio [95% CI]"};
  for (const auto& e : encoders) out.header.push_back("most similar under " + e);
  for (size_t t = 0; t < a.targets.size(); ++t) {
    std::vector<std::string> row{short_name(a.targets[t]), "–"};
    for (const auto& e : encoders) {
      const Selection* s = selection_for(a, e, m.variant, w);
      const SelectionRow* r = nullptr;
      if (s)
        for (const auto& x : s->rows)
          if (x.target == a.targets[t]) r = &x;
      if (r && row[1] == "–") row[1] = names(r->best) + " " + with_interval(r->best_ratio, 2);
      row.push_back(r ? pick_cell(*r) : "–");
    }
    out.targets.push_back(row);
  }
  for (const auto& row : m.ratio.at(w))
    for (const auto& e : row) out.measured += std::isnan(e.value) ? 0 : 1;
  for (const auto& p : ratios_excluding_one(a, m.ratio.at(w))) {
    if (out.excluding_one.size() == kListed) {
      ++out.excluding_more;
      continue;
    }
    out.excluding_one.push_back(short_name(p.source) + " -> " + short_name(p.target) + " " +
                                with_interval(p.estimate, 2) +
                                (p.estimate.low > 1 ? " (helps)" : " (hurts)"));
  }
  for (const auto& e : encoders) out.encoders.push_back(encoder_sentence(a, e, m.variant, w));
  return out;
}

}  // namespace lithe::study::detail
