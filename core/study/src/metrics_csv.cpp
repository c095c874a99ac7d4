#include "lithe/study/metrics_csv.h"

#include <algorithm>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>

namespace lithe::study {

namespace fs = std::filesystem;

namespace {
std::string format_value(double v) {
  std::ostringstream os;
  os << std::setprecision(10) << v;
  return os.str();
}
}  // namespace

MetricsCsv::MetricsCsv(fs::path path) : path_(std::move(path)) {}

void MetricsCsv::add(const std::vector<Metric>& metrics) {
  const size_t before = keys_.size();
  std::map<std::string, double> row;
  for (const auto& m : metrics) {
    row[m.key] = m.value;
    if (std::find(keys_.begin(), keys_.end(), m.key) == keys_.end()) keys_.push_back(m.key);
  }
  if (keys_.size() != before || !out_) {
    // A new column: the rows so far are read back from the file (not kept in memory), given an
    // empty cell for each new key, and the file written again with the wider header.
    std::string text;
    for (size_t k = 0; k < keys_.size(); ++k) text += (k ? "," : "") + keys_[k];
    text += "\n";
    if (out_) {
      out_->close();
      out_.reset();
      std::ifstream in(path_);
      std::string line;
      std::getline(in, line);  // the old header
      const std::string pad(keys_.size() - before, ',');
      while (std::getline(in, line)) text += line + pad + "\n";
    }
    out_ = std::make_unique<host::AppendFile>(path_);
    out_->append(text);
    ++rewrites_;
  }
  std::string line;
  for (size_t k = 0; k < keys_.size(); ++k) {
    auto it = row.find(keys_[k]);
    if (k) line += ",";
    if (it != row.end()) line += format_value(it->second);
  }
  out_->append(line + "\n");
}

void MetricsCsv::close() {
  if (out_) out_->close();
}

}  // namespace lithe::study
