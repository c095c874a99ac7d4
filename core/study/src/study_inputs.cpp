// The study's input files (report.h): curves.csv, similarity/<encoder>.csv and failures.csv,
// written from a study's data and read back, and a scratch study's runs/ read as curves.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>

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

struct CsvReader {
  fs::path file;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<size_t> lines;  // 1-based line of each row

  // `rest_last`: the last column takes the rest of the line (free text with commas).
  static CsvReader read(const fs::path& file, const std::vector<std::string>& expected_header,
                        bool rest_last = false) {
    CsvReader r;
    r.file = file;
    std::istringstream in(host::read_text(file));
    std::string line;
    size_t n = 0;
    auto split = [&](const std::string& l, size_t limit) {
      std::vector<std::string> f;
      size_t start = 0;
      while (true) {
        const size_t comma = f.size() + 1 == limit ? std::string::npos : l.find(',', start);
        f.push_back(
            l.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
        if (comma == std::string::npos) break;
        start = comma + 1;
      }
      return f;
    };
    while (std::getline(in, line)) {
      ++n;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      if (n == 1) {
        r.header = split(line, 0);
        if (!expected_header.empty() && r.header != expected_header) {
          std::string want;
          for (const auto& h : expected_header) want += (want.empty() ? "" : ",") + h;
          throw InvalidArgument(file.string() + ":1: expected the header '" + want + "', found '" +
                                line + "'");
        }
        continue;
      }
      if (line.empty()) continue;
      auto f = split(line, rest_last ? r.header.size() : 0);
      if (f.size() != r.header.size())
        throw InvalidArgument(file.string() + ":" + std::to_string(n) + ": expected " +
                              std::to_string(r.header.size()) + " fields, found " +
                              std::to_string(f.size()));
      r.rows.push_back(std::move(f));
      r.lines.push_back(n);
    }
    if (n == 0) throw InvalidArgument(file.string() + ": empty file (expected a header line)");
    return r;
  }

  std::string where(size_t row, size_t col) const {
    return file.string() + ":" + std::to_string(lines[row]) + ": column '" + header[col] + "'";
  }
  double real(size_t row, size_t col) const {
    const std::string& s = rows[row][col];
    double v = 0;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || p != s.data() + s.size() || s.empty())
      throw InvalidArgument(where(row, col) + ": expected a number, found '" + s + "'");
    return v;
  }
  uint64_t integer(size_t row, size_t col) const {
    const std::string& s = rows[row][col];
    uint64_t v = 0;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || p != s.data() + s.size() || s.empty())
      throw InvalidArgument(where(row, col) + ": expected a non-negative integer, found '" + s +
                            "'");
    return v;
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

void read_curves(const fs::path& curves_file, StudyData& d) {
  // Without the success column: a curves.csv an older lithe wrote (no success measures).
  const CsvReader cr = CsvReader::read(curves_file, {});
  const std::vector<std::string> older(kCurvesHeader.begin(), kCurvesHeader.end() - 1);
  if (cr.header != kCurvesHeader && cr.header != older) {
    std::string want;
    for (const auto& h : kCurvesHeader) want += (want.empty() ? "" : ",") + h;
    throw InvalidArgument(curves_file.string() + ":1: expected the header '" + want +
                          "' (or without success)");
  }
  const bool has_success = cr.header == kCurvesHeader;
  std::map<std::tuple<std::string, std::string, std::string, std::string, uint64_t>, size_t> at;
  for (size_t i = 0; i < cr.rows.size(); ++i) {
    const auto& f = cr.rows[i];
    const uint64_t run = cr.integer(i, 4), episode = cr.integer(i, 5);
    const auto key = std::make_tuple(f[0], f[1], f[2], f[3], run);
    auto it = at.find(key);
    if (it == at.end()) {
      it = at.emplace(key, d.curves.size()).first;
      const std::optional<Phase> study = phase(f[0]);
      if (!study)
        throw InvalidArgument(cr.where(i, 0) + ": curve of unknown study '" + f[0] +
                              "' (valid: scratch, transfer)");
      d.curves.push_back(Curve{*study, f[1], f[2], f[3], run, {}, {}});
    }
    Curve& c = d.curves[it->second];
    if (episode != c.reward.size() + 1)
      throw InvalidArgument(cr.where(i, 5) + ": expected episode " +
                            std::to_string(c.reward.size() + 1) + " of this run, found " +
                            std::to_string(episode));
    c.reward.push_back(cr.real(i, 6));
    c.steps.push_back(f[7].empty() ? 0 : cr.integer(i, 7));
    if (has_success && !f[8].empty()) c.success.push_back(cr.integer(i, 8) != 0 ? 1 : 0);
  }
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
