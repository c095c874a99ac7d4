// A learner's per-update metrics (SB3's keys: "train/approx_kl", ...) as a CSV file, one row per
// update, columns in the order the keys first appeared, as SB3's CSV logger writes them.
// Rows are appended as they come (written through, constant memory); only when a key appears
// that the header lacks is the file rewritten, from disk, with the new column (empty in the
// rows before it), and replaced whole (host::write_file_atomic): a killed run leaves the file
// as it was before the new key or after, never a part of it. Numbers as in episodes.csv.
#ifndef LITHE_STUDY_METRICS_CSV_H_
#define LITHE_STUDY_METRICS_CSV_H_

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "lithe/host/files.h"
#include "lithe/sdk/types.h"

namespace lithe::study {

class MetricsCsv {
 public:
  explicit MetricsCsv(std::filesystem::path path);
  // One update's row. Throws host::WriteError when the file cannot be written.
  void add(const std::vector<Metric>& metrics);
  void close();
  // Whole-file writes so far (the first header, then one per new key): for tests.
  size_t rewrites() const { return rewrites_; }

 private:
  std::filesystem::path path_;
  std::vector<std::string> keys_;
  std::unique_ptr<host::AppendFile> out_;
  size_t rewrites_ = 0;
};

}  // namespace lithe::study

#endif  // LITHE_STUDY_METRICS_CSV_H_
