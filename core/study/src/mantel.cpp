#include "mantel.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "parallel.h"

namespace lithe::study::detail {

namespace {

constexpr uint64_t kChunk = 128;  // permutations per stream: the unit of parallel work

// Spearman's rho of the similarity under a relabelling against fixed value ranks, in
// O(labels^2 + cells): the similarity entries are sorted once, and a permutation only marks
// which entries its cells land on; walking the sorted entries ranks them (ties averaged).
class RankCorrelator {
 public:
  RankCorrelator(const std::vector<std::vector<double>>& sim, const std::vector<MatrixCell>& cells)
      : n_(sim.size()), cells_(cells) {
    for (size_t r = 0; r < n_; ++r)
      for (size_t c = 0; c < n_; ++c) values_.push_back(sim[r][c]);
    order_.resize(values_.size());
    std::iota(order_.begin(), order_.end(), 0);
    std::stable_sort(order_.begin(), order_.end(),
                     [&](size_t a, size_t b) { return values_[a] < values_[b]; });
    std::vector<double> y(cells.size());
    for (size_t i = 0; i < cells.size(); ++i) y[i] = cells[i].value;
    centred_ = stats::average_ranks(y);
    const double mean = (static_cast<double>(cells.size()) + 1) / 2;
    for (double& r : centred_) {
      r -= mean;
      syy_ += r * r;
    }
  }

  // Each worker's scratch space.
  struct Scratch {
    std::vector<int64_t> owner;  // entry -> cell landing on it, -1: none
    std::vector<double> rank;    // per cell
  };
  Scratch scratch() const { return {std::vector<int64_t>(values_.size(), -1), {}}; }

  double rho(const std::vector<size_t>& label, Scratch& s) const {
    const size_t m = cells_.size();
    for (size_t i = 0; i < m; ++i)
      s.owner[label[cells_[i].row] * n_ + label[cells_[i].col]] = static_cast<int64_t>(i);
    s.rank.assign(m, 0);
    double next = 1;  // the lowest rank not yet given
    std::vector<size_t> tied;
    for (size_t k = 0; k < order_.size();) {
      size_t end = k;
      tied.clear();
      while (end < order_.size() && values_[order_[end]] == values_[order_[k]]) {
        if (s.owner[order_[end]] >= 0) tied.push_back(static_cast<size_t>(s.owner[order_[end]]));
        ++end;
      }
      const double r = next + (static_cast<double>(tied.size()) - 1) / 2;
      for (size_t i : tied) s.rank[i] = r;
      next += static_cast<double>(tied.size());
      k = end;
    }
    const double mean = (static_cast<double>(m) + 1) / 2;
    double sxy = 0, sxx = 0;
    for (size_t i = 0; i < m; ++i) {
      const double x = s.rank[i] - mean;
      sxy += x * centred_[i];
      sxx += x * x;
    }
    for (const auto& c : cells_) s.owner[label[c.row] * n_ + label[c.col]] = -1;
    if (sxx <= 0 || syy_ <= 0) return stats::kNaN;
    return sxy / std::sqrt(sxx * syy_);
  }

 private:
  size_t n_;
  const std::vector<MatrixCell>& cells_;
  std::vector<double> values_;
  std::vector<size_t> order_;
  std::vector<double> centred_;  // the values' ranks minus their mean
  double syy_ = 0;
};

}  // namespace

MantelResult mantel_spearman(const std::vector<std::vector<double>>& similarity,
                             const std::vector<MatrixCell>& cells, uint64_t permutations,
                             uint64_t seed, int threads) {
  MantelResult out;
  out.test.permutations = permutations;
  out.test.seed = seed;
  out.test.labels = similarity.size();
  if (cells.size() < 3) return out;
  const RankCorrelator correlator(similarity, cells);
  std::vector<size_t> identity(similarity.size());
  std::iota(identity.begin(), identity.end(), 0);
  auto s = correlator.scratch();
  out.rho = correlator.rho(identity, s);
  if (std::isnan(out.rho) || permutations == 0) return out;
  // Ties with the observed value count as at least as extreme (a tolerance for rounding).
  const double tolerance = 1e-12;
  const uint64_t chunks = (permutations + kChunk - 1) / kChunk;
  std::vector<uint64_t> greater(chunks, 0), extreme(chunks, 0);
  parallel_for(chunks, threads, [&](size_t chunk) {
    stats::Rng rng(stats::Rng(seed ^ (0x9E3779B97F4A7C15ULL * (chunk + 1))).next());
    auto scratch = correlator.scratch();
    std::vector<size_t> label(identity.size());
    const uint64_t first = chunk * kChunk, last = std::min(permutations, first + kChunk);
    for (uint64_t p = first; p < last; ++p) {
      label = identity;
      for (size_t i = label.size(); i > 1; --i) std::swap(label[i - 1], label[rng.below(i)]);
      const double r = correlator.rho(label, scratch);
      if (std::isnan(r)) continue;
      if (r >= out.rho - tolerance) ++greater[chunk];
      if (std::abs(r) >= std::abs(out.rho) - tolerance) ++extreme[chunk];
    }
  });
  const double total = static_cast<double>(permutations) + 1;
  out.test.p_greater =
      (1 + static_cast<double>(std::accumulate(greater.begin(), greater.end(), uint64_t{0}))) /
      total;
  out.test.p_two_sided =
      (1 + static_cast<double>(std::accumulate(extreme.begin(), extreme.end(), uint64_t{0}))) /
      total;
  return out;
}

}  // namespace lithe::study::detail
