#include "lithe/study/figure_layout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "lithe/study/report.h"

namespace lithe::study {

std::vector<size_t> cluster_order(const std::vector<std::vector<double>>& similarity) {
  const size_t n = similarity.size();
  constexpr double kFar = 3;  // beyond any cosine distance (at most 2): unknown similarity
  std::vector<std::vector<double>> d(n, std::vector<double>(n, kFar));
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      const double s = (similarity[i][j] + similarity[j][i]) / 2;
      if (!std::isnan(s)) d[i][j] = 1 - s;
    }
  // Slot i holds the cluster whose earliest member is i, so scanning slots in order breaks ties
  // by input order.
  std::vector<std::vector<size_t>> leaves(n);
  for (size_t i = 0; i < n; ++i) leaves[i] = {i};
  std::vector<bool> alive(n, true);
  for (size_t merges = 1; merges < n; ++merges) {
    size_t bi = 0, bj = 0;
    double best = INFINITY;
    for (size_t i = 0; i < n; ++i)
      for (size_t j = i + 1; alive[i] && j < n; ++j)
        if (alive[j] && d[i][j] < best) {
          best = d[i][j];
          bi = i;
          bj = j;
        }
    // Average linkage (Lance-Williams): the new cluster's distance to k is the size-weighted
    // mean of its halves' distances, so it is the mean over all member pairs.
    const double ni = static_cast<double>(leaves[bi].size());
    const double nj = static_cast<double>(leaves[bj].size());
    for (size_t k = 0; k < n; ++k)
      if (alive[k] && k != bi && k != bj)
        d[bi][k] = d[k][bi] = (ni * d[bi][k] + nj * d[bj][k]) / (ni + nj);
    leaves[bi].insert(leaves[bi].end(), leaves[bj].begin(), leaves[bj].end());
    alive[bj] = false;
  }
  return n ? leaves[0] : std::vector<size_t>{};
}

namespace {

bool filler(const std::string& w) {
  static const std::set<std::string> words{
      "a",    "an",  "the", "of",   "in",   "on", "at",    "to",   "for",   "from", "and",
      "into", "off", "out", "with", "away", "up", "after", "your", "every", "all",  "some"};
  return words.count(w) > 0;
}

std::vector<std::string> words_of(const std::string& name) {
  std::vector<std::string> w{""};
  for (char c : name) {
    if (c == '_' || c == ' ' || c == '-') {
      if (!w.back().empty()) w.emplace_back();
    } else {
      w.back() += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
  }
  if (w.back().empty()) w.pop_back();
  return w;
}

// Level 0: the paper's name or three content words of four letters; 1: every content word of
// four letters; 2: of eight; 3: every word of eight; 4: the name itself.
std::string label_at(const std::string& name, int level) {
  if (level == 0)
    for (const auto& p : paper_table1())
      if (name == p.activity) return p.short_name;
  if (level >= 4) return name;
  const size_t letters = level < 2 ? 4 : 8;
  std::string s;
  size_t used = 0;
  for (const auto& w : words_of(name)) {
    if (level < 3 && filler(w)) continue;
    if (level == 0 && used == 3) break;
    s += (used++ ? " " : "") + w.substr(0, letters);
  }
  return s.empty() ? name : s;
}

}  // namespace

std::string abbreviate(const std::string& activity) { return label_at(activity, 0); }

std::map<std::string, std::string> unique_labels(const std::vector<std::string>& activities) {
  std::map<std::string, int> level;
  std::map<std::string, std::string> label;
  for (const auto& a : activities) label[a] = label_at(a, level[a] = 0);
  // Names sharing a label take the next level; names are unique, so level 4 always separates.
  for (bool changed = true; changed;) {
    changed = false;
    std::map<std::string, int> uses;
    for (const auto& [a, l] : label) ++uses[l];
    for (auto& [a, l] : label)
      if (uses[l] > 1 && level[a] < 4) {
        l = label_at(a, ++level[a]);
        changed = true;
      }
  }
  // A label that is another activity's full name (possible only at level 4): number it.
  std::map<std::string, int> seen;
  for (const auto& a : activities) {
    const int k = ++seen[label[a]];
    if (k > 1) label[a] += " " + std::to_string(k);
  }
  return label;
}

std::string activity_color(size_t index) {
  static const char* const kTen[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd",
                                     "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
  if (index < std::size(kTen)) return kTen[index];
  // Golden-ratio steps around the hue circle, at a lightness that reads on white.
  const double h = std::fmod(static_cast<double>(index) * 0.6180339887, 1.0) * 6;
  const double s = 0.65, l = 0.45, c = (1 - std::abs(2 * l - 1)) * s;
  const double x = c * (1 - std::abs(std::fmod(h, 2) - 1)), m = l - c / 2;
  double rgb[3] = {0, 0, 0};
  const int sector = static_cast<int>(h);
  const int big[] = {0, 1, 1, 2, 2, 0}, small[] = {1, 0, 2, 1, 0, 2};
  rgb[big[sector]] = c;
  rgb[small[sector]] = x;
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", static_cast<int>(std::lround((rgb[0] + m) * 255)),
                static_cast<int>(std::lround((rgb[1] + m) * 255)),
                static_cast<int>(std::lround((rgb[2] + m) * 255)));
  return buf;
}

int similarity_digits(const SimilarityMatrix& m) {
  double lo = INFINITY, hi = -INFINITY;
  for (size_t r = 0; r < m.values.size(); ++r)
    for (size_t c = 0; c < m.values[r].size(); ++c)
      if (r != c && !std::isnan(m.values[r][c])) {
        lo = std::min(lo, m.values[r][c]);
        hi = std::max(hi, m.values[r][c]);
      }
  if (!(hi > lo)) return 2;  // one value (or none): nothing to tell apart
  const double digits = 1 + std::ceil(-std::log10(hi - lo));
  return static_cast<int>(std::clamp(digits, 2.0, 5.0));
}

bool interval_excludes(const stats::Estimate& e, double value) {
  if (std::isnan(e.low) || std::isnan(e.high)) return false;
  return (e.low > value && e.high > value) || (e.low < value && e.high < value);
}

std::vector<std::string> FigureLayout::ordered(const std::vector<std::string>& names) const {
  auto position = [&](const std::string& n) {
    return static_cast<size_t>(std::find(order.begin(), order.end(), n) - order.begin());
  };
  std::vector<std::string> out = names;
  std::stable_sort(out.begin(), out.end(),
                   [&](const auto& x, const auto& y) { return position(x) < position(y); });
  return out;
}

FigureLayout figure_layout(const Analysis& a, const StudyData& data) {
  FigureLayout l;
  std::set<std::string> seen;
  auto add = [&](const std::string& n) {
    if (seen.insert(n).second) l.activities.push_back(n);
  };
  if (!data.similarity.empty())
    for (const auto& n : data.similarity[0].activities) add(n);
  for (const auto& s : a.scratch) add(s.activity);
  for (const auto& n : a.sources) add(n);
  for (const auto& n : a.targets) add(n);
  l.order = l.activities;
  if (l.activities.size() > kClusterAbove && !data.similarity.empty()) {
    const SimilarityMatrix& sim = data.similarity[0];
    l.order.clear();
    for (size_t i : cluster_order(sim.values)) l.order.push_back(sim.activities[i]);
    for (const auto& n : l.activities)  // named by the runs but absent from the matrix
      if (std::find(l.order.begin(), l.order.end(), n) == l.order.end()) l.order.push_back(n);
    l.clustered = true;
  }
  l.label = unique_labels(l.activities);
  for (size_t i = 0; i < l.activities.size(); ++i) l.color[l.activities[i]] = activity_color(i);
  return l;
}

}  // namespace lithe::study
