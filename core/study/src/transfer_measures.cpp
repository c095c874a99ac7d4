#include "transfer_measures.h"

#include <algorithm>
#include <cstddef>

namespace lithe::study::detail {

using stats::Estimate;
using stats::Groups;

double mean_difference(const Groups& g) { return stats::mean(g[0]) - stats::mean(g[1]); }

double mean_ratio(const Groups& g) {
  const double denominator = stats::mean(g[1]);
  return denominator > 0 ? stats::mean(g[0]) / denominator : stats::kNaN;
}

RunFigures figures_of(const std::vector<const Curve*>& runs, uint64_t window,
                      const AnalysisOptions& opt) {
  RunFigures f;
  const size_t h = std::min<uint64_t>(opt.head_episodes, window);
  for (const Curve* c : runs) {
    if (c->reward.size() < window) {
      ++f.too_short;
      continue;
    }
    double area = 0;
    for (size_t e = 0; e < window; ++e) area += c->reward[e] - opt.reward_floor;
    const double head = stats::mean(
        std::vector<double>(c->reward.begin(), c->reward.begin() + static_cast<std::ptrdiff_t>(h)));
    const double tail =
        stats::mean(std::vector<double>(c->reward.begin() + static_cast<std::ptrdiff_t>(window - h),
                                        c->reward.begin() + static_cast<std::ptrdiff_t>(window)));
    f.runs.push_back(c);
    f.area.push_back(area);
    f.head.push_back(head);
    f.tail.push_back(tail);
    f.drop.push_back(head - tail);
  }
  return f;
}

namespace {

// The ratio of the areas under the learning curves over the window, transfer / scratch.
Estimate transfer_ratio(const PairRuns& p, const stats::BootstrapOptions& stream) {
  return stats::bootstrap({p.transfer.area, p.scratch.area}, mean_ratio, stream);
}

// The mean reward over the window's last head_episodes, transfer minus scratch.
Estimate final_gain(const PairRuns& p, const stats::BootstrapOptions& stream) {
  return stats::bootstrap({p.transfer.tail, p.scratch.tail}, mean_difference, stream);
}

// The drop from the window's first to its last head_episodes, transfer minus scratch.
Estimate forgetting(const PairRuns& p, const stats::BootstrapOptions& stream) {
  return stats::bootstrap({p.transfer.drop, p.scratch.drop}, mean_difference, stream);
}

// The mean reward over the first head_episodes, transfer minus scratch.
Estimate jump_start(const PairRuns& p, const stats::BootstrapOptions& stream) {
  return stats::bootstrap({p.transfer.head, p.scratch.head}, mean_difference, stream);
}

}  // namespace

const std::vector<TransferMeasure>& transfer_measures() {
  static const std::vector<TransferMeasure> measures{
      {"ratio", transfer_ratio, &VariantMeasures::ratio, nullptr},
      {"gain", final_gain, &VariantMeasures::final_gain, nullptr},
      {"forget", forgetting, &VariantMeasures::forgetting, nullptr},
      {"jump", jump_start, nullptr, &VariantMeasures::jump_start},
  };
  return measures;
}

}  // namespace lithe::study::detail
