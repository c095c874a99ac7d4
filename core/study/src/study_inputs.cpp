// The study's input files (report.h): curves.csv, similarity/<encoder>.csv and failures.csv,
// written from a study's data and read back, and a scratch study's runs/ read as curves.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string_view>
#include <tuple>

#include "folder_spec.h"
#include "lithe/host/files.h"
#include "lithe/host/yaml_params.h"
#include "lithe/sdk/error.h"
#include "lithe/study/report.h"
#include "references.h"
#include "report_util.h"

namespace lithe::study {

namespace fs = std::filesystem;
using namespace detail;

namespace {

// --- CSV -------------------------------------------------------------------------------------

// Names in these files are activity, variant and encoder names: refuse what would need quoting.
const std::string& csv_name(const std::string& s, const char* what) {
  if (s.find_first_of(",\"\n\r") != std::string::npos)
    throw InvalidArgument(std::string(what) + " '" + s + "' contains a comma, quote or newline");
  return s;
}

// A field as a number; `where` (called only on failure) names the file, line and column.
template <typename T, typename Where>
T parse_field(std::string_view s, const char* expected, const Where& where) {
  T v{};
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || s.empty())
    throw InvalidArgument(where() + ": expected " + expected + ", found '" + std::string(s) + "'");
  return v;
}

// One row of a CSV file: its fields as views into the file's text, valid while it is scanned.
struct CsvRow {
  const fs::path& file;
  const std::vector<std::string>& header;
  size_t line = 0;  // 1-based
  std::vector<std::string_view> fields;

  std::string where(size_t col) const {
    return file.string() + ":" + std::to_string(line) + ": column '" + header[col] + "'";
  }
  double real(size_t col) const {
    return parse_field<double>(fields[col], "a number", [&] { return where(col); });
  }
  uint64_t integer(size_t col) const {
    return parse_field<uint64_t>(fields[col], "a non-negative integer", [&] { return where(col); });
  }
};

// The fields of `line`, split at commas; with `limit` > 0 the last of `limit` fields takes the
// rest of the line (free text with commas).
void split_fields(std::string_view line, size_t limit, std::vector<std::string_view>& f) {
  f.clear();
  size_t start = 0;
  while (true) {
    const size_t comma = f.size() + 1 == limit ? std::string_view::npos : line.find(',', start);
    f.push_back(line.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
}

// Reads `file` (header first, checked against `expected_header` unless that is empty) and hands
// each non-empty row to `row` in turn, without keeping them: a study's curves.csv has millions.
// `rest_last`: the last column takes the rest of the line. Returns the header.
std::vector<std::string> scan_csv(const fs::path& file,
                                  const std::vector<std::string>& expected_header, bool rest_last,
                                  const std::function<void(const CsvRow&)>& row) {
  const std::string text = host::read_text(file);
  std::vector<std::string> header;
  CsvRow r{file, header, 0, {}};
  for (size_t at = 0; at < text.size();) {
    const size_t end = std::min(text.find('\n', at), text.size());
    std::string_view line(text.data() + at, end - at);
    at = end + 1;
    ++r.line;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (r.line == 1) {
      split_fields(line, 0, r.fields);
      header.assign(r.fields.begin(), r.fields.end());
      if (!expected_header.empty() && header != expected_header) {
        std::string want;
        for (const auto& h : expected_header) want += (want.empty() ? "" : ",") + h;
        throw InvalidArgument(file.string() + ":1: expected the header '" + want + "', found '" +
                              std::string(line) + "'");
      }
      continue;
    }
    if (line.empty()) continue;
    split_fields(line, rest_last ? header.size() : 0, r.fields);
    if (r.fields.size() != header.size())
      throw InvalidArgument(file.string() + ":" + std::to_string(r.line) + ": expected " +
                            std::to_string(header.size()) + " fields, found " +
                            std::to_string(r.fields.size()));
    row(r);
  }
  if (r.line == 0) throw InvalidArgument(file.string() + ": empty file (expected a header line)");
  return header;
}

// A small CSV file's rows kept as text.
struct CsvReader {
  fs::path file;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<size_t> lines;  // 1-based line of each row

  static CsvReader read(const fs::path& file, const std::vector<std::string>& expected_header,
                        bool rest_last = false) {
    CsvReader r;
    r.file = file;
    r.header = scan_csv(file, expected_header, rest_last, [&](const CsvRow& row) {
      r.rows.emplace_back(row.fields.begin(), row.fields.end());
      r.lines.push_back(row.line);
    });
    return r;
  }

  std::string where(size_t row, size_t col) const {
    return file.string() + ":" + std::to_string(lines[row]) + ": column '" + header[col] + "'";
  }
  double real(size_t row, size_t col) const {
    return parse_field<double>(rows[row][col], "a number", [&] { return where(row, col); });
  }
  uint64_t integer(size_t row, size_t col) const {
    return parse_field<uint64_t>(rows[row][col], "a non-negative integer",
                                 [&] { return where(row, col); });
  }
};

const std::vector<std::string> kCurvesHeader{"study",   "source", "target", "variant", "run",
                                             "episode", "reward", "steps",  "success"};
const std::vector<std::string> kSimilarityHeader{"encoder", "source", "target", "similarity"};
const std::vector<std::string> kFailuresHeader{"study",   "source", "target",
                                               "variant", "run",    "reason"};

}  // namespace

// --- inputs ----------------------------------------------------------------------------------

void write_inputs(const fs::path& dir, const StudyData& data) {
  std::string curves = "study,source,target,variant,run,episode,reward,steps,success\n";
  for (const Curve& c : data.curves) {
    const std::string prefix = csv_name(name(c.study), "study") + "," +
                               csv_name(c.source, "source") + "," + csv_name(c.target, "target") +
                               "," + csv_name(c.variant, "variant") + "," + std::to_string(c.run) +
                               ",";
    for (size_t e = 0; e < c.reward.size(); ++e)
      curves += prefix + std::to_string(e + 1) + "," + number(c.reward[e]) + "," +
                (e < c.steps.size() ? std::to_string(c.steps[e]) : "") + "," +
                (e < c.success.size() ? std::to_string(c.success[e]) : "") + "\n";
  }
  write_atomically(dir / "curves.csv", curves);

  std::string sim = "encoder,source,target,similarity\n";
  for (const auto& m : data.similarity)
    for (size_t r = 0; r < m.activities.size(); ++r)
      for (size_t c = 0; c < m.activities.size(); ++c)
        sim += csv_name(m.encoder, "encoder") + "," + csv_name(m.activities[r], "activity") + "," +
               m.activities[c] + "," + number(m.values[r][c]) + "\n";
  if (!data.similarity.empty())
    write_atomically(dir / "similarity.csv", sim);
  else
    fs::remove(dir / "similarity.csv");  // an earlier attempt's

  std::string failures = "study,source,target,variant,run,reason\n";
  for (const auto& f : data.failures) {
    std::string reason = f.reason;
    std::replace(reason.begin(), reason.end(), '\n', ' ');
    std::replace(reason.begin(), reason.end(), '\r', ' ');
    failures += name(f.study) + "," + f.source + "," + f.target + "," + f.variant + "," +
                std::to_string(f.run) + "," + reason + "\n";
  }
  if (!data.failures.empty())
    write_atomically(dir / "failures.csv", failures);
  else
    fs::remove(dir / "failures.csv");  // an earlier attempt's: those runs are done now
  write_references(dir, data.references);
}

StudyData read_scratch_runs(const fs::path& dir) {
  StudyData d;
  // Activities in the spec's order when the resolved spec says it, else by name.
  std::vector<std::string> activities;
  if (fs::exists(dir / "spec.yaml")) {
    try {
      const YAML::Node spec = host::load_yaml_file((dir / "spec.yaml").string()).root;
      for (const auto& a : spec["activities"])
        if (a["activity"]) activities.push_back(a["activity"].as<std::string>());
    } catch (const std::exception&) {  // lithe::Error (limits) or YAML::Exception
      activities.clear();              // the folders alone still say which runs exist
    }
  }
  std::vector<std::string> found;
  for (const auto& e : fs::directory_iterator(dir / "runs"))
    if (e.is_directory()) found.push_back(e.path().filename().string());
  std::sort(found.begin(), found.end());
  for (const auto& f : found)
    if (std::find(activities.begin(), activities.end(), f) == activities.end())
      activities.push_back(f);
  for (const auto& a : activities) {
    std::vector<std::pair<uint64_t, fs::path>> runs;
    if (!fs::is_directory(dir / "runs" / a)) continue;
    for (const auto& e : fs::directory_iterator(dir / "runs" / a)) {
      const std::string n = e.path().filename().string();
      uint64_t k = 0;
      auto [p, ec] =
          std::from_chars(n.data() + std::min<size_t>(4, n.size()), n.data() + n.size(), k);
      if (n.rfind("run_", 0) == 0 && ec == std::errc() && p == n.data() + n.size())
        runs.emplace_back(k, e.path());
    }
    std::sort(runs.begin(), runs.end());
    for (const auto& entry : runs) {
      // Not a structured binding: clang before 16 cannot capture one in a lambda (the clang
      // preset).
      const uint64_t k = entry.first;
      const fs::path& run = entry.second;
      if (!fs::exists(run / "result.json")) {
        std::string reason =
            fs::exists(run / "error.txt") ? host::read_text(run / "error.txt") : "unfinished";
        while (!reason.empty() && (reason.back() == '\n' || reason.back() == '\r'))
          reason.pop_back();
        d.failures.push_back({Phase::scratch, "", a, kScratchVariant, k, reason});
        continue;
      }
      const CsvReader er = CsvReader::read(run / "episodes.csv", {});
      auto column = [&](const std::string& name) {
        auto it = std::find(er.header.begin(), er.header.end(), name);
        if (it == er.header.end())
          throw InvalidArgument((run / "episodes.csv").string() + ":1: no column '" + name + "'");
        return static_cast<size_t>(it - er.header.begin());
      };
      const size_t reward = column("reward"), steps = column("total_steps"),
                   success = column("success");
      Curve c{Phase::scratch, "", a, kScratchVariant, k, {}, {}};
      for (size_t i = 0; i < er.rows.size(); ++i) {
        c.reward.push_back(er.real(i, reward));
        c.steps.push_back(er.integer(i, steps));
        c.success.push_back(er.integer(i, success) != 0 ? 1 : 0);
      }
      d.curves.push_back(std::move(c));
    }
  }
  return d;
}

namespace {

// A folder without curves.csv: a scratch study's runs are read back; a transfer study's
// (baseline/, transfer/) need the plan's source choices, which lithe run makes.
StudyData read_folder_without_curves(const fs::path& dir) {
  const detail::FolderSpec spec = detail::read_folder_spec(dir);
  const bool scratch = spec.file.empty()
                           ? !fs::exists(dir / "baseline") && !fs::exists(dir / "transfer")
                           : spec.study == "scratch";
  if (!scratch)
    throw InvalidArgument(
        dir.string() + ": no curves.csv, and this is a " +
        (spec.study.empty() ? std::string("transfer") : spec.study) +
        " study, whose runs only lithe run reads back: run the study's `lithe run SPEC --out " +
        dir.string() +
        "` again to write curves.csv and the analysis from them (finished runs "
        "are reused)");
  if (fs::is_directory(dir / "runs")) return read_scratch_runs(dir);
  throw InvalidArgument(dir.string() +
                        ": no curves.csv and no runs/ here (is this a study's output folder?)");
}

// The curve a row of curves.csv belongs to: its five key fields, a new curve when first seen.
class CurveIndex {
 public:
  explicit CurveIndex(StudyData& d) : d_(d) {}
  Curve& of(const CsvRow& row, uint64_t run) {
    // A curve's rows are consecutive in the files lithe writes: one lookup per curve.
    const auto& f = row.fields;
    if (last_ < d_.curves.size() && run == last_run_ && f[0] == key_[0] && f[1] == key_[1] &&
        f[2] == key_[2] && f[3] == key_[3])
      return d_.curves[last_];
    for (size_t k = 0; k < 4; ++k) key_[k].assign(f[k]);
    last_run_ = run;
    const auto key = std::make_tuple(key_[0], key_[1], key_[2], key_[3], run);
    auto it = at_.find(key);
    if (it == at_.end()) {
      const std::optional<Phase> study = phase(key_[0]);
      if (!study)
        throw InvalidArgument(row.where(0) + ": curve of unknown study '" + key_[0] +
                              "' (valid: scratch, transfer)");
      it = at_.emplace(key, d_.curves.size()).first;
      d_.curves.push_back(Curve{*study, key_[1], key_[2], key_[3], run, {}, {}});
    }
    last_ = it->second;
    return d_.curves[last_];
  }

 private:
  StudyData& d_;
  std::map<std::tuple<std::string, std::string, std::string, std::string, uint64_t>, size_t> at_;
  std::string key_[4];
  uint64_t last_run_ = 0;
  size_t last_ = SIZE_MAX;
};

void read_curves(const fs::path& curves_file, StudyData& d) {
  // Without the success column: a curves.csv an older lithe wrote (no success measures).
  const std::vector<std::string> older(kCurvesHeader.begin(), kCurvesHeader.end() - 1);
  bool checked = false, has_success = false;
  auto check = [&](const std::vector<std::string>& header) {
    if (header != kCurvesHeader && header != older) {
      std::string want;
      for (const auto& h : kCurvesHeader) want += (want.empty() ? "" : ",") + h;
      throw InvalidArgument(curves_file.string() + ":1: expected the header '" + want +
                            "' (or without success)");
    }
    has_success = header == kCurvesHeader;
    checked = true;
  };
  CurveIndex index(d);
  const std::vector<std::string> header = scan_csv(curves_file, {}, false, [&](const CsvRow& row) {
    if (!checked) check(row.header);
    const uint64_t run = row.integer(4), episode = row.integer(5);
    Curve& c = index.of(row, run);
    if (episode != c.reward.size() + 1)
      throw InvalidArgument(row.where(5) + ": expected episode " +
                            std::to_string(c.reward.size() + 1) + " of this run, found " +
                            std::to_string(episode));
    c.reward.push_back(row.real(6));
    c.steps.push_back(row.fields[7].empty() ? 0 : row.integer(7));
    if (has_success && !row.fields[8].empty()) c.success.push_back(row.integer(8) != 0 ? 1 : 0);
  });
  if (!checked) check(header);  // a file of no rows
}

void read_similarity(const fs::path& sim_file, StudyData& d) {
  if (!fs::exists(sim_file)) return;
  const CsvReader sr = CsvReader::read(sim_file, kSimilarityHeader);
  std::map<std::string, std::map<std::pair<std::string, std::string>, double>> cells;
  for (size_t i = 0; i < sr.rows.size(); ++i) {
    const auto& f = sr.rows[i];
    auto it = std::find_if(d.similarity.begin(), d.similarity.end(),
                           [&](const SimilarityMatrix& m) { return m.encoder == f[0]; });
    if (it == d.similarity.end()) it = d.similarity.insert(it, SimilarityMatrix{f[0], {}, {}});
    if (std::find(it->activities.begin(), it->activities.end(), f[1]) == it->activities.end())
      it->activities.push_back(f[1]);
    cells[f[0]][{f[1], f[2]}] = sr.real(i, 3);
  }
  for (auto& m : d.similarity) {
    const auto& c = cells[m.encoder];
    m.values.assign(m.activities.size(), std::vector<double>(m.activities.size()));
    for (size_t r = 0; r < m.activities.size(); ++r)
      for (size_t k = 0; k < m.activities.size(); ++k) {
        auto it = c.find({m.activities[r], m.activities[k]});
        if (it == c.end())
          throw InvalidArgument(sim_file.string() + ": encoder " + m.encoder +
                                " has no value for " + m.activities[r] + " / " + m.activities[k] +
                                " (each encoder needs the full square matrix)");
        m.values[r][k] = it->second;
      }
    if (c.size() != m.activities.size() * m.activities.size())
      throw InvalidArgument(
          sim_file.string() + ": encoder " + m.encoder +
          " names a target that is not also a source (the matrix must be square)");
  }
}

void read_failures(const fs::path& fail_file, StudyData& d) {
  if (!fs::exists(fail_file)) return;
  const CsvReader fr = CsvReader::read(fail_file, kFailuresHeader, true);
  for (size_t i = 0; i < fr.rows.size(); ++i) {
    const auto& f = fr.rows[i];
    const std::optional<Phase> study = phase(f[0]);
    if (!study)
      throw InvalidArgument(fr.where(i, 0) + ": failure of unknown study '" + f[0] +
                            "' (valid: scratch, transfer, similarity)");
    d.failures.push_back({*study, f[1], f[2], f[3], fr.integer(i, 4), f[5]});
  }
}

}  // namespace

StudyData read_study_folder(const fs::path& dir) {
  const fs::path curves_file = dir / "curves.csv";
  if (!fs::exists(curves_file)) return read_folder_without_curves(dir);
  StudyData d;
  read_curves(curves_file, d);
  read_similarity(dir / "similarity.csv", d);
  read_failures(dir / "failures.csv", d);
  d.references = read_references(dir);
  return d;
}

}  // namespace lithe::study
