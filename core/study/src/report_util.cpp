#include "report_util.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "lithe/host/files.h"
#include "lithe/sdk/error.h"
#include "lithe/study/report.h"

namespace lithe::study {

namespace fs = std::filesystem;
using stats::Estimate;

namespace detail {

nlohmann::ordered_json json_number(double v) {
  return std::isnan(v) ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(v);
}

double json_real(const nlohmann::json& v) { return v.is_number() ? v.get<double>() : stats::kNaN; }

nlohmann::ordered_json estimate_json(const Estimate& e) {
  return {{"mean", json_number(e.value)},
          {"ci_low", json_number(e.low)},
          {"ci_high", json_number(e.high)}};
}

Estimate estimate_of(const nlohmann::json& j) {
  auto at = [&j](const char* key) {
    return j.is_object() && j.contains(key) ? json_real(j[key]) : stats::kNaN;
  };
  return {at("mean"), at("ci_low"), at("ci_high")};
}

void write_atomically(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  host::write_file_atomic(path, text);
}

std::string file_stem(const std::string& stem) {
  constexpr size_t kMax = 120, kDigits = 16;
  if (stem.size() <= kMax) return stem;
  const std::string sum = host::checksum_text(stem);  // "sha256:<hex>"
  return stem.substr(0, kMax - kDigits - 1) + "~" + sum.substr(sum.size() - 64, kDigits);
}

std::string number(double v) {
  if (std::isnan(v)) return "";
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string fixed(double v, int digits) {
  if (std::isnan(v)) return "–";
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

std::string with_interval(const Estimate& e, int digits) {
  if (std::isnan(e.value)) return "–";
  std::string s = fixed(e.value, digits);
  if (!std::isnan(e.low)) s += " [" + fixed(e.low, digits) + ", " + fixed(e.high, digits) + "]";
  return s;
}

std::string short_name(const std::string& activity) {
  for (const auto& p : paper_table1())
    if (activity == p.activity) return p.short_name;
  return activity;
}

Band curve_band(const StudyData& data, Phase study, const std::string& source,
                const std::string& target, const std::string& variant, size_t smoothing) {
  std::vector<std::vector<double>> smoothed;
  for (const Curve& c : data.curves) {
    if (c.study != study || c.source != source || c.target != target || c.variant != variant ||
        c.reward.empty())
      continue;
    std::vector<double> s(c.reward.size());
    double sum = 0;
    for (size_t e = 0; e < c.reward.size(); ++e) {
      sum += c.reward[e];
      if (e >= smoothing) sum -= c.reward[e - smoothing];
      s[e] = sum / static_cast<double>(std::min(e + 1, smoothing));
    }
    smoothed.push_back(std::move(s));
  }
  Band b;
  if (smoothed.empty()) return b;
  size_t n = smoothed[0].size();
  for (const auto& s : smoothed) n = std::min(n, s.size());
  for (size_t e = 0; e < n; ++e) {
    double sum = 0, lo = INFINITY, hi = -INFINITY;
    for (const auto& s : smoothed) {
      sum += s[e];
      lo = std::min(lo, s[e]);
      hi = std::max(hi, s[e]);
    }
    b.mean.push_back(sum / static_cast<double>(smoothed.size()));
    b.low.push_back(lo);
    b.high.push_back(hi);
  }
  return b;
}

}  // namespace detail

}  // namespace lithe::study
