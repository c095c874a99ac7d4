// Records a run as it trains (run.h's layout): each episode written through to episodes.csv,
// each update's metrics to progress.csv, and a progress line now and then.
#ifndef LITHE_STUDY_SRC_RECORDER_H_
#define LITHE_STUDY_SRC_RECORDER_H_

#include <algorithm>
#include <array>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "csv_number.h"
#include "lithe/host/files.h"
#include "lithe/sdk/encoder_cache.h"
#include "lithe/sdk/learner.h"
#include "lithe/study/executor.h"
#include "lithe/study/metrics_csv.h"
#include "run_files.h"

namespace lithe::study::detail {

// Writes each episode as it finishes and prints progress now and then. Memory is constant:
// the episodes live in the file, the progress line needs only the last few rewards.
class Recorder : public TrainCallbacks {
 public:
  Recorder(const std::filesystem::path& csv, std::string label, uint64_t budget_episodes,
           bool progress, const CachedEncoder* cache)
      : out_(csv),
        metrics_(csv.parent_path() / "progress.csv"),
        label_(std::move(label)),
        budget_(budget_episodes),
        progress_(progress),
        cache_(cache),
        last_print_(std::chrono::steady_clock::now()) {
    out_.append(std::string(kEpisodesHeader) + "\n");
  }

  bool on_episode(const EpisodeSummary& e) override {
    // Written through at once: a killed study keeps every finished episode.
    out_.append(std::to_string(e.episode) + "," + std::to_string(e.total_steps) + "," +
                detail::csv_number(e.reward) + "," + std::to_string(e.length) + "," +
                (e.success ? "1" : "0") + "," + (e.truncated ? "1" : "0") + "," +
                std::to_string(e.invalid_actions) + "," + std::to_string(e.subgoals_satisfied) +
                "," + std::to_string(e.subgoals_total) + "\n");
    recent_[episodes_ % kWindow] = e.reward;
    ++episodes_;
    total_steps_ = e.total_steps;
    auto now = std::chrono::steady_clock::now();
    if (progress_ && now - last_print_ > std::chrono::seconds(2)) {
      last_print_ = now;
      print(false);
    }
    // Ctrl-C: the learner stops at this episode's end; the run is then incomplete.
    if (stop_requested()) stopped_ = true;
    return !stopped_;
  }

  bool stopped() const { return stopped_; }
  uint64_t episodes() const { return episodes_; }

  // Syncs and closes the files; throws WriteError when they could not be written completely.
  void close() {
    out_.close();
    metrics_.close();
  }

  // Every update's metrics (SB3's keys) to progress.csv beside episodes.csv, with the encoder
  // cache's counters (issue 11: its hit rate in the metrics).
  void on_update(const std::vector<Metric>& metrics) override {
    if (!cache_) return metrics_.add(metrics);
    std::vector<Metric> row = metrics;
    const CachedEncoder::Stats c = cache_->stats();
    row.push_back({"encoder/cache_hits", static_cast<double>(c.hits)});
    row.push_back({"encoder/cache_misses", static_cast<double>(c.misses)});
    row.push_back({"encoder/cache_hit_rate", c.hit_rate()});
    metrics_.add(row);
  }

  void print(bool final) const {
    if (!progress_ || episodes_ == 0) return;
    const size_t window = static_cast<size_t>(std::min<uint64_t>(episodes_, kWindow));
    double recent = 0;
    for (size_t i = 0; i < window; ++i) recent += recent_[i];
    std::ostringstream os;
    os << "  " << label_ << ": episode " << episodes_;
    if (budget_) os << "/" << budget_;
    os << ", " << total_steps_ << " steps, mean reward (last " << window << ") " << std::fixed
       << std::setprecision(1) << recent / static_cast<double>(window) << std::defaultfloat
       << (final ? " done" : "");
    progress_note(os.str());
  }

 private:
  static constexpr size_t kWindow = 20;
  host::AppendFile out_;
  MetricsCsv metrics_;
  std::string label_;
  uint64_t budget_;
  bool progress_;
  const CachedEncoder* cache_;
  bool stopped_ = false;
  std::chrono::steady_clock::time_point last_print_;
  std::array<double, kWindow> recent_{};
  uint64_t episodes_ = 0, total_steps_ = 0;
};

}  // namespace lithe::study::detail

#endif  // LITHE_STUDY_SRC_RECORDER_H_
