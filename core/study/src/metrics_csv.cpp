#include "lithe/study/metrics_csv.h"

#include <algorithm>
#include <fstream>
#include <map>

#include "csv_number.h"

namespace lithe::study {

namespace fs = std::filesystem;

MetricsCsv::MetricsCsv(fs::path path) : path_(std::move(path)) {}

void MetricsCsv::add(const std::vector<Metric>& metrics) {
  std::map<std::string, double> row;
  std::vector<std::string> added;  // keys the header lacks, in the order they came
  for (const auto& m : metrics) {
    row[m.key] = m.value;
    if (std::find(keys_.begin(), keys_.end(), m.key) == keys_.end() &&
        std::find(added.begin(), added.end(), m.key) == added.end())
      added.push_back(m.key);
  }
  if (!added.empty() || !out_) {
    // A new column: the rows so far are read back from the file (not kept in memory), given an
    // empty cell for each new key, and the file replaced whole with the wider header, so that a
    // run killed meanwhile leaves the old file or the new one, never a part.
    std::string text;
    for (size_t k = 0; k < keys_.size() + added.size(); ++k)
      text += (k ? "," : "") + (k < keys_.size() ? keys_[k] : added[k - keys_.size()]);
    text += "\n";
    if (out_) {
      std::ifstream in(path_);
      std::string line;
      std::getline(in, line);  // the old header
      const std::string pad(added.size(), ',');
      while (std::getline(in, line)) text += line + pad + "\n";
    }
    host::write_file_atomic(path_, text);
    // The old file's descriptor now names a replaced file: its rows are in the new one.
    out_ = std::make_unique<host::AppendFile>(path_, host::AppendFile::Mode::extend);
    keys_.insert(keys_.end(), added.begin(), added.end());
    ++rewrites_;
  }
  std::string line;
  for (size_t k = 0; k < keys_.size(); ++k) {
    auto it = row.find(keys_[k]);
    if (k) line += ",";
    if (it != row.end()) line += detail::csv_number(it->second);
  }
  out_->append(line + "\n");
}

void MetricsCsv::close() {
  if (out_) out_->close();
}

}  // namespace lithe::study
