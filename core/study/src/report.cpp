#include "lithe/study/report.h"

#include <yaml-cpp/yaml.h>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>
#include <sstream>

#include "lithe/host/files.h"
#include "lithe/sdk/abi.h"
#include "lithe/sdk/error.h"
#include "lithe_git_revision.h"
#include "report_util.h"

namespace lithe::study {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;
using stats::Estimate;

const std::vector<PaperFinal>& paper_table1() {
  static const std::vector<PaperFinal> table{
      {"storing_food", "food", -8.5},
      {"cleaning_kitchen_cupboard", "cupboard", -34.5},
      {"putting_away_Halloween_decorations", "halloween", 1.1},
      {"collect_misplaced_items", "misplaced", 4.0},
      {"putting_dishes_away_after_cleaning", "dishes", -7.0},
      {"locking_every_window", "window", 196.0},
      {"cleaning_microwave_oven", "microwave", 189.0},
  };
  return table;
}

namespace detail {

void write_atomically(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  host::write_file_atomic(path, text);
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read " + path.string());
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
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

Band curve_band(const StudyData& data, const std::string& study, const std::string& source,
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
    std::istringstream in(read_text(file));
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

const std::vector<std::string> kCurvesHeader{"study", "source",  "target", "variant",
                                             "run",   "episode", "reward", "steps"};
const std::vector<std::string> kSimilarityHeader{"encoder", "source", "target", "similarity"};
const std::vector<std::string> kFailuresHeader{"study",   "source", "target",
                                               "variant", "run",    "reason"};

std::string matrix_csv(const std::vector<std::string>& rows, const std::vector<std::string>& cols,
                       const std::function<double(size_t, size_t)>& cell) {
  std::string s = "source";
  for (const auto& c : cols) s += "," + c;
  s += "\n";
  for (size_t r = 0; r < rows.size(); ++r) {
    s += rows[r];
    for (size_t c = 0; c < cols.size(); ++c) s += "," + number(cell(r, c));
    s += "\n";
  }
  return s;
}

// --- JSON ------------------------------------------------------------------------------------

ojson num(double v) { return std::isnan(v) ? ojson(nullptr) : ojson(v); }

ojson estimate_json(const Estimate& e) {
  return {{"mean", num(e.value)}, {"ci_low", num(e.low)}, {"ci_high", num(e.high)}};
}

ojson matrix_json(const EstimateMatrix& m) {
  ojson mean = ojson::array(), low = ojson::array(), high = ojson::array();
  for (const auto& row : m) {
    ojson a = ojson::array(), b = ojson::array(), c = ojson::array();
    for (const auto& e : row) {
      a.push_back(num(e.value));
      b.push_back(num(e.low));
      c.push_back(num(e.high));
    }
    mean.push_back(a);
    low.push_back(b);
    high.push_back(c);
  }
  return {{"mean", mean}, {"ci_low", low}, {"ci_high", high}};
}

ojson by_window(const std::map<uint64_t, EstimateMatrix>& m) {
  ojson j = ojson::object();
  for (const auto& [w, mat] : m) j[std::to_string(w)] = matrix_json(mat);
  return j;
}

ojson variant_json(const VariantMeasures& m) {
  ojson iqm = ojson::object();
  for (const auto& [w, e] : m.ratio_iqm) iqm[std::to_string(w)] = estimate_json(e);
  return {{"ratio", by_window(m.ratio)},
          {"ratio_iqm", iqm},
          {"jump_start", matrix_json(m.jump_start)},
          {"final_gain", by_window(m.final_gain)},
          {"forgetting", by_window(m.forgetting)}};
}

ojson similarity_json(const SimilarityMatrix& s) {
  ojson m = ojson::array();
  for (const auto& row : s.values) {
    ojson r = ojson::array();
    for (double v : row) r.push_back(num(v));
    m.push_back(r);
  }
  return {{"activities", s.activities}, {"matrix", m}};
}

// --- report document -------------------------------------------------------------------------

// The report as a small document model, rendered once as Markdown and once as HTML.
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};
struct Block {
  enum Kind { Heading, Paragraph, Bullets, TableBlock, FigureBlock } kind;
  std::string text;
  std::vector<std::string> items;
  Table table;
  Figure figure;
};

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&':
        o += "&amp;";
        break;
      case '<':
        o += "&lt;";
        break;
      case '>':
        o += "&gt;";
        break;
      case '"':
        o += "&quot;";
        break;
      default:
        o += c;
    }
  }
  return o;
}

std::string base64(const std::string& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const uint32_t v = (uint8_t(in[i]) << 16) | (uint8_t(in[i + 1]) << 8) | uint8_t(in[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out += k[(v >> s) & 63];
  }
  if (i < in.size()) {
    uint32_t v = uint8_t(in[i]) << 16;
    if (i + 1 < in.size()) v |= uint8_t(in[i + 1]) << 8;
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += i + 1 < in.size() ? k[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string render_markdown(const std::vector<Block>& doc) {
  std::string md;
  for (const auto& b : doc) {
    switch (b.kind) {
      case Block::Heading:
        md += b.text + "\n\n";
        break;
      case Block::Paragraph:
        md += b.text + "\n\n";
        break;
      case Block::Bullets:
        for (const auto& i : b.items) md += "- " + i + "\n";
        md += "\n";
        break;
      case Block::TableBlock: {
        auto row = [](const std::vector<std::string>& cells) {
          std::string s = "|";
          for (const auto& c : cells) s += " " + c + " |";
          return s + "\n";
        };
        md += row(b.table.header);
        md += row(std::vector<std::string>(b.table.header.size(), "---"));
        for (const auto& r : b.table.rows) md += row(r);
        md += "\n";
        break;
      }
      case Block::FigureBlock:
        md += "![" + b.figure.caption + "](figures/" + b.figure.name + ".svg)\n\n*" +
              b.figure.caption + "*\n\n";
        break;
    }
  }
  return md;
}

std::string render_html(const std::vector<Block>& doc, const fs::path& dir,
                        const std::string& title) {
  std::string h =
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" +
      html_escape(title) +
      "</title>\n<style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 "
      "1em;color:#222}table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid "
      "#bbb;padding:.25em .6em;text-align:right}th{background:#eee}td:first-child{text-align:"
      "left}figure{margin:1.5em 0}img{max-width:100%}figcaption{font-style:italic}</style>"
      "</head><body>\n";
  for (const auto& b : doc) {
    switch (b.kind) {
      case Block::Heading: {
        const size_t level = b.text.find(' ');
        const std::string tag = "h" + std::to_string(level);
        h += "<" + tag + ">" + html_escape(b.text.substr(level + 1)) + "</" + tag + ">\n";
        break;
      }
      case Block::Paragraph:
        h += "<p>" + html_escape(b.text) + "</p>\n";
        break;
      case Block::Bullets:
        h += "<ul>";
        for (const auto& i : b.items) h += "<li>" + html_escape(i) + "</li>";
        h += "</ul>\n";
        break;
      case Block::TableBlock:
        h += "<table><tr>";
        for (const auto& c : b.table.header) h += "<th>" + html_escape(c) + "</th>";
        h += "</tr>\n";
        for (const auto& r : b.table.rows) {
          h += "<tr>";
          for (const auto& c : r) h += "<td>" + html_escape(c) + "</td>";
          h += "</tr>\n";
        }
        h += "</table>\n";
        break;
      case Block::FigureBlock: {
        const fs::path png = dir / "figures" / (b.figure.name + ".png");
        h += "<figure><img alt=\"" + html_escape(b.figure.caption) +
             "\" src=\"data:image/png;base64," + base64(read_text(png)) + "\"><figcaption>" +
             html_escape(b.figure.caption) + "</figcaption></figure>\n";
        break;
      }
    }
  }
  return h + "</body></html>\n";
}

Block heading(int level, const std::string& text) {
  return {Block::Heading, std::string(static_cast<size_t>(level), '#') + " " + text, {}, {}, {}};
}
Block paragraph(const std::string& text) { return {Block::Paragraph, text, {}, {}, {}}; }
Block bullets(std::vector<std::string> items) {
  return {Block::Bullets, "", std::move(items), {}, {}};
}
Block table(Table t) { return {Block::TableBlock, "", {}, std::move(t), {}}; }

Table matrix_table(const Analysis& a, const EstimateMatrix& m, int digits) {
  Table t;
  t.header.emplace_back("source \\ target");
  for (const auto& c : a.targets) t.header.push_back(short_name(c));
  for (size_t s = 0; s < a.sources.size(); ++s) {
    std::vector<std::string> row{short_name(a.sources[s])};
    for (size_t c = 0; c < a.targets.size(); ++c) row.push_back(with_interval(m[s][c], digits));
    t.rows.push_back(row);
  }
  return t;
}

std::string study_name(const nlohmann::json& provenance) {
  if (provenance.contains("name") && provenance["name"].is_string()) return provenance["name"];
  return "study";
}

}  // namespace

// --- inputs ----------------------------------------------------------------------------------

void write_inputs(const fs::path& dir, const StudyData& data) {
  std::string curves = "study,source,target,variant,run,episode,reward,steps\n";
  for (const Curve& c : data.curves) {
    const std::string prefix = csv_name(c.study, "study") + "," + csv_name(c.source, "source") +
                               "," + csv_name(c.target, "target") + "," +
                               csv_name(c.variant, "variant") + "," + std::to_string(c.run) + ",";
    for (size_t e = 0; e < c.reward.size(); ++e)
      curves += prefix + std::to_string(e + 1) + "," + number(c.reward[e]) + "," +
                (e < c.steps.size() ? std::to_string(c.steps[e]) : "") + "\n";
  }
  write_atomically(dir / "curves.csv", curves);

  std::string sim = "encoder,source,target,similarity\n";
  for (const auto& m : data.similarity)
    for (size_t r = 0; r < m.activities.size(); ++r)
      for (size_t c = 0; c < m.activities.size(); ++c)
        sim += csv_name(m.encoder, "encoder") + "," + csv_name(m.activities[r], "activity") + "," +
               m.activities[c] + "," + number(m.values[r][c]) + "\n";
  if (!data.similarity.empty()) write_atomically(dir / "similarity.csv", sim);

  std::string failures = "study,source,target,variant,run,reason\n";
  for (const auto& f : data.failures) {
    std::string reason = f.reason;
    std::replace(reason.begin(), reason.end(), '\n', ' ');
    std::replace(reason.begin(), reason.end(), '\r', ' ');
    failures += f.study + "," + f.source + "," + f.target + "," + f.variant + "," +
                std::to_string(f.run) + "," + reason + "\n";
  }
  if (!data.failures.empty()) write_atomically(dir / "failures.csv", failures);
}

StudyData read_scratch_runs(const fs::path& dir) {
  StudyData d;
  // Activities in the spec's order when the resolved spec says it, else by name.
  std::vector<std::string> activities;
  if (fs::exists(dir / "spec.yaml")) {
    try {
      for (const auto& a : YAML::LoadFile((dir / "spec.yaml").string())["activities"])
        if (a["activity"]) activities.push_back(a["activity"].as<std::string>());
    } catch (const YAML::Exception&) {
      activities.clear();  // the folders alone still say which runs exist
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
            fs::exists(run / "error.txt") ? read_text(run / "error.txt") : "unfinished";
        while (!reason.empty() && (reason.back() == '\n' || reason.back() == '\r'))
          reason.pop_back();
        d.failures.push_back({"scratch", "", a, kScratchVariant, k, reason});
        continue;
      }
      const CsvReader er = CsvReader::read(run / "episodes.csv", {});
      auto column = [&](const std::string& name) {
        auto it = std::find(er.header.begin(), er.header.end(), name);
        if (it == er.header.end())
          throw InvalidArgument((run / "episodes.csv").string() + ":1: no column '" + name + "'");
        return static_cast<size_t>(it - er.header.begin());
      };
      const size_t reward = column("reward"), steps = column("total_steps");
      Curve c{"scratch", "", a, kScratchVariant, k, {}, {}};
      for (size_t i = 0; i < er.rows.size(); ++i) {
        c.reward.push_back(er.real(i, reward));
        c.steps.push_back(er.integer(i, steps));
      }
      d.curves.push_back(std::move(c));
    }
  }
  return d;
}

StudyData read_study_folder(const fs::path& dir) {
  StudyData d;
  const fs::path curves_file = dir / "curves.csv";
  if (!fs::exists(curves_file)) {
    if (fs::is_directory(dir / "runs")) return read_scratch_runs(dir);
    throw InvalidArgument(dir.string() +
                          ": no curves.csv and no runs/ here (is this a study's output folder?)");
  }
  const CsvReader cr = CsvReader::read(curves_file, kCurvesHeader);
  std::map<std::tuple<std::string, std::string, std::string, std::string, uint64_t>, size_t> at;
  for (size_t i = 0; i < cr.rows.size(); ++i) {
    const auto& f = cr.rows[i];
    const uint64_t run = cr.integer(i, 4), episode = cr.integer(i, 5);
    const auto key = std::make_tuple(f[0], f[1], f[2], f[3], run);
    auto it = at.find(key);
    if (it == at.end()) {
      it = at.emplace(key, d.curves.size()).first;
      d.curves.push_back(Curve{f[0], f[1], f[2], f[3], run, {}, {}});
    }
    Curve& c = d.curves[it->second];
    if (episode != c.reward.size() + 1)
      throw InvalidArgument(cr.where(i, 5) + ": expected episode " +
                            std::to_string(c.reward.size() + 1) + " of this run, found " +
                            std::to_string(episode));
    c.reward.push_back(cr.real(i, 6));
    c.steps.push_back(f[7].empty() ? 0 : cr.integer(i, 7));
  }

  const fs::path sim_file = dir / "similarity.csv";
  if (fs::exists(sim_file)) {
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

  const fs::path fail_file = dir / "failures.csv";
  if (fs::exists(fail_file)) {
    const CsvReader fr = CsvReader::read(fail_file, kFailuresHeader, true);
    for (size_t i = 0; i < fr.rows.size(); ++i) {
      const auto& f = fr.rows[i];
      d.failures.push_back({f[0], f[1], f[2], f[3], fr.integer(i, 4), f[5]});
    }
  }
  return d;
}

// --- provenance and options ------------------------------------------------------------------

nlohmann::json build_provenance() {
  return {{"lithe_version", LITHE_VERSION},
          {"sdk_abi_version", LITHE_SDK_ABI_VERSION},
          {"git_revision", LITHE_GIT_REVISION},
          {"compiler", std::string(
#if defined(__clang__)
                           "clang "
#elif defined(__GNUC__)
                           "gcc "
#endif
                           ) +
                           __VERSION__}};
}

nlohmann::json folder_provenance(const fs::path& dir) {
  nlohmann::json p = build_provenance();
  const fs::path spec = dir / "spec.yaml";
  if (!fs::exists(spec)) return p;
  p["spec"] = read_text(spec);
  try {
    const YAML::Node n = YAML::LoadFile(spec.string());
    if (n["name"]) p["name"] = n["name"].as<std::string>();
  } catch (const YAML::Exception&) {
    // The text is kept as it is; only the title falls back to "study".
  }
  return p;
}

nlohmann::json options_json(const AnalysisOptions& o) {
  return {{"windows", o.windows},
          {"reward_floor", o.reward_floor},
          {"head_episodes", o.head_episodes},
          {"final_fraction", o.final_fraction},
          {"bootstrap_resamples", o.bootstrap.resamples},
          {"bootstrap_seed", o.bootstrap.seed},
          {"confidence", o.bootstrap.confidence}};
}

AnalysisOptions options_from_json(const nlohmann::json& j, const std::string& file) {
  AnalysisOptions o;
  try {
    o.windows = j.at("windows").get<std::vector<uint64_t>>();
    o.reward_floor = j.at("reward_floor").get<double>();
    o.head_episodes = j.at("head_episodes").get<uint64_t>();
    o.final_fraction = j.at("final_fraction").get<double>();
    o.bootstrap.resamples = j.at("bootstrap_resamples").get<uint64_t>();
    o.bootstrap.seed = j.at("bootstrap_seed").get<uint64_t>();
    o.bootstrap.confidence = j.at("confidence").get<double>();
  } catch (const nlohmann::json::exception& e) {
    throw InvalidArgument(file + ": analysis_options: " + e.what());
  }
  return o;
}

// --- results.json and matrices ---------------------------------------------------------------

void write_results(const fs::path& dir, const Analysis& a, const StudyData& data,
                   const nlohmann::json& provenance, const nlohmann::json& metrics) {
  // Matrices as CSV, one file per measure, variant, window and statistic.
  auto write_matrix = [&](const std::string& stem, const EstimateMatrix& m) {
    const std::pair<const char*, double Estimate::*> parts[] = {
        {"", &Estimate::value}, {"_ci_low", &Estimate::low}, {"_ci_high", &Estimate::high}};
    for (const auto& part : parts) {
      const auto field = part.second;  // captured below: no structured binding (clang < 16)
      write_atomically(
          dir / "matrices" / (stem + part.first + ".csv"),
          matrix_csv(a.sources, a.targets, [&](size_t r, size_t c) { return m[r][c].*field; }));
    }
  };
  for (const auto& m : a.transfer) {
    write_matrix("jump_start_" + m.variant, m.jump_start);
    for (const auto& [w, mat] : m.ratio)
      write_matrix("ratio_" + m.variant + "_W" + std::to_string(w), mat);
    for (const auto& [w, mat] : m.final_gain)
      write_matrix("final_gain_" + m.variant + "_W" + std::to_string(w), mat);
    for (const auto& [w, mat] : m.forgetting)
      write_matrix("forgetting_" + m.variant + "_W" + std::to_string(w), mat);
  }
  for (const auto& s : data.similarity)
    write_atomically(
        dir / "matrices" / ("similarity_" + s.encoder + ".csv"),
        matrix_csv(s.activities, s.activities, [&](size_t r, size_t c) { return s.values[r][c]; }));

  ojson j;
  j["lithe_results"] = 1;
  j["provenance"] = provenance;
  j["analysis_options"] = options_json(a.options);

  ojson scratch = ojson::object();
  for (const auto& s : a.scratch) {
    ojson finals = ojson::array();
    for (double f : s.finals) finals.push_back(num(f));
    scratch[s.activity] = {{"final_mean_reward", num(s.final_mean_reward)},
                           {"chosen_run", s.chosen_run},
                           {"runs", s.runs},
                           {"final_rewards", finals},
                           {"final_over_runs", estimate_json(s.final_over_runs)}};
  }
  j["scratch"] = scratch;

  ojson sim = ojson::object();
  if (!data.similarity.empty()) {
    sim["encoder"] = data.similarity[0].encoder;
    const ojson first = similarity_json(data.similarity[0]);
    sim["activities"] = first["activities"];
    sim["matrix"] = first["matrix"];
    ojson per = ojson::object();
    for (const auto& s : data.similarity) per[s.encoder] = similarity_json(s);
    sim["encoders"] = per;
  }
  j["similarity"] = sim;

  ojson tr = {{"sources", a.sources},
              {"targets", a.targets},
              {"windows", a.options.windows},
              {"variants", a.variants},
              {"reward_floor", a.options.reward_floor}};
  if (!a.transfer.empty()) {
    const ojson first = variant_json(a.transfer[0]);
    for (const auto& [k, v] : first.items()) tr[k] = v;
    ojson per = ojson::object();
    for (const auto& m : a.transfer) per[m.variant] = variant_json(m);
    tr["by_variant"] = per;
  }
  j["transfer"] = tr;

  ojson imp = ojson::array();
  for (const auto& i : a.improvement)
    imp.push_back({{"better", i.better},
                   {"worse", i.worse},
                   {"window", i.window},
                   {"pairs", i.pairs},
                   {"probability", estimate_json(i.probability)}});
  j["improvement"] = imp;

  ojson corr = ojson::array();
  for (const auto& c : a.correlation)
    corr.push_back({{"encoder", c.encoder},
                    {"variant", c.variant},
                    {"window", c.window},
                    {"target", c.target.empty() ? ojson(nullptr) : ojson(c.target)},
                    {"points", c.points},
                    {"spearman", estimate_json(c.spearman)},
                    {"pearson", estimate_json(c.pearson)},
                    {"slope", num(c.slope)},
                    {"intercept", num(c.intercept)}});
  j["correlation"] = corr;

  ojson sel = ojson::array();
  for (const auto& s : a.selection) {
    ojson rows = ojson::array();
    for (const auto& r : s.rows)
      rows.push_back({{"target", r.target},
                      {"most_similar", r.most_similar},
                      {"best", r.best},
                      {"hit", r.hit},
                      {"regret", r.regret},
                      {"random_hit", r.random_hit},
                      {"random_regret", r.random_regret}});
    sel.push_back({{"encoder", s.encoder},
                   {"variant", s.variant},
                   {"window", s.window},
                   {"targets", s.rows.size()},
                   {"top1", num(s.top1)},
                   {"regret", num(s.regret)},
                   {"random_top1", num(s.random_top1)},
                   {"random_regret", num(s.random_regret)},
                   {"rows", rows}});
  }
  j["selection"] = sel;
  j["missing"] = a.missing;
  if (!metrics.is_null()) j["metrics"] = metrics;
  write_atomically(dir / "results.json", j.dump(2) + "\n");
}

// --- report ----------------------------------------------------------------------------------

void write_report(const fs::path& dir, const Analysis& a, const StudyData& data,
                  const std::vector<Figure>& figures, const std::string& figures_note,
                  const nlohmann::json& provenance) {
  const std::string title = "lithe study report: " + study_name(provenance);
  std::vector<Block> doc;
  auto figure = [&](const std::string& prefix) {
    for (const auto& f : figures)
      if (f.name.rfind(prefix, 0) == 0) doc.push_back({Block::FigureBlock, "", {}, {}, f});
  };
  doc.push_back(heading(1, title));
  const auto& o = a.options;
  std::ostringstream opts;
  opts << "Confidence intervals: " << fixed(100 * o.bootstrap.confidence, 0)
       << "% percentile bootstrap, " << o.bootstrap.resamples << " resamples (seed "
       << o.bootstrap.seed << "), transfer and scratch seeds resampled independently per pair. "
       << "Rewards shifted by the lowest possible episode reward " << number(o.reward_floor)
       << " for the transfer ratio; jump-start and final-window gain over " << o.head_episodes
       << " episodes. Formulas: docs/analysis.md.";
  doc.push_back(paragraph(opts.str()));

  doc.push_back(heading(2, "Missing"));
  if (a.missing.empty())
    doc.push_back(
        paragraph("Nothing: every run the data names finished and every measure was computed."));
  else
    doc.push_back(bullets(a.missing));

  doc.push_back(heading(2, "Scratch: final mean reward"));
  if (a.scratch.empty()) {
    doc.push_back(paragraph("No scratch runs in this folder."));
  } else {
    Table t{{"activity", "runs", "chosen run", "final (chosen run)", "mean over runs [95% CI]",
             "paper Table 1"},
            {}};
    for (const auto& s : a.scratch) {
      std::string paper = "–";
      for (const auto& p : paper_table1())
        if (s.activity == p.activity) paper = fixed(p.final_reward, 1);
      t.rows.push_back({s.activity, std::to_string(s.runs.size()),
                        s.runs.empty() ? "–" : std::to_string(s.chosen_run),
                        fixed(s.final_mean_reward, 1), with_interval(s.final_over_runs, 1), paper});
    }
    doc.push_back(table(t));
    doc.push_back(paragraph("Final = mean episode reward over a run's last " +
                            fixed(100 * o.final_fraction, 0) +
                            "% of episodes; the run with the highest final is the activity's "
                            "source policy (the paper reports the top policy's)."));
    figure("scratch");
  }

  if (!data.similarity.empty()) {
    doc.push_back(heading(2, "Similarity"));
    for (const auto& s : data.similarity) {
      Table t;
      t.header.emplace_back("");
      for (const auto& n : s.activities) t.header.push_back(short_name(n));
      for (size_t r = 0; r < s.activities.size(); ++r) {
        std::vector<std::string> row{short_name(s.activities[r])};
        for (double v : s.values[r]) row.push_back(fixed(v, 2));
        t.rows.push_back(row);
      }
      doc.push_back(heading(3, "Encoder " + s.encoder));
      doc.push_back(table(t));
    }
    figure("similarity");
  }

  if (!a.transfer.empty()) {
    doc.push_back(heading(2, "Transfer"));
    for (const auto& m : a.transfer) {
      for (const auto& [w, mat] : m.ratio) {
        doc.push_back(heading(3, "Transfer ratio, variant " + m.variant + ", first " +
                                     std::to_string(w) + " episodes"));
        doc.push_back(table(matrix_table(a, mat, 2)));
        if (m.ratio_iqm.count(w))
          doc.push_back(paragraph(
              "Interquartile mean over pairs: " + with_interval(m.ratio_iqm.at(w), 2) + "."));
        figure("ratio_" + m.variant + "_W" + std::to_string(w));
      }
      doc.push_back(heading(3, "Jump-start (mean reward of the first " +
                                   std::to_string(o.head_episodes) +
                                   " episodes, transfer minus scratch), variant " + m.variant));
      doc.push_back(table(matrix_table(a, m.jump_start, 1)));
      for (const auto& [w, mat] : m.final_gain) {
        doc.push_back(heading(3, "Final-window gain (mean reward of episodes " +
                                     std::to_string(w - std::min(w, o.head_episodes) + 1) + "-" +
                                     std::to_string(w) + ", transfer minus scratch), variant " +
                                     m.variant));
        doc.push_back(table(matrix_table(a, mat, 1)));
      }
      for (const auto& [w, mat] : m.forgetting) {
        doc.push_back(heading(3, "Forgetting by episode " + std::to_string(w) +
                                     " (jump-start minus final-window gain), variant " +
                                     m.variant));
        doc.push_back(table(matrix_table(a, mat, 1)));
      }
    }
    figure("curves_");
  }

  if (!a.improvement.empty()) {
    doc.push_back(heading(2, "Probability of improvement"));
    Table t{{"better", "than", "window", "pairs", "P(better) [95% CI]"}, {}};
    for (const auto& i : a.improvement)
      t.rows.push_back({i.better, i.worse, std::to_string(i.window), std::to_string(i.pairs),
                        with_interval(i.probability, 2)});
    doc.push_back(table(t));
  }

  if (!a.correlation.empty()) {
    doc.push_back(heading(2, "Similarity against transfer ratio"));
    Table t{{"encoder", "variant", "window", "target", "pairs", "Spearman [95% CI]",
             "Pearson [95% CI]"},
            {}};
    for (const auto& c : a.correlation)
      t.rows.push_back({c.encoder, c.variant, std::to_string(c.window),
                        c.target.empty() ? "pooled" : short_name(c.target),
                        std::to_string(c.points), with_interval(c.spearman, 2),
                        with_interval(c.pearson, 2)});
    doc.push_back(table(t));
    figure("scatter_");
  }

  if (!a.selection.empty()) {
    doc.push_back(heading(2, "Source selection by similarity"));
    Table t{{"encoder", "variant", "window", "targets", "top-1", "random top-1", "regret",
             "random regret"},
            {}};
    for (const auto& s : a.selection)
      t.rows.push_back({s.encoder, s.variant, std::to_string(s.window),
                        std::to_string(s.rows.size()), fixed(s.top1, 2), fixed(s.random_top1, 2),
                        fixed(s.regret, 3), fixed(s.random_regret, 3)});
    doc.push_back(table(t));
    doc.push_back(paragraph(
        "top-1: how often the most similar measured source is a best measured source; regret: the "
        "best ratio minus the chosen source's; random: the exact expectation for a source chosen "
        "uniformly among the measured ones."));
  }

  if (figures.empty()) {
    doc.push_back(heading(2, "Figures"));
    doc.push_back(paragraph(figures_note.empty() ? "No figures." : figures_note));
  }
  write_atomically(dir / "report.md", render_markdown(doc));
  write_atomically(dir / "report.html", render_html(doc, dir, title));
}

ReportOutcome write_outputs(const fs::path& dir, const StudyData& data,
                            const AnalysisOptions& options, const nlohmann::json& provenance,
                            std::ostream* log, const nlohmann::json& metrics) {
  ReportOutcome out;
  out.analysis = analyze(data, options);
  if (log) *log << "analysis: " << out.analysis.missing.size() << " missing item(s)\n";
  try {
    out.figures = draw_figures(dir, out.analysis, data);
    if (log)
      *log << "figures: " << out.figures.size() << " in " << (dir / "figures").string() << "\n";
  } catch (const Error& e) {
    out.figures_note = std::string("No figures: ") + e.what();
    if (log) *log << "warning: " << out.figures_note << "\n";
  }
  write_report(dir, out.analysis, data, out.figures, out.figures_note, provenance);
  // Last: its presence means every other file is complete.
  write_results(dir, out.analysis, data, provenance, metrics);
  return out;
}

}  // namespace lithe::study
